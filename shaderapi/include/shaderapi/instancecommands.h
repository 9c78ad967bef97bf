// The per-instance command registry: lets any library add CBICMD_* commands at run time.
//
// Source hard-codes CommandBufferInstanceCommand_t, so a new per-instance input (Mapbase's
// parallax-corrected cubemap data, for one) means editing shaderapidx9. Here a library registers
// a command by name with an operand layout and a handler, and receives an opcode after the
// built-in ones (from CBICMD_COUNT on). Builders emit it with CInstanceCommandBufferBuilder::Emit;
// RunInstanceCommandBuffer checks its operands against the layout and calls the handler.
//
// Opcodes depend on registration order: they are valid within one process only, so a recorded
// buffer must not be saved and reloaded by another process.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shaderapi/commandbuffer.h"

namespace p9 {

using InstanceCommandOperands = CommandOperands;

// Called for each occurrence of the command, with operands already range-checked against the
// layout. A handler that calls api.ReportError makes the run return false. In queued mode it runs
// on the render thread.
using InstanceCommandHandler =
    std::function<void(IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& operands)>;

struct InstanceCommandRegistration {
  std::uint32_t opcode = 0;  // meaningful when ok()
  std::string error;         // why the registration was refused
  bool ok() const { return error.empty(); }
};

// Registers `name` (thread-safe). Operands must be scalar types other than kTarget, at most
// kMaxCommandOperands, register spans within the register file. Registering a name again with
// the same layout returns the same opcode and replaces the handler (so a reloaded library's
// handler is the live one); with a different layout it is refused. Names of built-in commands
// are refused. A library whose handler is registered must stay loaded while buffers may run.
[[nodiscard]] InstanceCommandRegistration RegisterInstanceCommand(std::string name, std::vector<OperandSpec> operands,
                                                                  InstanceCommandHandler handler);

// The opcode of a built-in or registered command, by name.
std::optional<std::uint32_t> FindInstanceCommand(std::string_view name);

// The name of a built-in or registered opcode; empty when unknown.
std::string InstanceCommandName(std::uint32_t opcode);

}  // namespace p9
