// CBICMD_* built-ins, the run-time registry, and a command added by a dlopen'd library.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <stdexcept>
#include <thread>

#include "cb_test_util.h"
#include "shaderapi/instancecommands.h"
#include "shaderapi/instancecontext.h"

namespace p9::testing {
namespace {

InstanceContext SampleInstance(ShaderAPITextureHandle_t cubemap) {
  InstanceContext instance;
  instance.model_to_world = {1, 0, 0, 10, 0, 2, 0, 20, 0, 0, 3, 30};
  instance.env_cubemap = cubemap;
  for (std::size_t face = 0; face < 6; ++face) {
    const float f = static_cast<float>(face);
    instance.ambient_cube[face] = {f, f + 0.5f, f + 0.25f};
  }
  for (int i = 0; i < 5; ++i) {  // one more than CBICMD_SETPIXELSHADERLOCALLIGHTING passes
    const float f = static_cast<float>(i);
    InstanceLight light;
    light.position = {f, 0, 1}, light.color = {1, f, 0}, light.attenuation = {1, f, 2};
    instance.lights.push_back(light);
  }
  // Light 1 a spot (cones 0.9 and 0.5, exponent 3), light 2 the sun.
  instance.lights[1].kind = LightKind::kSpot, instance.lights[1].direction = {0, 1, 0};
  instance.lights[1].inner_cos = 0.75f, instance.lights[1].outer_cos = 0.5f, instance.lights[1].exponent = 3;
  instance.lights[2].kind = LightKind::kDirectional, instance.lights[2].direction = {0, 0, -1};
  return instance;
}

TEST(InstanceCommands, BuiltinsWriteTheInstanceData) {
  FakeShaderAPI api;
  const ShaderAPITextureHandle_t cube = api.CreateTexture({.name = "env_a", .type = TextureType::kCube});
  api.ClearCalls();
  CInstanceCommandBufferBuilder builder;
  builder.SetPixelShaderAmbientLightCube(10);
  builder.SetPixelShaderLocalLighting(20);
  builder.SetPixelShaderLocalLighting(28, 2);
  builder.SetVertexShaderModelToWorld(40);
  builder.BindEnvCubemapTexture(SHADER_SAMPLER5);
  builder.End();
  const CommandBuffer buffer = builder.Take();
  EXPECT_EQ(Disassemble(buffer),
            "instance command buffer, 52 bytes\n"
            "  0000: CBICMD_SETPIXELSHADERAMBIENTLIGHTCUBE register=c10..c15\n"
            "  0008: CBICMD_SETPIXELSHADERLOCALLIGHTING register=c20..c27 first=0\n"
            "  0020: CBICMD_SETPIXELSHADERLOCALLIGHTING register=c28..c35 first=2\n"
            "  0032: CBICMD_SETVERTEXSHADERMODELTOWORLD register=c40..c42\n"
            "  0040: CBICMD_BIND_ENV_CUBEMAP_TEXTURE sampler=s5\n"
            "  0048: CBICMD_END\n");
  ASSERT_TRUE(RunInstanceCommandBuffer(buffer, SampleInstance(cube), api));
  EXPECT_EQ(api.Calls(),
            (CallLog{
                "SetPixelShaderConstant(c10, 6: (0 0.5 0.25 0) (1 1.5 1.25 0) (2 2.5 2.25 0) (3 3.5 3.25 0) (4 4.5 4.25 0) "
                "(5 5.5 5.25 0))",
                // A point light: (position, 1), (colour, 1), (direction, -2), (attenuation, 0); the spot:
                // 1 / (0.75 - 0.5) = 4, exponent 3, outer cos 0.5, kind 1; the sun 10^8 units up, no
                // falloff; light 4 is past the four an instance passes.
                "SetPixelShaderConstant(c20, 8: (0 0 1 1) (1 0 0 1) (0 0 -1 -2) (1 0 2 0) (1 0 1 4) (1 1 0 3) (0 1 0 0.5) (1 1 2 1))",
                "SetPixelShaderConstant(c28, 8: (-0 -0 1e+08 1) (1 2 0 1) (0 0 -1 -2) (1 0 0 0) (3 0 1 1) (1 3 0 1) (0 0 -1 -2) (1 3 2 0))",
                "SetVertexShaderConstant(c40, 3: (1 0 0 10) (0 2 0 20) (0 0 3 30))",
                "BindTexture(s5, env_a)",
            }));
}

TEST(InstanceCommands, UnusedLightsAreBlack) {
  FakeShaderAPI api;
  InstanceContext instance;
  InstanceLight light;
  light.position = {1, 2, 3}, light.color = {4, 5, 6};
  instance.lights.push_back(light);
  CInstanceCommandBufferBuilder builder;
  builder.SetPixelShaderLocalLighting(0);
  builder.End();
  ASSERT_TRUE(RunInstanceCommandBuffer(builder.Buffer(), instance, api));
  EXPECT_EQ(api.Calls().at(0),
            "SetPixelShaderConstant(c0, 8: (1 2 3 1) (4 5 6 1) (0 0 -1 -2) (1 0 0 0) (0 0 0 1) (0 0 0 1) (0 0 -1 -2) (1 0 0 0))");
}

TEST(InstanceCommands, BuilderChecksRegisterSpans) {
  CInstanceCommandBufferBuilder builder;
  EXPECT_THROW(builder.SetPixelShaderAmbientLightCube(219), std::invalid_argument);
  EXPECT_THROW(builder.SetPixelShaderLocalLighting(217), std::invalid_argument);
  EXPECT_THROW(builder.SetVertexShaderModelToWorld(254), std::invalid_argument);
  EXPECT_THROW(builder.BindEnvCubemapTexture(static_cast<Sampler_t>(-1)), std::invalid_argument);
  builder.SetPixelShaderAmbientLightCube(218);
  builder.SetPixelShaderLocalLighting(216);
  builder.SetVertexShaderModelToWorld(253);
  EXPECT_THROW(builder.Emit(CBICMD_JUMP, {std::uint32_t{0}}), std::invalid_argument);
  EXPECT_THROW(builder.Emit(0x7fff0000, {}), std::invalid_argument);
}

void Noop(IShaderDynamicAPI&, const InstanceContext&, const InstanceCommandOperands&) {}

TEST(InstanceRegistry, SameNameSameLayoutGivesTheSameOpcode) {
  const std::vector<OperandSpec> layout = {{OperandType::kPixelRegister, "register", 2}, {OperandType::kFloat, "scale", 1}};
  const InstanceCommandRegistration first = RegisterInstanceCommand("TEST_SAME", layout, Noop);
  ASSERT_TRUE(first.ok()) << first.error;
  EXPECT_GE(first.opcode, static_cast<std::uint32_t>(CBICMD_COUNT));
  const InstanceCommandRegistration again = RegisterInstanceCommand("TEST_SAME", layout, Noop);
  ASSERT_TRUE(again.ok()) << again.error;
  EXPECT_EQ(again.opcode, first.opcode);
  EXPECT_EQ(FindInstanceCommand("TEST_SAME"), first.opcode);
  EXPECT_EQ(InstanceCommandName(first.opcode), "TEST_SAME");
  EXPECT_EQ(FindInstanceCommand("CBICMD_BIND_ENV_CUBEMAP_TEXTURE"), static_cast<std::uint32_t>(CBICMD_BIND_ENV_CUBEMAP_TEXTURE));
  EXPECT_EQ(FindInstanceCommand("TEST_NEVER_REGISTERED"), std::nullopt);
  EXPECT_EQ(InstanceCommandName(0x7fffffff), "");

  const InstanceCommandRegistration other = RegisterInstanceCommand("TEST_SAME", {{OperandType::kInt32, "x", 1}}, Noop);
  EXPECT_FALSE(other.ok());
  EXPECT_EQ(other.error, "RegisterInstanceCommand('TEST_SAME'): already registered with a different operand layout");
}

TEST(InstanceRegistry, RefusesBadRegistrations) {
  auto refused = [](std::string name, std::vector<OperandSpec> layout, InstanceCommandHandler handler = Noop) {
    const InstanceCommandRegistration r = RegisterInstanceCommand(std::move(name), std::move(layout), std::move(handler));
    EXPECT_FALSE(r.ok());
    return r.error;
  };
  EXPECT_EQ(refused("", {}), "RegisterInstanceCommand(''): empty name");
  EXPECT_EQ(refused("TEST_NO_HANDLER", {}, nullptr), "RegisterInstanceCommand('TEST_NO_HANDLER'): no handler");
  EXPECT_EQ(refused("CBICMD_END", {}), "RegisterInstanceCommand('CBICMD_END'): name of a built-in command");
  EXPECT_EQ(refused("TEST_ARRAY", {{OperandType::kPixelFloat4s, "regs", 1}}),
            "RegisterInstanceCommand('TEST_ARRAY'): operand 'regs' must be a scalar type other than kTarget");
  EXPECT_EQ(refused("TEST_TARGET", {{OperandType::kTarget, "t", 1}}),
            "RegisterInstanceCommand('TEST_TARGET'): operand 't' must be a scalar type other than kTarget");
  EXPECT_EQ(refused("TEST_SPAN", {{OperandType::kPixelRegister, "r", 0}}),
            "RegisterInstanceCommand('TEST_SPAN'): operand 'r' span 0 outside 1..224");
  EXPECT_EQ(refused("TEST_MANY", std::vector<OperandSpec>(9, OperandSpec{})),
            "RegisterInstanceCommand('TEST_MANY'): 9 operands, at most 8 allowed");
}

TEST(InstanceRegistry, ConcurrentRegistrationHandsOutDistinctOpcodes) {
  constexpr int kThreads = 8, kNames = 40;
  std::vector<std::vector<std::uint32_t>> opcodes(kThreads);
  std::vector<std::uint32_t> shared(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([t, &opcodes, &shared] {
      for (int n = 0; n < kNames; ++n) {
        const auto r = RegisterInstanceCommand("TEST_CONC_" + std::to_string(t) + "_" + std::to_string(n), {}, Noop);
        opcodes[static_cast<std::size_t>(t)].push_back(r.ok() ? r.opcode : 0);
      }
      shared[static_cast<std::size_t>(t)] = RegisterInstanceCommand("TEST_CONC_SHARED", {}, Noop).opcode;
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::set<std::uint32_t> distinct;
  for (const auto& list : opcodes) distinct.insert(list.begin(), list.end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kThreads * kNames));
  EXPECT_FALSE(distinct.contains(0));
  EXPECT_TRUE(std::all_of(shared.begin(), shared.end(), [&](std::uint32_t op) { return op == shared[0]; }));
  EXPECT_FALSE(distinct.contains(shared[0]));
}

TEST(InstanceRegistry, EmitsAndRunsARegisteredCommandWithCheckedOperands) {
  std::string seen;
  const auto r = RegisterInstanceCommand(
      "TEST_SCALE_TINT",
      {{OperandType::kPixelRegister, "register", 2}, {OperandType::kFloat, "scale", 1}, {OperandType::kTexture, "texture", 1},
       {OperandType::kInt32, "bias", 1}},
      [&seen](IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& ops) {
        seen = std::to_string(ops.Count()) + " " + std::to_string(ops.UInt(2)) + " " + std::to_string(ops.Int(3));
        const float s = ops.Float(1);
        const float regs[8] = {s, s, s, s, static_cast<float>(instance.env_cubemap), 0, 0, 0};
        api.SetPixelShaderConstant(ops.Int(0), regs, 2);
      });
  ASSERT_TRUE(r.ok()) << r.error;
  CInstanceCommandBufferBuilder builder;
  builder.Emit(r.opcode, {std::int32_t{222}, 0.5f, std::uint32_t{9}, std::int32_t{-4}});
  EXPECT_THROW(builder.Emit(r.opcode, {std::int32_t{223}, 0.5f, std::uint32_t{9}, std::int32_t{0}}), std::invalid_argument)
      << "c223 + 2 registers is past the file";
  EXPECT_THROW(builder.Emit(r.opcode, {0.5f, 0.5f, std::uint32_t{9}, std::int32_t{0}}), std::invalid_argument) << "type";
  EXPECT_THROW(builder.Emit(r.opcode, {std::int32_t{0}}), std::invalid_argument) << "arity";
  builder.End();
  EXPECT_EQ(Disassemble(builder.Buffer()),
            "instance command buffer, 24 bytes\n"
            "  0000: TEST_SCALE_TINT register=c222..c223 scale=0.5 texture=9 bias=-4\n"
            "  0020: CBICMD_END\n");
  FakeShaderAPI api;
  InstanceContext instance;
  instance.env_cubemap = 3;
  ASSERT_TRUE(RunInstanceCommandBuffer(builder.Buffer(), instance, api));
  EXPECT_EQ(seen, "4 9 -4");
  EXPECT_EQ(api.Calls(), (CallLog{"SetPixelShaderConstant(c222, 2: (0.5 0.5 0.5 0.5) (3 0 0 0))"}));

  // A raw stream is checked against the registered layout too.
  ErrorCatcher catcher;
  EXPECT_FALSE(RunInstanceCommandBuffer(RawInstance({r.opcode, 223, Bits(1.0f), 0, 0, CBICMD_END}), instance, catcher.api));
  EXPECT_EQ(catcher.Last(),
            "command buffer: TEST_SCALE_TINT at byte 0: operand 'register' = 223 outside the pixel float register file for 2 "
            "registers (0..222) (instance buffer, call depth 0)");
}

using RegisterFn = unsigned (*)(char*, unsigned);

RegisterFn LoadPlugin() {
  void* library = dlopen(P9_TINT_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);  // kept loaded: its handler stays registered
  if (library == nullptr) ADD_FAILURE() << dlerror();
  if (library == nullptr) return nullptr;
  return reinterpret_cast<RegisterFn>(dlsym(library, "p9_plugin_register"));
}

TEST(InstanceRegistry, ALoadedLibraryAddsACommandWithoutEditingShaderapi) {
  ASSERT_EQ(FindInstanceCommand("SET_TEST_TINT"), std::nullopt) << "shaderapi itself knows nothing of it";
  const RegisterFn register_commands = LoadPlugin();
  ASSERT_NE(register_commands, nullptr);
  char error[256] = "";
  const std::uint32_t opcode = register_commands(error, sizeof error);
  ASSERT_NE(opcode, 0u) << error;
  EXPECT_GE(opcode, static_cast<std::uint32_t>(CBICMD_COUNT));
  EXPECT_EQ(FindInstanceCommand("SET_TEST_TINT"), opcode);
  EXPECT_EQ(register_commands(error, sizeof error), opcode) << "registering again is idempotent";

  CInstanceCommandBufferBuilder builder;
  builder.Emit(opcode, {std::int32_t{7}});
  builder.End();
  EXPECT_EQ(Disassemble(builder.Buffer()),
            "instance command buffer, 12 bytes\n"
            "  0000: SET_TEST_TINT register=c7..c7\n"
            "  0008: CBICMD_END\n");
  InstanceContext instance;
  const float tint[4] = {0.25f, 0.5f, 0.75f, 1};
  instance.extension.resize(sizeof tint);
  std::memcpy(instance.extension.data(), tint, sizeof tint);
  FakeShaderAPI api;
  ASSERT_TRUE(RunInstanceCommandBuffer(builder.Buffer(), instance, api));
  EXPECT_EQ(api.Calls(), (CallLog{"SetPixelShaderConstant(c7, 1: (0.25 0.5 0.75 1))"}));

  // The handler's own error fails the run.
  instance.extension.resize(3);
  ErrorCatcher catcher;
  EXPECT_FALSE(RunInstanceCommandBuffer(builder.Buffer(), instance, catcher.api));
  ASSERT_EQ(catcher.errors.size(), 2u);
  EXPECT_EQ(catcher.errors[0], "SET_TEST_TINT: the instance has 3 extension bytes, needs 16");
  EXPECT_EQ(catcher.errors[1],
            "command buffer: SET_TEST_TINT at byte 0: its handler reported an error (instance buffer, call depth 0)");
}

}  // namespace
}  // namespace p9::testing
