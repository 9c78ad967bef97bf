// The per-draw trace: what every draw used, captured at draw time (schema: docs/trace-schema.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace p9 {

struct TracedConstant {
  std::string stage;   // "vs" or "ps"
  std::string kind;    // "float", "int" or "bool"
  int reg = 0;         // register number (c#, i#, b#)
  std::string name;    // block member name from SPIR-V reflection, with [i] for array elements
  std::array<float, 4> value{};
  friend bool operator==(const TracedConstant&, const TracedConstant&) = default;
};

struct TracedTexture {
  std::string stage;  // "ps" (s#) or "vs" (vertex sampler #)
  int sampler = 0;
  std::string name;
  std::string type;   // "2d" or "cube"
  friend bool operator==(const TracedTexture&, const TracedTexture&) = default;
};

// A specialisation constant the draw's pixel shader was created with (SPIR-V SpecId, raw bits).
struct TracedSpecConstant {
  std::uint32_t id = 0;
  std::uint32_t value = 0;
  friend bool operator==(const TracedSpecConstant&, const TracedSpecConstant&) = default;
};

struct DrawRecord {
  int draw = 0;  // index since tracing was enabled
  std::string vertex_shader;
  std::string pixel_shader;
  int vs_static = 0, vs_dynamic = 0, ps_static = 0, ps_dynamic = 0;
  std::vector<TracedSpecConstant> ps_spec_constants;  // e.g. the parallax loop bounds
  std::vector<TracedConstant> constants;
  std::vector<TracedTexture> textures;
  std::uint64_t shadow_state_hash = 0;
  std::uint32_t primitive_count = 0;
  friend bool operator==(const DrawRecord&, const DrawRecord&) = default;
};

// The trace schema's version (docs/trace-schema.md): 2 since the render trace is the shader API's
// per-draw record with the engine's fields added.
inline constexpr int kTraceSchemaVersion = 2;

// JSON export of a trace: {"version": 2, "draws": [ ... ]} as documented in docs/trace-schema.md
// (TraceJson in shaderapi/tracejson.h, dumped with an indent of 2).
std::string TraceToJson(const std::vector<DrawRecord>& trace);

}  // namespace p9
