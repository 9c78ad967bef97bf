// Shared by the command-buffer builder, decoder, executor, disassembler and registry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "shaderapi/commandbuffer.h"
#include "shaderapi/instancecommands.h"

namespace p9 {

// One command's name, layout and behaviour. Control commands (END/JUMP/JSR) have no handler: the
// executor interprets them.
struct CommandSpec {
  std::string name;
  std::vector<OperandSpec> operands;
  InstanceCommandHandler handler;
};

// A spec, kept alive while in use when it came from the registry.
struct SpecRef {
  const CommandSpec* spec = nullptr;
  std::shared_ptr<const CommandSpec> keep_alive;
};

// The built-in tables (expanded from the .inc lists) and, for instance opcodes past them, the
// registry. spec is nullptr for an unknown opcode.
SpecRef FindCommandSpec(CommandBufferKind kind, std::uint32_t opcode);
const std::vector<CommandSpec>& BuiltinSpecs(CommandBufferKind kind);
SpecRef FindRegisteredInstanceCommand(std::uint32_t opcode);

std::string_view KindName(CommandBufferKind kind);

// Register-array geometry of a kPixelFloat4s..kVertexBools operand.
struct RegisterArray {
  std::string_view file;  // "pixel float" ...
  char prefix;            // 'c', 'i' or 'b'
  int registers;          // size of the register file
  int lanes;              // 4-byte values per register
};
bool IsRegisterArray(OperandType type);
RegisterArray RegisterArrayOf(OperandType type);

// Range check of a scalar operand; empty when valid, else what is wrong with `bits`.
[[nodiscard]] std::string CheckScalar(const OperandSpec& spec, std::uint32_t bits);
// Range check of a register array's first/count; empty when valid.
[[nodiscard]] std::string CheckRegisterRange(OperandType type, std::int64_t first, std::int64_t count);

struct DecodedCommand {
  std::uint32_t opcode = 0;
  SpecRef spec;
  CommandOperands operands;
  std::size_t offset = 0;  // of the opcode
  std::size_t next = 0;    // of the following command
};

// Decodes and checks the command at `offset` of `buffer` (targets included). Returns "" or an
// error naming the opcode, the byte offset and the bad value.
[[nodiscard]] std::string DecodeCommand(const CommandBuffer& buffer, std::size_t offset, DecodedCommand& out);

// "name=value" for operand i, as the disassembler prints it.
std::string FormatOperand(const OperandSpec& spec, const CommandOperands& operands, std::size_t i);

}  // namespace p9
