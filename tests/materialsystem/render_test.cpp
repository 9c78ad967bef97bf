// What FindTexture uploads is what the device samples: VTF orientation, DXT blocks decoded by GL,
// and VTF cube faces landing on the D3D faces (rt = +X ... dn = -Z).
#include "ms_fixture.h"
#include "shaderapi/fullscreenquad.h"
#include "shadercompile/shaderloader.h"

namespace p9 {
namespace {


class RenderTest : public MaterialSystemTest {
 protected:
  Image Render(const std::string& ps_glsl, ShaderAPITextureHandle_t texture, int size) {
    const auto ps = CreateShaderFromGlsl(*api, "ps", ShaderStage::kPixel, ps_glsl);
    const auto vs = CreateShaderFromGlsl(*api, "vs", ShaderStage::kVertex, kFullscreenQuadVs);
    const auto quad = CreateFullscreenQuad(*api);
    ITexture* target = materials->CreateNamedRenderTargetTextureEx("_rt_test", size, size, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA32F,
                                                                   MATERIAL_RT_DEPTH_NONE);
    BeginFullscreenPass(*api, target->GetTextureHandle());
    SamplerState point;
    point.min_filter = point.mag_filter = point.mip_filter = TextureFilter::kPoint;
    api->SetSamplerState(SHADER_SAMPLER0, point);
    api->BindTexture(SHADER_SAMPLER0, texture);
    api->SetVertexShader(vs);
    api->SetPixelShader(ps);
    api->Draw(quad);
    return api->ReadRenderTarget(target->GetTextureHandle(), 0);
  }
};

constexpr const char* kSample2D = R"(#version 450
layout(binding = 0) uniform sampler2D T;
layout(location = 0) in vec2 v_texcoord;
layout(location = 0) out vec4 o;
void main() { o = texture(T, v_texcoord); }
)";

TEST_F(RenderTest, VtfRowZeroIsTheTopRow) {
  test::VtfSpec spec;
  spec.width = spec.height = 2;
  // RGBA8888 rows: top = red, green; bottom = blue, white.
  std::vector<std::byte> payload;
  for (int c : {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255}) payload.push_back(static_cast<std::byte>(c));
  WriteVtf("quad.vtf", spec, payload);
  const Image image = Render(kSample2D, materials->FindTexture("quad", TEXTURE_GROUP_WORLD)->GetTextureHandle(), 2);
  EXPECT_FLOAT_EQ(image.At(0, 0)[0], 1.0f);
  EXPECT_FLOAT_EQ(image.At(1, 0)[1], 1.0f);
  EXPECT_FLOAT_EQ(image.At(0, 1)[2], 1.0f);
  EXPECT_FLOAT_EQ(image.At(1, 1)[1], 1.0f);
  EXPECT_FLOAT_EQ(image.At(1, 1)[0], 1.0f);
}

TEST_F(RenderTest, Dxt1BlocksAreDecodedByTheDevice) {
  test::VtfSpec spec;
  spec.format = VtfImageFormat::kDXT1;
  test::Bytes block;
  block.U16(0xF800), block.U16(0x001F), block.U32(0x55555555);  // every texel = colour1 (blue)
  WriteVtf("dxt1.vtf", spec, block.data);
  const Image image = Render(kSample2D, materials->FindTexture("dxt1", TEXTURE_GROUP_WORLD)->GetTextureHandle(), 4);
  EXPECT_NEAR(image.At(2, 2)[0], 0.0f, 1e-3);
  EXPECT_NEAR(image.At(2, 2)[2], 1.0f, 1e-3);
  EXPECT_NEAR(image.At(2, 2)[3], 1.0f, 1e-3);
}

TEST_F(RenderTest, VtfCubeFacesAreD3DFaces) {
  test::VtfSpec spec;
  spec.width = spec.height = 1;
  spec.flags = TEXTUREFLAGS_ENVMAP;
  std::vector<std::byte> payload;
  for (int face = 0; face < 6; ++face)
    for (int c : {face * 40, 0, 0, 255}) payload.push_back(static_cast<std::byte>(c));
  WriteVtf("cube.vtf", spec, payload);
  const auto handle = materials->FindTexture("cube", TEXTURE_GROUP_CUBE_MAP)->GetTextureHandle();
  const char* directions[6] = {"1, 0, 0", "-1, 0, 0", "0, 1, 0", "0, -1, 0", "0, 0, 1", "0, 0, -1"};
  for (int face = 0; face < 6; ++face) {
    const std::string ps = std::string(R"(#version 450
layout(binding = 0) uniform samplerCube C;
layout(location = 0) out vec4 o;
void main() { o = texture(C, vec3()") + directions[face] + ")); }\n";
    EXPECT_NEAR(Render(ps, handle, 1).At(0, 0)[0] * 255.0f, face * 40, 0.5) << "face " << face;
  }
}

}  // namespace
}  // namespace p9
