#include "shaderapi/commandbuffer.h"

#include <bit>
#include <cassert>
#include <stdexcept>

#include "commandbuffer_internal.h"

namespace p9 {

CommandBuffer CommandBuffer::FromBytes(CommandBufferKind kind, std::vector<std::byte> bytes,
                                       std::vector<std::shared_ptr<const CommandBuffer>> targets) {
  CommandBuffer buffer(kind);
  buffer.bytes_ = std::move(bytes);
  buffer.targets_ = std::move(targets);
  return buffer;
}

const CommandBuffer* CommandBuffer::Target(std::uint32_t slot) const {
  if (slot == 0) return this;
  if (slot > targets_.size()) return nullptr;
  return targets_[slot - 1].get();
}

std::uint32_t CommandBuffer::AddTarget(std::shared_ptr<const CommandBuffer> target) {
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (targets_[i] == target) return static_cast<std::uint32_t>(i + 1);
  }
  targets_.push_back(std::move(target));
  return static_cast<std::uint32_t>(targets_.size());
}

void CommandBuffer::WriteBytes(const void* data, std::size_t size) {
  const std::size_t at = bytes_.size();
  bytes_.resize(at + size);
  if (size != 0) std::memcpy(bytes_.data() + at, data, size);
}

bool operator==(const CommandBuffer& a, const CommandBuffer& b) {
  if (a.kind_ != b.kind_ || a.bytes_ != b.bytes_ || a.targets_.size() != b.targets_.size()) return false;
  for (std::size_t i = 0; i < a.targets_.size(); ++i) {
    const CommandBuffer* ta = a.targets_[i].get();
    const CommandBuffer* tb = b.targets_[i].get();
    if (ta != tb && (ta == nullptr || tb == nullptr || !(*ta == *tb))) return false;
  }
  return true;
}

// --- builders --------------------------------------------------------------------------------

namespace {

[[noreturn]] void Refuse(std::string_view command, const std::string& why) {
  throw std::invalid_argument(std::string(command) + ": " + why);
}

const CommandSpec& SpecOrThrow(const SpecRef& ref, CommandBufferKind kind, std::uint32_t opcode) {
  if (ref.spec == nullptr) {
    Refuse(std::string(KindName(kind)) + " opcode " + std::to_string(opcode), "not a built-in or registered command");
  }
  return *ref.spec;
}

// The raw 32 bits of `value` if its alternative suits `type`.
bool OperandBits(OperandType type, const OperandValue& value, std::uint32_t& bits) {
  if (const auto* i = std::get_if<std::int32_t>(&value)) {
    bits = static_cast<std::uint32_t>(*i);
    return type == OperandType::kInt32 || type == OperandType::kShaderIndex || type == OperandType::kSampler ||
           type == OperandType::kVertexSampler || type == OperandType::kPixelRegister ||
           type == OperandType::kVertexRegister;
  }
  if (const auto* u = std::get_if<std::uint32_t>(&value)) {
    bits = *u;
    return type == OperandType::kUInt32 || type == OperandType::kTexture;
  }
  bits = std::bit_cast<std::uint32_t>(std::get<float>(value));
  return type == OperandType::kFloat;
}

}  // namespace

void CommandBufferBuilderBase::EmitScalars(std::uint32_t opcode, std::initializer_list<OperandValue> operands) {
  const SpecRef ref = FindCommandSpec(buffer_.Kind(), opcode);
  const CommandSpec& spec = SpecOrThrow(ref, buffer_.Kind(), opcode);
  if (operands.size() != spec.operands.size()) {
    Refuse(spec.name, "takes " + std::to_string(spec.operands.size()) + " operands, got " + std::to_string(operands.size()));
  }
  std::vector<std::uint32_t> words;
  for (std::size_t i = 0; i < operands.size(); ++i) {
    const OperandSpec& operand = spec.operands[i];
    std::uint32_t bits = 0;
    if (!IsScalarOperand(operand.type) || operand.type == OperandType::kTarget ||
        !OperandBits(operand.type, operands.begin()[i], bits)) {
      Refuse(spec.name, "operand '" + operand.name + "' has the wrong type");
    }
    if (std::string why = CheckScalar(operand, bits); !why.empty()) Refuse(spec.name, why);
    words.push_back(bits);
  }
  buffer_.Write(opcode);
  for (std::uint32_t word : words) buffer_.Write(word);
}

void CommandBufferBuilderBase::EmitRegisters(std::uint32_t opcode, int first, const void* data, int count) {
  const SpecRef ref = FindCommandSpec(buffer_.Kind(), opcode);
  const CommandSpec& spec = SpecOrThrow(ref, buffer_.Kind(), opcode);
  const OperandType type = spec.operands.at(0).type;
  assert(IsRegisterArray(type));
  if (std::string why = CheckRegisterRange(type, first, count); !why.empty()) Refuse(spec.name, why);
  if (data == nullptr) Refuse(spec.name, "data is null");
  buffer_.Write(opcode);
  buffer_.Write(static_cast<std::int32_t>(first));
  buffer_.Write(static_cast<std::int32_t>(count));
  const auto lanes = static_cast<std::size_t>(RegisterArrayOf(type).lanes);
  buffer_.WriteBytes(data, static_cast<std::size_t>(count) * lanes * 4);
}

void CommandBufferBuilderBase::EmitTarget(std::uint32_t opcode, std::shared_ptr<const CommandBuffer> target) {
  const char* name = opcode == CBCMD_JUMP ? "JUMP" : "JSR";
  if (target == nullptr) Refuse(name, "target is null");
  if (target->Kind() != buffer_.Kind()) Refuse(name, "target is a " + std::string(KindName(target->Kind())) + " buffer");
  const std::uint32_t slot = buffer_.AddTarget(std::move(target));
  buffer_.Write(opcode);
  buffer_.Write(slot);
}

void CommandBufferBuilderBase::Jump(const CommandBuffer& target) { Jump(std::make_shared<const CommandBuffer>(target)); }
void CommandBufferBuilderBase::Jsr(const CommandBuffer& target) { Jsr(std::make_shared<const CommandBuffer>(target)); }
void CommandBufferBuilderBase::Jump(std::shared_ptr<const CommandBuffer> target) { EmitTarget(CBCMD_JUMP, std::move(target)); }
void CommandBufferBuilderBase::Jsr(std::shared_ptr<const CommandBuffer> target) { EmitTarget(CBCMD_JSR, std::move(target)); }
void CommandBufferBuilderBase::End() { buffer_.Write(static_cast<std::uint32_t>(CBCMD_END)); }

CommandBuffer CommandBufferBuilderBase::Take() {
  CommandBuffer taken = std::move(buffer_);
  buffer_ = CommandBuffer(taken.Kind());
  return taken;
}

void CCommandBufferBuilder::SetPixelShaderConstant(int first, const float* data, int count) {
  EmitRegisters(CBCMD_SET_PIXEL_SHADER_FLOAT_CONST, first, data, count);
}
void CCommandBufferBuilder::SetVertexShaderConstant(int first, const float* data, int count) {
  EmitRegisters(CBCMD_SET_VERTEX_SHADER_FLOAT_CONST, first, data, count);
}
void CCommandBufferBuilder::SetIntegerPixelShaderConstant(int first, const int* data, int count) {
  EmitRegisters(CBCMD_SET_PIXEL_SHADER_INT_CONST, first, data, count);
}
void CCommandBufferBuilder::SetIntegerVertexShaderConstant(int first, const int* data, int count) {
  EmitRegisters(CBCMD_SET_VERTEX_SHADER_INT_CONST, first, data, count);
}
void CCommandBufferBuilder::SetBooleanPixelShaderConstant(int first, const int* data, int count) {
  EmitRegisters(CBCMD_SET_PIXEL_SHADER_BOOL_CONST, first, data, count);
}
void CCommandBufferBuilder::SetBooleanVertexShaderConstant(int first, const int* data, int count) {
  EmitRegisters(CBCMD_SET_VERTEX_SHADER_BOOL_CONST, first, data, count);
}
void CCommandBufferBuilder::BindTexture(Sampler_t stage, ShaderAPITextureHandle_t texture) {
  EmitScalars(CBCMD_BIND_SHADERAPI_TEXTURE_HANDLE, {std::int32_t{stage}, texture});
}
void CCommandBufferBuilder::BindVertexTexture(VertexTextureSampler_t stage, ShaderAPITextureHandle_t texture) {
  EmitScalars(CBCMD_BIND_VERTEX_SHADERAPI_TEXTURE_HANDLE, {std::int32_t{stage}, texture});
}
void CCommandBufferBuilder::SetPixelShaderIndex(int index) { EmitScalars(CBCMD_SET_PSHINDEX, {std::int32_t{index}}); }
void CCommandBufferBuilder::SetVertexShaderIndex(int index) { EmitScalars(CBCMD_SET_VSHINDEX, {std::int32_t{index}}); }

void CInstanceCommandBufferBuilder::SetPixelShaderLocalLighting(int first_register, int first_light) {
  EmitScalars(CBICMD_SETPIXELSHADERLOCALLIGHTING, {std::int32_t{first_register}, std::int32_t{first_light}});
}
void CInstanceCommandBufferBuilder::SetPixelShaderAmbientLightCube(int first_register) {
  EmitScalars(CBICMD_SETPIXELSHADERAMBIENTLIGHTCUBE, {std::int32_t{first_register}});
}
void CInstanceCommandBufferBuilder::SetVertexShaderModelToWorld(int first_register) {
  EmitScalars(CBICMD_SETVERTEXSHADERMODELTOWORLD, {std::int32_t{first_register}});
}
void CInstanceCommandBufferBuilder::BindEnvCubemapTexture(Sampler_t stage) {
  EmitScalars(CBICMD_BIND_ENV_CUBEMAP_TEXTURE, {std::int32_t{stage}});
}
void CInstanceCommandBufferBuilder::Emit(std::uint32_t opcode, std::initializer_list<OperandValue> operands) {
  if (opcode <= CBICMD_JSR) Refuse("Emit", "use End/Jump/Jsr for control commands");
  EmitScalars(opcode, operands);
}

// --- decoded operands -------------------------------------------------------------------------

std::int32_t CommandOperands::Int(std::size_t i) const {
  assert(i < count_ && IsScalarOperand(operands_[i].type));
  return i < count_ ? static_cast<std::int32_t>(operands_[i].bits) : 0;
}

std::uint32_t CommandOperands::UInt(std::size_t i) const {
  assert(i < count_ && IsScalarOperand(operands_[i].type));
  return i < count_ ? operands_[i].bits : 0;
}

float CommandOperands::Float(std::size_t i) const {
  assert(i < count_ && operands_[i].type == OperandType::kFloat);
  return i < count_ ? std::bit_cast<float>(operands_[i].bits) : 0.0f;
}

void CommandOperands::CopyPayload(std::size_t i, void* out) const {
  assert(i < count_ && IsRegisterArray(operands_[i].type));
  if (i < count_ && operands_[i].payload_size != 0) std::memcpy(out, operands_[i].payload, operands_[i].payload_size);
}

}  // namespace p9
