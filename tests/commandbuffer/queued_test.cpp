// Queued mode: the same calls through CreateQueuedShaderAPI give the device the same sequence as
// calling it directly, with every argument captured at record time, on the render thread only.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <thread>

#include "cb_test_util.h"
#include "shaderapi/instancecommands.h"
#include "shaderapi/instancecontext.h"
#include "shaderapi/queuedshaderapi.h"

namespace p9::testing {
namespace {

constexpr int kInstances = 200;
constexpr int kTintRegister = 30;

// TEST_QUEUED_TINT(register): the instance's 16 extension bytes as a float4.
std::uint32_t TintOpcode() {
  static const std::uint32_t opcode =
      RegisterInstanceCommand("TEST_QUEUED_TINT", {{OperandType::kPixelRegister, "register", 1}},
                              [](IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& ops) {
                                float tint[4] = {};
                                if (instance.extension.size() != sizeof tint) return api.ReportError("TEST_QUEUED_TINT: no tint");
                                std::memcpy(tint, instance.extension.data(), sizeof tint);
                                api.SetPixelShaderConstant(ops.Int(0), tint, 1);
                              })
          .opcode;
  return opcode;
}

ShaderDesc Shader(std::string name, ShaderStage stage) {
  ShaderDesc desc;
  desc.name = std::move(name);
  desc.stage = stage;
  return desc;
}

std::array<float, 4> ExpectedTint(int i) { return {static_cast<float>(i), 0.5f, static_cast<float>(-i), 1}; }

void SetInstance(InstanceContext& instance, int i, const std::vector<ShaderAPITextureHandle_t>& cubemaps) {
  const auto f = static_cast<float>(i);
  instance.model_to_world = {1, 0, 0, f, 0, 1, 0, 2 * f, 0, 0, 1, 3 * f};
  instance.env_cubemap = cubemaps[static_cast<std::size_t>(i) % cubemaps.size()];
  instance.ambient_cube.fill({f, f, f});
  const std::array<float, 4> tint = ExpectedTint(i);
  instance.extension.resize(sizeof tint);
  std::memcpy(instance.extension.data(), tint.data(), sizeof tint);
}

struct Result {
  CallLog calls;
  std::vector<DrawRecord> trace;
};

// A frame of kInstances model draws that reuses one InstanceContext object and one constant
// array, overwriting both right after each draw is issued.
std::vector<DrawRecord> DrawScene(IShaderAPI& api) {
  std::vector<ShaderAPITextureHandle_t> cubemaps;
  for (int i = 0; i < 50; ++i) cubemaps.push_back(api.CreateTexture({.name = "env_" + std::to_string(i), .type = TextureType::kCube}));
  const ShaderAPITextureHandle_t base = api.CreateTexture({.name = "base"});
  api.SetVertexShader(api.CreateShader(Shader("model_vs30", ShaderStage::kVertex)));
  api.SetPixelShader(api.CreateShader(Shader("model_ps30", ShaderStage::kPixel)));
  const MeshHandle mesh = api.CreateMesh({.vertices = std::vector<float>(9), .indices = {0, 1, 2}});
  api.EnableTrace(true);

  const float material[8] = {1, 0.5f, 0.25f, 1, 0, 0, 0, 2};
  CCommandBufferBuilder pass;
  pass.SetPixelShaderConstant(0, material, 2);
  pass.BindTexture(SHADER_SAMPLER0, base);
  pass.SetPixelShaderIndex(1);
  pass.End();
  CInstanceCommandBufferBuilder per_instance;
  per_instance.SetVertexShaderModelToWorld(4);
  per_instance.SetPixelShaderAmbientLightCube(10);
  per_instance.BindEnvCubemapTexture(SHADER_SAMPLER3);
  per_instance.Emit(TintOpcode(), {std::int32_t{kTintRegister}});
  per_instance.End();

  InstanceContext instance;
  float per_draw[4] = {};
  for (int i = 0; i < kInstances; ++i) {
    SetInstance(instance, i, cubemaps);
    per_draw[0] = static_cast<float>(i);
    EXPECT_TRUE(api.ExecuteCommandBuffer(pass.Buffer()));
    EXPECT_TRUE(api.ExecuteInstanceCommandBuffer(per_instance.Buffer(), instance));
    api.SetPixelShaderConstant(40, per_draw, 1);
    api.Draw(mesh);
    // What a careless caller does next: reuse the objects for the next instance at once.
    instance.env_cubemap = INVALID_SHADERAPI_TEXTURE_HANDLE;
    instance.extension.assign(16, std::byte{0xff});
    instance.model_to_world.fill(-1);
    per_draw[0] = -1;
  }
  return api.TakeTrace();
}

const TracedConstant* FindConstant(const DrawRecord& draw, const std::string& stage, int reg) {
  for (const TracedConstant& c : draw.constants) {
    if (c.stage == stage && c.kind == "float" && c.reg == reg) return &c;
  }
  return nullptr;
}

TEST(QueuedShaderAPI, PlaysBackTheSameCallsAsTheImmediateDevice) {
  FakeShaderAPI immediate;
  const std::vector<DrawRecord> immediate_trace = DrawScene(immediate);

  auto queued_log = std::make_shared<CallLog>();
  FakeShaderAPI* device = nullptr;  // set on the render thread; read after Flush
  auto queued = CreateQueuedShaderAPI([&] {
    auto fake = std::make_unique<FakeShaderAPI>(queued_log);
    device = fake.get();
    return fake;
  });
  const std::vector<DrawRecord> queued_trace = DrawScene(*queued);
  queued->Flush();

  EXPECT_EQ(immediate.ErrorCount(), 0);
  EXPECT_EQ(queued->ErrorCount(), 0);
  ASSERT_EQ(immediate_trace.size(), static_cast<std::size_t>(kInstances));
  EXPECT_TRUE(queued_trace == immediate_trace);
  CallLog expected = immediate.Calls();
  expected.push_back("Flush()");
  EXPECT_TRUE(*queued_log == expected) << "first difference at call "
                                       << (std::mismatch(queued_log->begin(), queued_log->end(), expected.begin(), expected.end())
                                               .first -
                                           queued_log->begin());
  ASSERT_NE(device, nullptr);
  EXPECT_NE(device->Owner(), std::this_thread::get_id()) << "the device lives on the render thread";
  EXPECT_EQ(device->WrongThreadCalls(), 0);

  for (int i = 0; i < kInstances; ++i) {
    SCOPED_TRACE("draw " + std::to_string(i));
    const DrawRecord& draw = queued_trace[static_cast<std::size_t>(i)];
    const TracedConstant* tint = FindConstant(draw, "ps", kTintRegister);
    ASSERT_NE(tint, nullptr);
    EXPECT_EQ(tint->value, ExpectedTint(i));
    const TracedConstant* row0 = FindConstant(draw, "vs", 4);
    ASSERT_NE(row0, nullptr);
    EXPECT_EQ(row0->value[3], static_cast<float>(i));
    const TracedConstant* per_draw = FindConstant(draw, "ps", 40);
    ASSERT_NE(per_draw, nullptr);
    EXPECT_EQ(per_draw->value[0], static_cast<float>(i));
    const TracedTexture expected_env{"ps", 3, "env_" + std::to_string(i % 50), "cube"};
    EXPECT_NE(std::find(draw.textures.begin(), draw.textures.end(), expected_env), draw.textures.end());
  }
}

TEST(QueuedShaderAPI, ReturnsTheDevicesAnswersAndRunsTheErrorHandlerOnTheRenderThread) {
  auto log = std::make_shared<CallLog>();
  auto queued = CreateQueuedShaderAPI([log] { return std::make_unique<FakeShaderAPI>(log); });
  EXPECT_EQ(queued->CreateTexture({.name = "a"}), 1u);
  EXPECT_EQ(queued->CreateTexture({.name = "b"}), 2u);
  EXPECT_EQ(queued->CreateShader(Shader("s", ShaderStage::kPixel)), 1u);
  EXPECT_EQ(queued->CreateMesh({}), 1u);
  EXPECT_EQ(queued->ReadRenderTarget(1, 0).width, 1);

  std::thread::id handler_thread;
  std::string message;
  queued->SetErrorHandler([&](std::string_view m) {
    handler_thread = std::this_thread::get_id();
    message = m;
  });
  // A malformed buffer is accepted at record time and reported on playback; its draw is skipped.
  EXPECT_TRUE(queued->ExecuteCommandBuffer(Raw({CBCMD_SET_PSHINDEX, Bits(-1), CBCMD_END})));
  queued->Draw(1);
  EXPECT_EQ(queued->ErrorCount(), 2);
  EXPECT_NE(handler_thread, std::this_thread::get_id());
  EXPECT_EQ(message, "Draw skipped: a command buffer before it failed");
}

TEST(QueuedShaderAPI, CapturesConstantArraysAndImagesByValue) {
  auto log = std::make_shared<CallLog>();
  auto queued = CreateQueuedShaderAPI([log] { return std::make_unique<FakeShaderAPI>(log); });
  float values[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  int ints[4] = {1, 2, 3, 4};
  queued->SetVertexShaderConstant(2, values, 2);
  queued->SetBooleanPixelShaderConstant(0, ints, 2);
  const float clear[4] = {0.5f, 0, 0, 1};
  queued->ClearBuffers(true, false, clear, 1);
  std::vector<std::byte> blocks(8);
  queued->UploadCompressedTexture(1, 0, 0, 0x83F1, blocks, 4, 4);
  std::fill(std::begin(values), std::end(values), -1.0f);
  std::fill(std::begin(ints), std::end(ints), 0);
  blocks.clear();
  queued->SetPixelShaderConstant(0, values, 300);  // past the file: reported by the device, nothing read
  queued->Flush();
  EXPECT_EQ(*log, (CallLog{
                      "SetVertexShaderConstant(c2, 2: (1 2 3 4) (5 6 7 8))",
                      "SetBooleanPixelShaderConstant(b0, 2: (1) (2))",
                      "ClearBuffers(1, 0, 0.5 0 0 1, 1)",
                      "UploadCompressedTexture(#1?, face 0, mip 0, format 33777, 8 bytes, 4x4)",
                      "SetPixelShaderConstant(c0, 300)",
                      "ReportError(SetPixelShaderConstant: registers 0+300 out of range)",
                      "Flush()",
                  }));
}

TEST(QueuedShaderAPI, DestructionDrainsTheQueue) {
  auto log = std::make_shared<CallLog>();
  {
    auto queued = CreateQueuedShaderAPI([log] { return std::make_unique<FakeShaderAPI>(log); });
    for (int i = 0; i < 1000; ++i) queued->SetPixelShaderIndex(i);
  }
  ASSERT_EQ(log->size(), 1000u);
  EXPECT_EQ(log->back(), "SetPixelShaderIndex(999)");
}

TEST(QueuedShaderAPI, DeviceCreationFailureIsRethrown) {
  EXPECT_THROW(CreateQueuedShaderAPI([]() -> std::unique_ptr<IShaderAPI> { throw std::runtime_error("no OSMesa"); }),
               std::runtime_error);
  EXPECT_THROW(CreateQueuedShaderAPI([]() -> std::unique_ptr<IShaderAPI> { return nullptr; }), std::runtime_error);
}

}  // namespace
}  // namespace p9::testing
