// Queued mode on the real device: many instances with different per-instance data, recorded on
// this thread and played back on the render thread, draw exactly what the immediate device draws.
#include <gtest/gtest.h>

#include "shaderapi/commandbuffer.h"
#include "shaderapi/fullscreenquad.h"
#include "shaderapi/queuedshaderapi.h"
#include "shadercompile/shaderloader.h"

namespace p9 {
namespace {

constexpr int kInstances = 200;
constexpr int kSize = 32;

constexpr const char* kVs = R"(#version 450
layout(location = 0) in vec3 in_position;
layout(std140, binding = 0) uniform VSConstants { layout(offset = 16) vec4 cModelToWorld[3]; };  // c1..c3
void main() {
  vec4 p = vec4(in_position * 0.05, 1.0);
  gl_Position = vec4(dot(cModelToWorld[0], p), dot(cModelToWorld[1], p), 0.5, 1.0);
}
)";

constexpr const char* kPs = R"(#version 450
layout(binding = 4) uniform samplerCube EnvCubemap;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 160) vec4 cAmbientCube[6]; };  // c10..c15
layout(location = 0) out vec4 o;
void main() { o = vec4(texture(EnvCubemap, vec3(1, 0, 0)).rgb * 0.5 + cAmbientCube[0].rgb * 0.5, 1.0); }
)";

struct Result {
  std::vector<DrawRecord> trace;
  Image image;
  int errors = 0;
};

// Draws kInstances small quads, each with its own model matrix, cubemap and ambient colour,
// reusing ONE InstanceContext object that is overwritten after every draw.
Result DrawInstances(IShaderAPI& api) {
  api.SetErrorHandler([](std::string_view) {});
  const ShaderHandle vs = CreateShaderFromGlsl(api, "instances_vs", ShaderStage::kVertex, kVs);
  const ShaderHandle ps = CreateShaderFromGlsl(api, "instances_ps", ShaderStage::kPixel, kPs);
  const MeshHandle quad = CreateFullscreenQuad(api);
  std::vector<ShaderAPITextureHandle_t> cubes;
  for (int c = 0; c < 4; ++c) {
    cubes.push_back(api.CreateTexture({"cube" + std::to_string(c), TextureType::kCube, ImageFormat::kRGBA8, 1, 1, 1, false}));
    Image texel(1, 1);
    texel.pixels = {c == 1 ? 1.0f : 0.0f, c == 2 ? 1.0f : 0.0f, c == 3 ? 1.0f : 0.0f, 1.0f};
    for (int face = 0; face < 6; ++face) api.UploadTexture(cubes.back(), face, 0, texel);
  }
  const auto rt = api.CreateTexture({"instances_rt", TextureType::k2D, ImageFormat::kRGBA8, kSize, kSize, 1, true});
  api.SetRenderTarget(rt, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  const float clear[4] = {0, 0, 0, 1};
  api.ClearBuffers(true, false, clear, 1.0f);
  ShadowState state;
  state.depth_test = false;
  state.cull = CullMode::kNone;
  api.SetShadowState(state);
  api.SetVertexShader(vs);
  api.SetPixelShader(ps);

  CInstanceCommandBufferBuilder builder;
  builder.SetVertexShaderModelToWorld(1);
  builder.BindEnvCubemapTexture(SHADER_SAMPLER4);
  builder.SetPixelShaderAmbientLightCube(10);
  builder.End();
  const CommandBuffer instance_buffer = builder.Take();

  api.EnableTrace(true);
  InstanceContext instance;
  for (int i = 0; i < kInstances; ++i) {
    const float x = -0.95f + 0.1f * static_cast<float>(i % 20);
    const float y = 0.95f - 0.2f * static_cast<float>(i / 20);
    instance.model_to_world = {1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, 0};
    instance.env_cubemap = cubes[static_cast<std::size_t>(i % 4)];
    instance.ambient_cube[0] = {static_cast<float>(i) / kInstances, 0.5f, 0.0f};
    EXPECT_TRUE(api.ExecuteInstanceCommandBuffer(instance_buffer, instance));
    api.Draw(quad);
    instance.env_cubemap = INVALID_SHADERAPI_TEXTURE_HANDLE;  // the caller reuses its object at once
    instance.ambient_cube[0] = {9, 9, 9};
  }
  Result result;
  result.trace = api.TakeTrace();
  result.image = api.ReadRenderTarget(rt, 0);
  result.errors = api.ErrorCount();
  return result;
}

TEST(QueuedShaderAPI, QueuedTraceAndImageEqualImmediateOnes) {
  auto immediate_api = CreateShaderAPIOSMesa();
  const Result immediate = DrawInstances(*immediate_api);
  auto queued_api = CreateQueuedShaderAPI([] { return CreateShaderAPIOSMesa(); });
  const Result queued = DrawInstances(*queued_api);

  EXPECT_EQ(immediate.errors, 0);
  EXPECT_EQ(queued.errors, 0);
  ASSERT_EQ(immediate.trace.size(), static_cast<std::size_t>(kInstances));
  ASSERT_EQ(queued.trace.size(), immediate.trace.size());
  for (std::size_t i = 0; i < immediate.trace.size(); ++i) ASSERT_EQ(queued.trace[i], immediate.trace[i]) << "draw " << i;
  EXPECT_EQ(queued.image.pixels, immediate.image.pixels);
  EXPECT_EQ(queued_api->Stats().draws, immediate_api->Stats().draws);
  EXPECT_EQ(queued_api->Stats().texture_binds, immediate_api->Stats().texture_binds);

  // Each draw saw its own instance's data, not the last one assigned.
  for (int i = 0; i < kInstances; ++i) {
    const DrawRecord& d = queued.trace[static_cast<std::size_t>(i)];
    ASSERT_EQ(d.textures.size(), 1u);
    EXPECT_EQ(d.textures[0].name, "cube" + std::to_string(i % 4)) << "draw " << i;
    const TracedConstant* ambient = nullptr;
    for (const auto& c : d.constants)
      if (c.stage == "ps" && c.reg == 10) ambient = &c;
    ASSERT_NE(ambient, nullptr);
    EXPECT_FLOAT_EQ(ambient->value[0], static_cast<float>(i) / kInstances) << "draw " << i;
  }
}

}  // namespace
}  // namespace p9
