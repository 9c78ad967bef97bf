// The per-draw trace: names from SPIR-V reflection, values at draw time, bound textures, JSON.
#include <nlohmann/json.hpp>

#include "gl_fixture.h"

namespace p9 {
namespace {

constexpr const char* kTracedPs = R"(#version 450
layout(std140, binding = 1) uniform PSConstants {
  layout(offset = 336) vec4 g_EnvmapOrigin;          // c21
  layout(offset = 352) vec4 g_EnvmapParallaxObb[4];  // c22..c25
};
layout(binding = 4) uniform samplerCube EnvmapSampler;
layout(location = 0) out vec4 o;
void main() { o = texture(EnvmapSampler, g_EnvmapOrigin.xyz) + g_EnvmapParallaxObb[0] + g_EnvmapParallaxObb[3]; }
)";

TEST_F(GlTest, TraceRecordsRegistersByNameWithDrawTimeValuesAndTextures) {
  const ShaderHandle ps = Ps(kTracedPs);
  const auto cube = api->CreateTexture({"maps/test/c0_0_64", TextureType::kCube, ImageFormat::kRGBA8, 4, 4, 1, false});
  api->BindTexture(SHADER_SAMPLER4, cube);
  api->EnableTrace(true);
  const float origin[4] = {0, 0, 64, 1};
  api->SetPixelShaderConstant(21, origin, 1);
  RenderQuad(ps);
  const float moved[4] = {128, 0, 64, 1};
  api->SetPixelShaderConstant(21, moved, 1);
  api->Draw(quad);
  const auto trace = api->TakeTrace();
  ASSERT_EQ(trace.size(), 2u);
  EXPECT_EQ(trace[0].pixel_shader, "test_ps");
  ASSERT_EQ(trace[0].constants.size(), 5u);  // c21 + four OBB rows
  EXPECT_EQ(trace[0].constants[0].name, "g_EnvmapOrigin");
  EXPECT_EQ(trace[0].constants[0].reg, 21);
  EXPECT_EQ(trace[0].constants[0].value[2], 64.0f);
  EXPECT_EQ(trace[0].constants[4].name, "g_EnvmapParallaxObb[3]");
  EXPECT_EQ(trace[0].constants[4].reg, 25);
  EXPECT_EQ(trace[1].constants[0].value[0], 128.0f) << "each draw records the values it used";
  ASSERT_EQ(trace[0].textures.size(), 1u);
  EXPECT_EQ(trace[0].textures[0].sampler, 4);
  EXPECT_EQ(trace[0].textures[0].name, "maps/test/c0_0_64");
  EXPECT_EQ(trace[0].textures[0].type, "cube");
  EXPECT_EQ(trace[0].shadow_state_hash, trace[1].shadow_state_hash);
  EXPECT_EQ(trace[0].primitive_count, 2u);
  EXPECT_TRUE(api->TakeTrace().empty());
}

TEST_F(GlTest, TraceIsOffByDefaultAndExportsTheDocumentedJson) {
  const ShaderHandle ps = Ps(kTracedPs);
  RenderQuad(ps);
  EXPECT_TRUE(api->TakeTrace().empty());
  api->EnableTrace(true);
  api->Draw(quad);
  const auto json = nlohmann::json::parse(TraceToJson(api->TakeTrace()));
  EXPECT_EQ(json["version"], 2);
  ASSERT_EQ(json["draws"].size(), 1u);
  const auto& draw = json["draws"][0];
  EXPECT_EQ(draw["pixel_shader"]["name"], "test_ps");
  EXPECT_EQ(draw["pixel_shader"]["dynamic"], 0);
  EXPECT_EQ(draw["constants"][0]["register"], 21);
  EXPECT_EQ(draw["constants"][0]["stage"], "ps");
  EXPECT_EQ(draw["constants"][0]["kind"], "float");
  EXPECT_EQ(draw["textures"][0]["name"], "(none)");
  EXPECT_EQ(draw["shadow_state_hash"].get<std::string>().size(), 16u);
}

constexpr const char* kResetPs = R"(#version 450
layout(std140, binding = 1) uniform PSConstants { layout(offset = 336) vec4 g_EnvmapOrigin; };  // c21
layout(std140, binding = 3) uniform PSIntBool {
  layout(offset = 0) ivec4 g_Counts;  // i0
  layout(offset = 256) int g_Flag;    // b0
};
layout(binding = 4) uniform samplerCube EnvmapSampler;
layout(location = 0) out vec4 o;
void main() { o = texture(EnvmapSampler, vec3(1, 0, 0)) + g_EnvmapOrigin + vec4(g_Counts) * 0.125 + vec4(float(g_Flag) * 0.25); }
)";

// After ResetRegisters a draw reads, and its trace shows, what the same draw on a new device does,
// whatever was written and bound before; without it the registers persist across draws (D3D9).
TEST_F(GlTest, ResetRegistersGivesTheRegistersOfANewDevice) {
  const ShaderHandle ps = Ps(kResetPs);
  api->EnableTrace(true);
  const Image fresh = RenderQuad(ps);
  const float origin[4] = {0.5f, 0.25f, 0, 0};
  const int counts[4] = {1, 2, 3, 0};
  const int flag = 1;
  api->SetPixelShaderConstant(21, origin, 1);
  api->SetIntegerPixelShaderConstant(0, counts, 1);
  api->SetBooleanPixelShaderConstant(0, &flag, 1);
  const auto cube = api->CreateTexture({"maps/test/c0_0_64", TextureType::kCube, ImageFormat::kRGBA8, 4, 4, 1, false});
  api->BindTexture(SHADER_SAMPLER4, cube);
  const Image written = RenderQuad(ps);
  const Image kept = RenderQuad(ps);
  api->ResetRegisters();
  const Image reset = RenderQuad(ps);
  const auto trace = api->TakeTrace();
  ASSERT_EQ(trace.size(), 4u);
  ASSERT_EQ(trace[0].constants.size(), 3u);  // c21, i0, b0
  EXPECT_EQ(trace[0].constants[1].kind, "int");
  EXPECT_EQ(trace[0].constants[2].kind, "bool");
  for (const TracedConstant& c : trace[0].constants) EXPECT_EQ(c.value, (std::array<float, 4>{})) << c.name << ": a new device's registers are zero";
  EXPECT_EQ(trace[0].textures.at(0).name, "(none)");
  EXPECT_EQ(trace[1].constants[0].value[0], 0.5f);
  EXPECT_EQ(trace[1].textures.at(0).name, "maps/test/c0_0_64");
  EXPECT_EQ(trace[2].constants, trace[1].constants) << "registers persist across draws until they are reset";
  EXPECT_EQ(trace[2].textures, trace[1].textures);
  EXPECT_EQ(trace[3].constants, trace[0].constants) << "reset: every constant as on the new device";
  EXPECT_EQ(trace[3].textures, trace[0].textures) << "reset: no texture on any sampler";
  EXPECT_NE(written.pixels, fresh.pixels) << "the written registers reach the shader";
  EXPECT_EQ(kept.pixels, written.pixels);
  EXPECT_EQ(reset.pixels, fresh.pixels) << "and after the reset the shader reads a new device's registers";
  EXPECT_TRUE(errors.empty()) << errors.front();
}

}  // namespace
}  // namespace p9
