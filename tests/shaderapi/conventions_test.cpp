// The D3D9 conventions shader math depends on (docs/architecture.md "Conventions").
#include <array>

#include "gl_fixture.h"

namespace p9 {
namespace {

using Vec3 = std::array<float, 3>;

TEST_F(GlTest, TextureRowZeroIsTheTopOfTheImageAndOfTheTarget) {
  const auto images = testscene::RenderTestScene(*api, 8);
  ASSERT_TRUE(errors.empty()) << errors.front();
  const Image& textured = images[1].image;
  ASSERT_EQ(images[1].name, "textured");
  EXPECT_FLOAT_EQ(textured.At(0, 0)[0], 1.0f);  // top-left red
  EXPECT_FLOAT_EQ(textured.At(7, 0)[1], 1.0f);  // top-right green
  EXPECT_FLOAT_EQ(textured.At(0, 7)[2], 1.0f);  // bottom-left blue
  EXPECT_FLOAT_EQ(textured.At(0, 7)[0], 0.0f);
  EXPECT_FLOAT_EQ(textured.At(7, 7)[0], 1.0f);  // bottom-right white
  EXPECT_FLOAT_EQ(textured.At(7, 7)[2], 1.0f);
}

TEST_F(GlTest, ClockwiseTrianglesAreFrontFacingAsInD3D9) {
  const auto images = testscene::RenderTestScene(*api, 32);
  const Image& winding = images[3].image;
  ASSERT_EQ(images[3].name, "winding");
  EXPECT_GT(winding.At(9, 20)[1], 0.5f) << "the clockwise triangle (left) must be drawn";
  EXPECT_LT(winding.At(23, 20)[1], 0.01f) << "the counter-clockwise triangle (right) must be culled";
}

TEST_F(GlTest, FloatTargetsKeepValuesOutsideZeroToOne) {
  const auto images = testscene::RenderTestScene(*api, 16);
  const Image& hdr = images[4].image;
  ASSERT_EQ(images[4].name, "float");
  for (int y = 0; y < 16; y += 5) {
    for (int x = 0; x < 16; x += 5) {
      const auto expected = testscene::FloatTargetValue(x, y, 16);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(hdr.At(x, y)[c], expected[static_cast<std::size_t>(c)], 1e-3f) << x << "," << y << " c" << c;
    }
  }
}

TEST_F(GlTest, ClipSpaceDepthRunsFromZeroToOne) {
  // z = 0.25 with w = 1 must land at depth 0.25 (D3D9), not 0.625 (GL's -1..1 mapping), so a
  // GREATER test against 0.5 fails and LESS passes.
  const ShaderHandle vs = Vs(R"(#version 450
layout(location = 0) in vec3 in_position;
void main() { gl_Position = vec4(in_position.xy, 0.25, 1.0); }
)");
  const ShaderHandle ps = Ps("#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(1); }\n");
  const auto color = api->CreateTexture({"rt", TextureType::k2D, ImageFormat::kRGBA8, 4, 4, 1, true});
  const auto depth = api->CreateTexture({"depth", TextureType::k2D, ImageFormat::kDepth24, 4, 4, 1, true});
  const MeshHandle mesh = CreateFullscreenQuad(*api);
  auto draw_with = [&](CompareFunc func) {
    const float clear[4] = {0, 0, 0, 0};
    api->SetRenderTarget(color, 0, depth);
    api->ClearBuffers(true, true, clear, 0.5f);
    ShadowState state;
    state.depth_func = func;
    api->SetShadowState(state);
    api->SetVertexShader(vs);
    api->SetPixelShader(ps);
    api->Draw(mesh);
    return api->ReadRenderTarget(color, 0).At(1, 1)[0];
  };
  EXPECT_FLOAT_EQ(draw_with(CompareFunc::kLess), 1.0f);
  EXPECT_FLOAT_EQ(draw_with(CompareFunc::kGreater), 0.0f);
  EXPECT_TRUE(errors.empty());
}

// D3D9 / GL cube face layout: for each face, the direction that lands in the upper-left quarter
// of that face's image (row 0 = top, column 0 = left).
struct FaceCase {
  CubeFace face;
  Vec3 major, up, left;
};

TEST_F(GlTest, CubemapFacesFollowTheD3D9Layout) {
  const auto cube = api->CreateTexture({"cube", TextureType::kCube, ImageFormat::kRGBA8, 8, 8, 1, false});
  for (int face = 0; face < 6; ++face) {
    Image image(8, 8);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        float* p = image.At(x, y);
        p[0] = static_cast<float>(face) / 8.0f;  // which face
        p[1] = y < 4 ? 1.0f : 0.5f;              // upper / lower half
        p[2] = x < 4 ? 1.0f : 0.5f;              // left / right half
        p[3] = 1;
      }
    api->UploadTexture(cube, face, 0, image);
  }
  const ShaderHandle ps = Ps(R"(#version 450
layout(binding = 0) uniform samplerCube Cube;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_Direction; };
layout(location = 0) out vec4 o;
void main() { o = texture(Cube, g_Direction.xyz); }
)");
  SamplerState point;
  point.min_filter = point.mag_filter = TextureFilter::kPoint;
  point.mip_filter = TextureFilter::kNone;
  api->SetSamplerState(SHADER_SAMPLER0, point);
  api->BindTexture(SHADER_SAMPLER0, cube);
  const FaceCase cases[] = {
      {CubeFace::kPosX, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {CubeFace::kNegX, {-1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
      {CubeFace::kPosY, {0, 1, 0}, {0, 0, -1}, {-1, 0, 0}}, {CubeFace::kNegY, {0, -1, 0}, {0, 0, 1}, {-1, 0, 0}},
      {CubeFace::kPosZ, {0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}, {CubeFace::kNegZ, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  for (const FaceCase& c : cases) {
    for (const float sign : {1.0f, -1.0f}) {
      float dir[4] = {0, 0, 0, 0};
      for (std::size_t i = 0; i < 3; ++i) dir[i] = c.major[i] + sign * 0.5f * (c.up[i] + c.left[i]);
      api->SetPixelShaderConstant(0, dir, 1);
      const Image out = RenderQuad(ps, ImageFormat::kRGBA8, 2);
      const float* p = out.At(0, 0);
      const int face = static_cast<int>(c.face);
      EXPECT_NEAR(p[0], static_cast<float>(face) / 8.0f, 0.01f) << "face " << face;
      EXPECT_NEAR(p[1], sign > 0 ? 1.0f : 0.5f, 0.01f) << "face " << face << " vertical";
      EXPECT_NEAR(p[2], sign > 0 ? 1.0f : 0.5f, 0.01f) << "face " << face << " horizontal";
    }
  }
  EXPECT_TRUE(errors.empty());
}

TEST_F(GlTest, SrgbReadIsASamplerState) {
  const auto tex = api->CreateTexture({"gray", TextureType::k2D, ImageFormat::kRGBA8, 1, 1, 1, false});
  Image gray(1, 1);
  gray.pixels = {0.5f, 0.5f, 0.5f, 1.0f};
  api->UploadTexture(tex, 0, 0, gray);
  const ShaderHandle ps = Ps(R"(#version 450
layout(binding = 0) uniform sampler2D T;
layout(location = 0) out vec4 o;
void main() { o = texture(T, vec2(0.5)); }
)");
  api->BindTexture(SHADER_SAMPLER0, tex);
  SamplerState linear_read;
  api->SetSamplerState(SHADER_SAMPLER0, linear_read);
  EXPECT_NEAR(RenderQuad(ps, ImageFormat::kRGBA32F).At(0, 0)[0], 128.0f / 255.0f, 1e-3f);
  SamplerState srgb_read;
  srgb_read.srgb_read = true;
  api->SetSamplerState(SHADER_SAMPLER0, srgb_read);
  EXPECT_NEAR(RenderQuad(ps, ImageFormat::kRGBA32F).At(0, 0)[0], 0.2158f, 2e-3f);  // sRGB 128 -> linear
  EXPECT_TRUE(errors.empty());
}

}  // namespace
}  // namespace p9
