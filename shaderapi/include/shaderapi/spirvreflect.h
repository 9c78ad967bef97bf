// Reflection of the SPIR-V modules shaderapi runs: constant blocks (with member names and the
// registers they occupy) and samplers. Read from the module itself (OpName/OpMemberName and
// Offset/Binding decorations), so traces describe exactly what runs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shaderapi/types.h"

namespace p9 {

struct ReflectedMember {
  std::string name;
  std::uint32_t offset = 0;        // bytes from the block start (std140)
  std::uint32_t registers = 1;     // float4 registers covered (arrays/matrices: several)
  std::uint32_t array_length = 0;  // 0 = not an array
  std::uint32_t element_registers = 1;  // registers per array element / matrix column
  bool is_integer = false;         // int/uint/bool scalar or vector types

  std::uint32_t FirstRegister() const { return offset / 16; }
};

struct ReflectedBlock {
  std::string name;     // block type name, e.g. "PSConstants"
  std::uint32_t binding = 0;
  std::vector<ReflectedMember> members;
};

struct ReflectedSampler {
  std::string name;
  std::uint32_t binding = 0;
  TextureType type = TextureType::k2D;
};

struct ShaderReflection {
  std::vector<ReflectedBlock> blocks;
  std::vector<ReflectedSampler> samplers;

  const ReflectedBlock* BlockAtBinding(std::uint32_t binding) const;
};

// Parses `words` with SPIRV-Tools. On malformed SPIR-V returns false and sets `error`.
[[nodiscard]] bool ReflectSpirv(std::span<const std::uint32_t> words, ShaderReflection& out, std::string& error);

}  // namespace p9
