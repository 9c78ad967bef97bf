// The device reads what the CPU mirror reads: the packed texture uploaded as a 2D float texture,
// fetched in a pixel shader through geometry_texel.inc, written to an RGBA32F target and compared
// bit for bit with FetchGeometry*. Also the contrast: edge coordinates (i / width) on the device.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "shaderapi/fullscreenquad.h"
#include "shaderapi/ishaderapi.h"
#include "shadercompile/shaderloader.h"
#include "texturepack/fetch.h"
#include "texturepack/glsl.h"
#include "tp_helpers.h"

namespace p9 {
namespace {


// Pixel (x, y) of the target shows texel x of row y; c0 = (width, rows).
constexpr const char* kTexelPs = R"(#version 450
#include "texturepack/geometry_texel.inc"
layout(binding = 0) uniform sampler2D Geometry;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_GeometrySize; };
layout(location = 0) out vec4 o;
void main() { o = p9GeometryTexel(Geometry, g_GeometrySize.xy, int(gl_FragCoord.y), int(gl_FragCoord.x)); }
)";

// Pixel (x, y): item x of row y decoded as its mode says: plane x, or vertex x % 3 of triangle
// x / 3 with w = mode; a convex row's edge ends after its planes with w = edge count; (-1, -1, -1, flags) past them. The count comes from the
// header, as a volume shader's loop bound does.
constexpr const char* kDecodePs = R"(#version 450
#include "texturepack/geometry_texel.inc"
layout(binding = 0) uniform sampler2D Geometry;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_GeometrySize; };
layout(location = 0) out vec4 o;
void main() {
  int x = int(gl_FragCoord.x), row = int(gl_FragCoord.y);
  ivec4 header = p9GeometryHeader(Geometry, g_GeometrySize.xy, row);
  int edgeTexel = x - header.x;
  if (header.y == P9_GEOMETRY_MODE_CONVEX) {
    o = x < header.x ? p9GeometryPlane(Geometry, g_GeometrySize.xy, row, x) : vec4(-1.0, -1.0, -1.0, float(header.z));
    if (x >= header.x && edgeTexel < 2 * header.w)
      o = vec4(p9GeometryEdge(Geometry, g_GeometrySize.xy, row, header.x, edgeTexel / 2, edgeTexel % 2), float(header.w));
  } else {
    o = x < 3 * header.x ? vec4(p9GeometryVertex(Geometry, g_GeometrySize.xy, row, x / 3, x % 3), float(header.y))
                         : vec4(-1.0, -1.0, -1.0, float(header.z));
  }
}
)";

// The dissertation's addressing: texel x of row y at its top-left corner (x / width, y / rows).
constexpr const char* kEdgePs = R"(#version 450
layout(binding = 0) uniform sampler2D Geometry;
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_GeometrySize; };
layout(location = 0) out vec4 o;
void main() { o = textureLod(Geometry, vec2(floor(gl_FragCoord.xy) / g_GeometrySize.xy), 0.0); }
)";

class GeometryRender : public ::testing::Test {
 protected:
  void SetUp() override {
    api = CreateShaderAPIOSMesa();
    api->SetErrorHandler([this](std::string_view message) { device_errors.emplace_back(message); });
  }
  void TearDown() override { EXPECT_TRUE(device_errors.empty()) << device_errors.front(); }

  // Renders a target_width x texture.rows RGBA32F image with `ps` reading `texture` as a 2D
  // texture of its precision's format.
  Image Render(const std::string& ps_glsl, const GeometryTexture& texture, int target_width, TextureFilter filter = TextureFilter::kPoint) {
    const ImageFormat format = texture.precision == GeometryPrecision::kRGBA16F ? ImageFormat::kRGBA16F : ImageFormat::kRGBA32F;
    const auto geometry = api->CreateTexture({"geometry", TextureType::k2D, format, texture.width, texture.rows, 1, false});
    Image pixels(texture.width, texture.rows);
    pixels.pixels = texture.texels;
    api->UploadTexture(geometry, 0, 0, pixels);
    const auto target = api->CreateTexture({"rt", TextureType::k2D, ImageFormat::kRGBA32F, target_width, texture.rows, 1, true});
    const auto ps = CreateShaderFromGlsl(*api, "geometry_ps", ShaderStage::kPixel, InlineGeometryGlslInclude(ps_glsl));
    const auto vs = CreateShaderFromGlsl(*api, "geometry_vs", ShaderStage::kVertex, kFullscreenQuadVs);
    BeginFullscreenPass(*api, target);
    SamplerState sampler;
    sampler.min_filter = sampler.mag_filter = filter;
    sampler.mip_filter = TextureFilter::kNone;
    sampler.address_u = sampler.address_v = TextureAddress::kClamp;
    api->SetSamplerState(SHADER_SAMPLER0, sampler);
    api->BindTexture(SHADER_SAMPLER0, geometry);
    const float size[4] = {static_cast<float>(texture.width), static_cast<float>(texture.rows), 0, 0};
    api->SetPixelShaderConstant(0, size, 1);
    api->SetVertexShader(vs);
    api->SetPixelShader(ps);
    api->Draw(CreateFullscreenQuad(*api));
    return api->ReadRenderTarget(target, 0);
  }

  std::unique_ptr<IShaderAPI> api;
  std::vector<std::string> device_errors;
};

// 2048 rows (one per sample at the required minimum), alternating boxes of planes and triangles
// at far-apart origins, some with flags.
GeometryTexture ManyRows(GeometryPrecision precision) {
  std::vector<GeometryRowInput> rows;
  for (int i = 0; i < 2048; ++i) {
    const glm::dvec3 origin(-16000.0 + i * 15.625, 5000.0 - i * 3.3, (i % 17) * 100.1);
    const glm::dvec3 lo(-100.3 - i % 7, -64.1, -0.5 - i % 3), hi(33.3 + i % 11, 64.7, 128.9);
    rows.push_back(i % 2 ? test::BoxTriangles(origin, lo, hi) : test::BoxPlanes(origin, lo, hi));
    if (i % 2 == 0) rows.back().planes.resize(static_cast<std::size_t>(1 + i % 6));  // 1..6 planes
    rows.back().flags = static_cast<std::uint32_t>(i % 4);
  }
  GeometryPackOptions options;
  options.precision = precision;
  auto result = PackGeometry(rows, options);
  EXPECT_TRUE(result.ok());
  return std::move(*result.texture);
}

class GeometryRenderPrecision : public GeometryRender, public ::testing::WithParamInterface<GeometryPrecision> {};

TEST_P(GeometryRenderPrecision, ShaderFetchEqualsCpuFetchBitForBit) {
  const GeometryTexture texture = ManyRows(GetParam());
  ASSERT_EQ(texture.rows, 2048);
  const Image image = Render(kTexelPs, texture, texture.width);
  ASSERT_EQ(image.width, texture.width);
  ASSERT_EQ(image.height, texture.rows);
  int mismatches = 0;
  for (int r = 0; r < texture.rows; ++r)
    for (int i = 0; i < texture.width; ++i) {
      const glm::vec4 cpu = FetchGeometryTexel(texture, r, i);
      for (int c = 0; c < 4; ++c)
        if (test::Bits(image.At(i, r)[c]) != test::Bits(cpu[c]) && mismatches++ < 10)
          ADD_FAILURE() << "row " << r << " texel " << i << " channel " << c << ": device " << image.At(i, r)[c] << ", CPU " << cpu[c];
    }
  EXPECT_EQ(mismatches, 0);
}

TEST_P(GeometryRenderPrecision, ShaderDecodeEqualsCpuDecodeBitForBit) {
  const GeometryTexture texture = ManyRows(GetParam());
  const int items = texture.width;  // covers every triangle vertex and some texels past the count
  const Image image = Render(kDecodePs, texture, items);
  int mismatches = 0;
  for (int r = 0; r < texture.rows; ++r) {
    const GeometryRowHeader header = FetchGeometryHeader(texture, r);
    for (int x = 0; x < items; ++x) {
      glm::vec4 cpu(-1, -1, -1, static_cast<float>(header.flags));
      if (header.mode == P9_GEOMETRY_MODE_CONVEX && x < header.count) cpu = FetchGeometryPlane(texture, r, x);
      if (header.mode == P9_GEOMETRY_MODE_CONVEX && x >= header.count && x - header.count < 2 * header.edges)
        cpu = glm::vec4(FetchGeometryEdge(texture, r, (x - header.count) / 2)[static_cast<std::size_t>((x - header.count) % 2)],
                        static_cast<float>(header.edges));
      if (header.mode == P9_GEOMETRY_MODE_CONCAVE && x < 3 * header.count)
        cpu = glm::vec4(FetchGeometryTriangle(texture, r, x / 3)[static_cast<std::size_t>(x % 3)], static_cast<float>(header.mode));
      for (int c = 0; c < 4; ++c)
        if (test::Bits(image.At(x, r)[c]) != test::Bits(cpu[c]) && mismatches++ < 10)
          ADD_FAILURE() << "row " << r << " item " << x << " channel " << c << ": device " << image.At(x, r)[c] << ", CPU " << cpu[c];
    }
  }
  EXPECT_EQ(mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(Precisions, GeometryRenderPrecision, ::testing::Values(GeometryPrecision::kRGBA32F, GeometryPrecision::kRGBA16F),
                         [](const auto& p) { return std::string(GeometryPrecisionName(p.param)); });

// Every texel holds its own index, so a wrong selection is visible as a different number.
GeometryTexture Numbered(int width, int rows) {
  GeometryTexture t;
  t.width = width;
  t.rows = rows;
  t.texels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(rows) * 4);
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < width; ++i) t.Texel(r, i)[0] = static_cast<float>(i), t.Texel(r, i)[1] = static_cast<float>(r);
  return t;
}

int WrongTexels(const Image& image, const GeometryTexture& texture) {
  int wrong = 0;
  for (int r = 0; r < texture.rows; ++r)
    for (int i = 0; i < texture.width; ++i) wrong += image.At(i, r)[0] != static_cast<float>(i) || image.At(i, r)[1] != static_cast<float>(r);
  return wrong;
}

// Where the dissertation's edge addressing goes wrong: 3000 is a width where float rounding of
// i / 3000 * 3000 falls below i for 176 of the 3000 indices; 97 rows likewise for some rows.
TEST_F(GeometryRender, EdgeAddressingIsWrongOrAmbiguousWhereCentresAreExact) {
  const GeometryTexture texture = Numbered(3000, 97);
  const int total = texture.width * texture.rows;
  EXPECT_EQ(WrongTexels(Render(kTexelPs, texture, texture.width), texture), 0);
  // Point filtering at the edge selects whichever texel the rounding of i / width * width gives.
  const int device = WrongTexels(Render(kEdgePs, texture, texture.width), texture);
  int cpu = 0;
  for (int r = 0; r < texture.rows; ++r)
    for (int i = 0; i < texture.width; ++i) {
      const glm::vec4 t = SampleGeometryNearest(texture, static_cast<float>(i) / static_cast<float>(texture.width),
                                                static_cast<float>(r) / static_cast<float>(texture.rows));
      cpu += t.x != static_cast<float>(i) || t.y != static_cast<float>(r);
    }
  EXPECT_GT(cpu, 0);
  EXPECT_GT(device, 0);
  // With bilinear filtering (the D3D9 default) an edge is the midpoint between two texels: nearly
  // every fetch is a blend of neighbours.
  const int blended = WrongTexels(Render(kEdgePs, texture, texture.width, TextureFilter::kLinear), texture);
  EXPECT_GT(blended, total / 2);
  // Not asserted: whether bilinear filtering at centres is exact depends on the device's weight
  // precision (it is not on llvmpipe), which is why the geometry sampler must be point-filtered.
  const int linear_centres = WrongTexels(Render(kTexelPs, texture, texture.width, TextureFilter::kLinear), texture);
  std::printf("edge addressing, %d texels: %d wrong with point filtering on the device, %d in the CPU mirror, %d with bilinear; "
              "centres with bilinear: %d wrong\n", total, device, cpu, blended, linear_centres);
}

}  // namespace
}  // namespace p9
