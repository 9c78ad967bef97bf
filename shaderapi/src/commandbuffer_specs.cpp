// The built-in command tables, expanded from commandbuffer_ops.inc / instancecommand_ops.inc,
// and the handler of each built-in command (named <OPCODE>_Run; a missing one fails to compile).
#include <algorithm>
#include <array>

#include "commandbuffer_internal.h"
#include "shaderapi/instancecontext.h"
#include "shaderapi/ishaderapi.h"

namespace p9 {
namespace {

using Api = IShaderDynamicAPI;
using Ops = CommandOperands;
using Instance = InstanceContext;

// Payloads are copied out of the byte stream with memcpy: viewing the bytes as float or int
// through a cast would be undefined behaviour.
struct FloatScratch {
  std::array<float, kVertexFloatConstants * 4> values;
  explicit FloatScratch(const Ops& ops) { ops.CopyPayload(0, values.data()); }
};
struct IntScratch {
  std::array<int, kIntConstants * 4> values;
  explicit IntScratch(const Ops& ops) { ops.CopyPayload(0, values.data()); }
};
static_assert(kBoolConstants <= kIntConstants * 4);

// Control commands are interpreted by the executor.
void CBCMD_END_Run(Api&, const Instance&, const Ops&) {}
void CBCMD_JUMP_Run(Api&, const Instance&, const Ops&) {}
void CBCMD_JSR_Run(Api&, const Instance&, const Ops&) {}

void CBCMD_SET_PIXEL_SHADER_FLOAT_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetPixelShaderConstant(ops.First(0), FloatScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_SET_VERTEX_SHADER_FLOAT_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetVertexShaderConstant(ops.First(0), FloatScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_SET_PIXEL_SHADER_INT_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetIntegerPixelShaderConstant(ops.First(0), IntScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_SET_VERTEX_SHADER_INT_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetIntegerVertexShaderConstant(ops.First(0), IntScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_SET_PIXEL_SHADER_BOOL_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetBooleanPixelShaderConstant(ops.First(0), IntScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_SET_VERTEX_SHADER_BOOL_CONST_Run(Api& api, const Instance&, const Ops& ops) {
  api.SetBooleanVertexShaderConstant(ops.First(0), IntScratch(ops).values.data(), ops.RegisterCount(0));
}
void CBCMD_BIND_SHADERAPI_TEXTURE_HANDLE_Run(Api& api, const Instance&, const Ops& ops) {
  api.BindTexture(static_cast<Sampler_t>(ops.Int(0)), ops.UInt(1));
}
void CBCMD_BIND_VERTEX_SHADERAPI_TEXTURE_HANDLE_Run(Api& api, const Instance&, const Ops& ops) {
  api.BindVertexTexture(static_cast<VertexTextureSampler_t>(ops.Int(0)), ops.UInt(1));
}
void CBCMD_SET_PSHINDEX_Run(Api& api, const Instance&, const Ops& ops) { api.SetPixelShaderIndex(ops.Int(0)); }
void CBCMD_SET_VSHINDEX_Run(Api& api, const Instance&, const Ops& ops) { api.SetVertexShaderIndex(ops.Int(0)); }

void CBICMD_END_Run(Api&, const Instance&, const Ops&) {}
void CBICMD_JUMP_Run(Api&, const Instance&, const Ops&) {}
void CBICMD_JSR_Run(Api&, const Instance&, const Ops&) {}

// One light's four registers as the pixel shader's p9LightContribution takes them (its comment
// has the layout). A missing light is black with harmless parameters (no NaN from them).
void PackLight(const InstanceLight* light, float* at) {
  const InstanceLight none{};
  const InstanceLight& l = light != nullptr ? *light : none;
  const bool spot = l.kind == LightKind::kSpot;
  std::array<float, 3> position = l.position;
  if (l.kind == LightKind::kDirectional)  // far back along its direction (float keeps 10^8 to 8 units)
    for (std::size_t i = 0; i < 3; ++i) position[i] = -l.direction[i] * 1.0e8f;
  const float width = l.inner_cos - l.outer_cos;
  std::copy(position.begin(), position.end(), at);
  at[3] = !spot ? 1.0f : width > 0 ? 1.0f / width : 1.0e30f;  // past the inner cone the fringe saturates to 1
  std::copy(l.color.begin(), l.color.end(), at + 4);
  if (light == nullptr) std::fill(at + 4, at + 7, 0.0f);
  at[7] = spot && l.exponent != 0.0f ? l.exponent : 1.0f;  // VRAD: exponents 0 and 1 are linear
  std::copy(l.direction.begin(), l.direction.end(), at + 8);
  at[11] = spot ? l.outer_cos : -2.0f;
  const std::array<float, 3> attenuation = l.kind == LightKind::kDirectional ? std::array<float, 3>{1, 0, 0} : l.attenuation;
  std::copy(attenuation.begin(), attenuation.end(), at + 12);
  at[15] = spot ? 1.0f : 0.0f;
}

void CBICMD_SETPIXELSHADERLOCALLIGHTING_Run(Api& api, const Instance& instance, const Ops& ops) {
  std::array<float, 4 * kLightRegisters * kLightsPerCommand> regs{};
  const std::size_t lights = std::min(instance.lights.size(), static_cast<std::size_t>(kMaxInstanceLights));
  for (int k = 0; k < kLightsPerCommand; ++k) {
    const long index = long{ops.Int(1)} + k;
    const bool present = index >= 0 && static_cast<std::size_t>(index) < lights;
    PackLight(present ? &instance.lights[static_cast<std::size_t>(index)] : nullptr, &regs[static_cast<std::size_t>(4 * kLightRegisters * k)]);
  }
  api.SetPixelShaderConstant(ops.Int(0), regs.data(), kLightRegisters * kLightsPerCommand);
}

void CBICMD_SETPIXELSHADERAMBIENTLIGHTCUBE_Run(Api& api, const Instance& instance, const Ops& ops) {
  std::array<float, 4 * 6> regs{};
  for (std::size_t face = 0; face < 6; ++face) {
    std::copy(instance.ambient_cube[face].begin(), instance.ambient_cube[face].end(), &regs[4 * face]);
  }
  api.SetPixelShaderConstant(ops.Int(0), regs.data(), 6);
}

void CBICMD_SETVERTEXSHADERMODELTOWORLD_Run(Api& api, const Instance& instance, const Ops& ops) {
  api.SetVertexShaderConstant(ops.Int(0), instance.model_to_world.data(), 3);
}

void CBICMD_BIND_ENV_CUBEMAP_TEXTURE_Run(Api& api, const Instance& instance, const Ops& ops) {
  api.BindTexture(static_cast<Sampler_t>(ops.Int(0)), instance.env_cubemap);
}

#define P9_OPERAND(type, name) OperandSpec{OperandType::type, name, 1}
#define P9_REGISTERS(type, name, span) OperandSpec{OperandType::type, name, span}

std::vector<CommandSpec> MakeStaticSpecs() {
  std::vector<CommandSpec> specs;
#define P9_CBCMD(name, ...) specs.push_back(CommandSpec{#name, {__VA_ARGS__}, &name##_Run});
#include "shaderapi/commandbuffer_ops.inc"
#undef P9_CBCMD
  return specs;
}

std::vector<CommandSpec> MakeInstanceSpecs() {
  std::vector<CommandSpec> specs;
#define P9_CBICMD(name, ...) specs.push_back(CommandSpec{#name, {__VA_ARGS__}, &name##_Run});
#include "shaderapi/instancecommand_ops.inc"
#undef P9_CBICMD
  return specs;
}

#undef P9_OPERAND
#undef P9_REGISTERS

}  // namespace

const std::vector<CommandSpec>& BuiltinSpecs(CommandBufferKind kind) {
  static const std::vector<CommandSpec> static_specs = MakeStaticSpecs();
  static const std::vector<CommandSpec> instance_specs = MakeInstanceSpecs();
  return kind == CommandBufferKind::kStatic ? static_specs : instance_specs;
}

SpecRef FindCommandSpec(CommandBufferKind kind, std::uint32_t opcode) {
  const std::vector<CommandSpec>& builtin = BuiltinSpecs(kind);
  if (opcode < builtin.size()) return SpecRef{&builtin[opcode], nullptr};
  if (kind == CommandBufferKind::kInstance) return FindRegisteredInstanceCommand(opcode);
  return {};
}

}  // namespace p9
