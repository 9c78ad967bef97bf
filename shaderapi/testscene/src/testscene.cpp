#include "testscene/testscene.h"

#include "shaderapi/fullscreenquad.h"
#include "shadercompile/shaderloader.h"

namespace p9::testscene {
namespace {

// Vertex shader: position through the matrix in c0..c3 (rows, dp4 as in D3D9's m4x4).
constexpr const char* kVertexShader = R"(#version 450
layout(location = 0) in vec3 in_position;
layout(location = 4) in vec2 in_texcoord0;
layout(std140, binding = 0) uniform VSConstants { layout(offset = 0) vec4 cModelViewProj[4]; };
layout(location = 0) out vec2 v_texcoord;
void main() {
  vec4 p = vec4(in_position, 1.0);
  gl_Position = vec4(dot(cModelViewProj[0], p), dot(cModelViewProj[1], p), dot(cModelViewProj[2], p), dot(cModelViewProj[3], p));
  v_texcoord = in_texcoord0;
}
)";

constexpr const char* kSolidShader = R"(#version 450
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_Color; };
layout(location = 0) out vec4 out_color;
void main() { out_color = g_Color; }
)";

constexpr const char* kTexturedShader = R"(#version 450
layout(binding = 0) uniform sampler2D BaseTexture;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_Tint; };
layout(location = 0) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
void main() { out_color = texture(BaseTexture, v_texcoord) * g_Tint; }
)";

// uv -> direction: u is the longitude around +Y (u = 0 looks down +X, u = 0.25 down +Z), v the
// colatitude from +Y (v = 0 straight up).
constexpr const char* kCubeShader = R"(#version 450
layout(binding = 0) uniform samplerCube EnvCubemap;
layout(location = 0) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
void main() {
  float phi = v_texcoord.x * 6.28318530718;
  float theta = v_texcoord.y * 3.14159265359;
  vec3 dir = vec3(sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi));
  out_color = vec4(texture(EnvCubemap, dir).rgb, 1.0);
}
)";

constexpr const char* kFloatShader = R"(#version 450
layout(location = 0) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(v_texcoord.x * 2000.0 - 1000.0, -v_texcoord.y * 0.001, 65536.0 + v_texcoord.x, 1.0 / 3.0); }
)";

constexpr float kIdentityRows[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Image QuadrantTexture() {
  Image image(4, 4);
  const float colors[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) std::copy_n(colors[(y / 2) * 2 + x / 2], 4, image.At(x, y));
  return image;
}

ShaderAPITextureHandle_t CreateTestCubemap(IShaderAPI& api) {
  const ShaderAPITextureHandle_t cube = api.CreateTexture({"testscene/cube", TextureType::kCube, ImageFormat::kRGBA8, 8, 8, 1, false});
  const auto colors = CubeFaceColors();
  for (int face = 0; face < 6; ++face) {
    Image image(8, 8);
    for (int y = 0; y < 8; ++y) {
      const float scale = y < 4 ? 1.0f : 0.5f;
      for (int x = 0; x < 8; ++x) {
        float* p = image.At(x, y);
        for (int c = 0; c < 3; ++c) p[c] = colors[static_cast<std::size_t>(face)][static_cast<std::size_t>(c)] * scale;
        p[3] = 1;
      }
    }
    api.UploadTexture(cube, face, 0, image);
  }
  return cube;
}

MeshHandle CreateWindingTriangles(IShaderAPI& api) {
  MeshDesc desc;
  desc.format = VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2);
  // Left: clockwise on screen (front in D3D9). Right: counter-clockwise (culled by D3DCULL_CCW).
  desc.vertices = {-0.9f, -0.6f, 0.5f, 0, 0, -0.5f, 0.6f, 0.5f, 0, 0, -0.1f, -0.6f, 0.5f, 0, 0,
                   0.1f, -0.6f, 0.5f, 0, 0, 0.9f, -0.6f, 0.5f, 0, 0, 0.5f, 0.6f, 0.5f, 0, 0};
  return api.CreateMesh(desc);
}

struct Target {
  ShaderAPITextureHandle_t color;
  ShaderAPITextureHandle_t depth;
};

Target CreateTarget(IShaderAPI& api, const std::string& name, ImageFormat format, int size) {
  return {api.CreateTexture({name, TextureType::k2D, format, size, size, 1, true}),
          api.CreateTexture({name + "_depth", TextureType::k2D, ImageFormat::kDepth24, size, size, 1, true})};
}

Image DrawPass(IShaderAPI& api, const Target& target, ShaderHandle ps, MeshHandle mesh) {
  const float black[4] = {0, 0, 0, 1};
  api.SetRenderTarget(target.color, 0, target.depth);
  api.ClearBuffers(true, true, black, 1.0f);
  api.SetPixelShader(ps);
  api.Draw(mesh);
  return api.ReadRenderTarget(target.color, 0);
}

}  // namespace

const char* TransformVertexShaderGlsl() { return kVertexShader; }

std::array<std::array<float, 3>, 6> CubeFaceColors() {
  return {{{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}}};
}

std::array<float, 4> FloatTargetValue(int x, int y, int size) {
  const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
  const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
  return {u * 2000.0f - 1000.0f, -v * 0.001f, 65536.0f + u, 1.0f / 3.0f};
}

std::vector<RenderedImage> RenderTestScene(IShaderAPI& api, int size) {
  const ShaderHandle vs = CreateShaderFromGlsl(api, "testscene_vs", ShaderStage::kVertex, kVertexShader);
  const ShaderHandle solid = CreateShaderFromGlsl(api, "testscene_solid_ps", ShaderStage::kPixel, kSolidShader);
  const ShaderHandle textured = CreateShaderFromGlsl(api, "testscene_textured_ps", ShaderStage::kPixel, kTexturedShader);
  const ShaderHandle cube = CreateShaderFromGlsl(api, "testscene_cube_ps", ShaderStage::kPixel, kCubeShader);
  const ShaderHandle hdr = CreateShaderFromGlsl(api, "testscene_float_ps", ShaderStage::kPixel, kFloatShader);
  const MeshHandle quad = CreateFullscreenQuad(api);
  const MeshHandle triangles = CreateWindingTriangles(api);
  const Target ldr = CreateTarget(api, "testscene/rt_ldr", ImageFormat::kRGBA8, size);
  const Target fp32 = CreateTarget(api, "testscene/rt_float", ImageFormat::kRGBA32F, size);

  api.SetShadowState(ShadowState{});
  api.SetVertexShader(vs);
  api.SetVertexShaderConstant(0, kIdentityRows, 4);
  std::vector<RenderedImage> out;

  const float color[4] = {0.2f, 0.4f, 0.8f, 1.0f};
  api.SetPixelShaderConstant(0, color, 1);
  out.push_back({"solid", DrawPass(api, ldr, solid, quad), false});

  const ShaderAPITextureHandle_t quadrants = api.CreateTexture({"testscene/quadrants", TextureType::k2D, ImageFormat::kRGBA8, 4, 4, 1, false});
  api.UploadTexture(quadrants, 0, 0, QuadrantTexture());
  SamplerState point;
  point.min_filter = point.mag_filter = TextureFilter::kPoint;
  point.mip_filter = TextureFilter::kNone;
  point.address_u = point.address_v = TextureAddress::kClamp;
  api.SetSamplerState(SHADER_SAMPLER0, point);
  api.BindTexture(SHADER_SAMPLER0, quadrants);
  const float white[4] = {1, 1, 1, 1};
  api.SetPixelShaderConstant(0, white, 1);
  out.push_back({"textured", DrawPass(api, ldr, textured, quad), false});

  api.BindTexture(SHADER_SAMPLER0, CreateTestCubemap(api));
  out.push_back({"cube", DrawPass(api, ldr, cube, quad), false});

  const float green[4] = {0.1f, 0.9f, 0.3f, 1.0f};
  api.SetPixelShaderConstant(0, green, 1);
  out.push_back({"winding", DrawPass(api, ldr, solid, triangles), false});

  out.push_back({"float", DrawPass(api, fp32, hdr, quad), true});
  api.SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  return out;
}

}  // namespace p9::testscene
