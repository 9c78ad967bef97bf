// Command buffers: Source's CBCMD_* (per pass) and CBICMD_* (per instance) byte streams.
//
// Source records a pass's dynamic state once into a buffer (CCommandBufferBuilder in
// public/materialsystem/.../commandbuffer.h) and replays it with ExecuteCommandBuffer; models add a
// per-instance buffer the mesh replays against each instance's lighting and cubemap
// (CInstanceCommandBufferBuilder). Here the same streams are plain data with safe references:
//
//  * Encoding: a u32 opcode followed by its operands, every field 4-byte aligned (bgfx-style
//    Write<T>/Read<T>, always through memcpy). Register-array operands are (i32 first,
//    i32 count, count registers of payload); scalars are one 4-byte value.
//  * JUMP/JSR name a target *slot*: slot 0 is the buffer holding the command (restart), slot n is
//    Targets()[n - 1], an immutable buffer the builder snapshotted. No raw pointers are stored,
//    so a copy (as the queued API makes) carries its targets along and stays valid.
//  * Running a buffer checks every operand; a malformed buffer is reported through
//    IShaderDynamicAPI::ReportError (naming opcode, byte offset and bad value) and stops.
//    Commands before the bad one have been applied; the device then skips the next draw.
//  * Limits: JSR nests at most kMaxCommandBufferCallDepth deep, and one run executes at most
//    kMaxExecutedCommands commands, so no buffer (JUMP loops included) can hang the device.
//
// The opcode lists are defined once in commandbuffer_ops.inc and instancecommand_ops.inc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "shaderapi/types.h"

namespace p9 {

class IShaderDynamicAPI;
struct InstanceContext;

// JSR return-stack depth. Source keeps a small fixed return stack in ExecuteCommandBuffer and
// asserts on overflow; we report instead.
inline constexpr int kMaxCommandBufferCallDepth = 8;
// Commands one Run* call may execute (all frames together) before it is reported as runaway.
inline constexpr int kMaxExecutedCommands = 1 << 16;
// Operands one command may have (bounds registered per-instance commands).
inline constexpr int kMaxCommandOperands = 8;
// Lights CBICMD_SETPIXELSHADERLOCALLIGHTING passes (Source's ps_2_b limit); further lights of
// the instance are ignored — light selection upstream orders them by importance.
inline constexpr int kMaxInstanceLights = 4;
// Registers per light, and lights per CBICMD_SETPIXELSHADERLOCALLIGHTING: ps_2_b's 32 registers
// hold two lights, ps_3_0 takes the other two with a second command (docs/stdshaders.md).
inline constexpr int kLightRegisters = 4;
inline constexpr int kLightsPerCommand = 2;

// How an operand is encoded and checked.
enum class OperandType : std::uint8_t {
  kInt32,           // any int32
  kUInt32,          // any uint32
  kFloat,           // any float
  kShaderIndex,     // int32 >= 0 (a dynamic combo index)
  kTexture,         // ShaderAPITextureHandle_t (0 unbinds)
  kTarget,          // u32 slot: 0 = this buffer, n = Targets()[n - 1]
  kSampler,         // int32 pixel sampler, 0..kPixelSamplers-1
  kVertexSampler,   // int32 vertex sampler, 0..kVertexSamplers-1
  kPixelRegister,   // int32 first of `span` float4 pixel registers
  kVertexRegister,  // int32 first of `span` float4 vertex registers
  // Register arrays: i32 first, i32 count (>= 1, first + count <= register file), payload.
  kPixelFloat4s, kVertexFloat4s, kPixelInt4s, kVertexInt4s, kPixelBools, kVertexBools,
};

// True for the one-value operand types (the ones registered per-instance commands may use,
// kTarget excepted).
bool IsScalarOperand(OperandType type);

// One operand of a command's layout.
struct OperandSpec {
  OperandType type = OperandType::kInt32;
  std::string name;  // shown by the disassembler and in error messages
  int span = 1;      // registers written from a kPixelRegister / kVertexRegister operand
  friend bool operator==(const OperandSpec&, const OperandSpec&) = default;
};

// Source: CommandBufferCommand_t.
enum CommandBufferCommand_t : std::uint32_t {
#define P9_CBCMD(name, ...) name,
#include "shaderapi/commandbuffer_ops.inc"
#undef P9_CBCMD
  CBCMD_COUNT
};

// Source: CommandBufferInstanceCommand_t. CBICMD_COUNT is the first registered opcode.
enum CommandBufferInstanceCommand_t : std::uint32_t {
#define P9_CBICMD(name, ...) name,
#include "shaderapi/instancecommand_ops.inc"
#undef P9_CBICMD
  CBICMD_COUNT
};

static_assert(CBCMD_END == 0 && CBCMD_JUMP == 1 && CBCMD_JSR == 2);
static_assert(static_cast<std::uint32_t>(CBICMD_END) == CBCMD_END &&
              static_cast<std::uint32_t>(CBICMD_JUMP) == CBCMD_JUMP &&
              static_cast<std::uint32_t>(CBICMD_JSR) == CBCMD_JSR);

enum class CommandBufferKind : std::uint8_t { kStatic, kInstance };

// A recorded stream plus the buffers its JUMP/JSR commands may target. Copyable by value; targets
// are shared immutable snapshots.
class CommandBuffer {
 public:
  explicit CommandBuffer(CommandBufferKind kind = CommandBufferKind::kStatic) : kind_(kind) {}

  // Wraps bytes written elsewhere (tests, fuzzers). Nothing is checked until the buffer runs.
  static CommandBuffer FromBytes(CommandBufferKind kind, std::vector<std::byte> bytes,
                                 std::vector<std::shared_ptr<const CommandBuffer>> targets = {});

  CommandBufferKind Kind() const { return kind_; }
  std::span<const std::byte> Bytes() const { return bytes_; }
  std::size_t Size() const { return bytes_.size(); }
  const std::vector<std::shared_ptr<const CommandBuffer>>& Targets() const { return targets_; }
  // The buffer a JUMP/JSR slot names, or nullptr when the slot is unknown.
  const CommandBuffer* Target(std::uint32_t slot) const;
  // Adds a target and returns its slot (>= 1).
  std::uint32_t AddTarget(std::shared_ptr<const CommandBuffer> target);

  // Appends `value` at the next multiple of alignof(T), zero-padding (bgfx's write<T>).
  template <typename T>
  void Write(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.resize(AlignUp(bytes_.size(), alignof(T)), std::byte{0});
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void WriteBytes(const void* data, std::size_t size);

  // Reads a T at the next multiple of alignof(T) from `offset` and advances it; false (and
  // `offset` unchanged) when the value would run past the end.
  template <typename T>
  [[nodiscard]] bool Read(std::size_t& offset, T& value) const {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = AlignUp(offset, alignof(T));
    if (at > bytes_.size() || bytes_.size() - at < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + at, sizeof(T));
    offset = at + sizeof(T);
    return true;
  }

  // Same kind, bytes and (deeply) the same targets.
  friend bool operator==(const CommandBuffer& a, const CommandBuffer& b);

 private:
  static constexpr std::size_t AlignUp(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

  CommandBufferKind kind_;
  std::vector<std::byte> bytes_;
  std::vector<std::shared_ptr<const CommandBuffer>> targets_;
};

// A scalar operand value given to CInstanceCommandBufferBuilder::Emit. int32 goes with kInt32,
// kShaderIndex, kSampler, kVertexSampler and the register types; uint32 with kUInt32 and
// kTexture; float with kFloat.
using OperandValue = std::variant<std::int32_t, std::uint32_t, float>;

// What the builders share. Every method checks its arguments against the opcode's layout and
// throws std::invalid_argument naming the command and the bad value (a caller contract
// violation); the executor checks again, because buffers may also come from FromBytes.
class CommandBufferBuilderBase {
 public:
  // Source: CCommandBufferBuilder::Jump / Jsr. The target is snapshotted (copied) unless it is
  // passed as a shared immutable buffer; it must be of the same kind.
  void Jump(const CommandBuffer& target);
  void Jsr(const CommandBuffer& target);
  void Jump(std::shared_ptr<const CommandBuffer> target);
  void Jsr(std::shared_ptr<const CommandBuffer> target);
  // Source: End(). A buffer must end with END (or a JUMP): running off the end is an error.
  void End();

  const CommandBuffer& Buffer() const { return buffer_; }
  // Returns the recorded buffer and starts a new, empty one.
  CommandBuffer Take();
  void Reset() { buffer_ = CommandBuffer(buffer_.Kind()); }

 protected:
  explicit CommandBufferBuilderBase(CommandBufferKind kind) : buffer_(kind) {}
  void EmitScalars(std::uint32_t opcode, std::initializer_list<OperandValue> operands);
  void EmitRegisters(std::uint32_t opcode, int first, const void* data, int count);

 private:
  void EmitTarget(std::uint32_t opcode, std::shared_ptr<const CommandBuffer> target);

  CommandBuffer buffer_;
};

// Source: CCommandBufferBuilder — records CBCMD_* commands. `data` holds count float4 (or int4)
// registers, or count BOOLs for the boolean setters, as in the IShaderDynamicAPI calls.
class CCommandBufferBuilder : public CommandBufferBuilderBase {
 public:
  CCommandBufferBuilder() : CommandBufferBuilderBase(CommandBufferKind::kStatic) {}

  void SetPixelShaderConstant(int first, const float* data, int count);
  void SetVertexShaderConstant(int first, const float* data, int count);
  void SetIntegerPixelShaderConstant(int first, const int* data, int count);
  void SetIntegerVertexShaderConstant(int first, const int* data, int count);
  void SetBooleanPixelShaderConstant(int first, const int* data, int count);
  void SetBooleanVertexShaderConstant(int first, const int* data, int count);
  void BindTexture(Sampler_t stage, ShaderAPITextureHandle_t texture);
  void BindVertexTexture(VertexTextureSampler_t stage, ShaderAPITextureHandle_t texture);
  void SetPixelShaderIndex(int index);
  void SetVertexShaderIndex(int index);
};

// Source: CInstanceCommandBufferBuilder — records CBICMD_* commands, including commands other
// libraries registered (instancecommands.h).
class CInstanceCommandBufferBuilder : public CommandBufferBuilderBase {
 public:
  CInstanceCommandBufferBuilder() : CommandBufferBuilderBase(CommandBufferKind::kInstance) {}

  void SetPixelShaderLocalLighting(int first_register, int first_light = 0);
  void SetPixelShaderAmbientLightCube(int first_register);
  void SetVertexShaderModelToWorld(int first_register);
  void BindEnvCubemapTexture(Sampler_t stage);
  // Any scalar-operand instance command, built-in or registered, by opcode. Throws
  // std::invalid_argument if the opcode is unknown or the operands do not match its layout.
  void Emit(std::uint32_t opcode, std::initializer_list<OperandValue> operands);
};

// The decoded operands of one command, as handlers see them. Accessors must match the layout's
// types (an internal bug otherwise: asserted, and 0 in release builds).
class CommandOperands {
 public:
  std::size_t Count() const { return count_; }
  OperandType Type(std::size_t i) const { return operands_[i].type; }
  std::int32_t Int(std::size_t i) const;
  std::uint32_t UInt(std::size_t i) const;
  float Float(std::size_t i) const;
  // Register-array operands: the first register, the register count, and a copy of the payload
  // (count * 4 values for float4/int4 arrays, count values for bool arrays).
  int First(std::size_t i) const { return operands_[i].first; }
  int RegisterCount(std::size_t i) const { return operands_[i].count; }
  void CopyPayload(std::size_t i, void* out) const;

  // Used by the decoder.
  struct Decoded {
    OperandType type = OperandType::kInt32;
    std::uint32_t bits = 0;      // scalar value
    int first = 0, count = 0;    // register arrays
    const std::byte* payload = nullptr;
    std::size_t payload_size = 0;
  };
  void Push(const Decoded& operand) { operands_[count_++] = operand; }
  void Clear() { count_ = 0; }

 private:
  Decoded operands_[kMaxCommandOperands];
  std::size_t count_ = 0;
};

// Plays a CBCMD_* buffer against `api` (Source: ExecuteCommandBuffer). Returns false after
// reporting through api.ReportError when the buffer is malformed (unknown opcode, operands past
// the end, out-of-range operands, bad JUMP/JSR target, JSR overflow, runaway execution) or of
// the wrong kind.
[[nodiscard]] bool RunCommandBuffer(const CommandBuffer& buffer, IShaderDynamicAPI& api);
// Plays a CBICMD_* buffer against `instance` (Source: the per-instance buffer the mesh runs for
// each model instance). Same checks; a registered handler that reports an error also fails it.
[[nodiscard]] bool RunInstanceCommandBuffer(const CommandBuffer& buffer, const InstanceContext& instance, IShaderDynamicAPI& api);

// One line per command ("0012: CBCMD_SET_PSHINDEX index=3"), then each target's listing
// indented. A malformed command prints "<error: ...>" and ends the listing. For test failure
// messages and traces.
std::string Disassemble(const CommandBuffer& buffer);

}  // namespace p9
