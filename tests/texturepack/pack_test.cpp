// Packing: header and item layout, values relative to the sample origin, limits and refused input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "materialsystem/icubemaptexture.h"
#include "texturepack/pack.h"
#include "tp_helpers.h"

namespace p9 {
namespace {

static_assert(P9_GEOMETRY_MODE_CONVEX == static_cast<int>(ParallaxMode::kConvex));
static_assert(P9_GEOMETRY_MODE_CONCAVE == static_cast<int>(ParallaxMode::kConcave));

bool HasError(const GeometryPackResult& result, const std::string& text) {
  for (const auto& e : result.errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

std::string Errors(const GeometryPackResult& result) {
  std::string out;
  for (const auto& e : result.errors) out += e + "\n";
  return out;
}

TEST(PackGeometry, HeaderThenPlanesThenZeroPadding) {
  const GeometryRowInput rows[] = {test::BoxPlanes({0, 0, 0}, {-1, -2, -3}, {4, 5, 6}), test::BoxTriangles({0, 0, 0}, {-1, -1, -1}, {1, 1, 1})};
  GeometryRowInput flagged = rows[0];
  flagged.flags = 5;
  const GeometryRowInput all[] = {flagged, rows[1]};
  const auto result = PackGeometry(all);
  ASSERT_TRUE(result.ok()) << Errors(result);
  const GeometryTexture& t = *result.texture;
  EXPECT_EQ(t.rows, 2);
  EXPECT_EQ(t.width, 1 + 12 * 3);  // the widest row: 12 triangles
  EXPECT_EQ(t.precision, GeometryPrecision::kRGBA32F);
  ASSERT_EQ(result.layout.size(), 2u);
  EXPECT_EQ(result.layout[0].count, 6);
  EXPECT_EQ(result.layout[0].edges, 12);  // a box's
  EXPECT_EQ(result.layout[0].texel_count, 1 + 6 + 2 * 12);
  EXPECT_EQ(result.layout[1].count, 12);
  EXPECT_EQ(result.layout[1].texel_count, 37);
  EXPECT_EQ(result.layout[1].first_texel, 1);

  const float* h = t.Texel(0, P9_GEOMETRY_HEADER_TEXEL);
  EXPECT_EQ(h[0], 6.0f);
  EXPECT_EQ(h[1], 4.0f);
  EXPECT_EQ(h[2], 5.0f);
  EXPECT_EQ(h[3], 12.0f);
  const float* p1 = t.Texel(0, P9_GEOMETRY_PLANE_TEXEL(1));  // -x plane at x = -1: d = 1
  EXPECT_EQ(p1[0], -1.0f);
  EXPECT_EQ(p1[3], 1.0f);
  // The box's edges after the planes: 4 along each axis, as long as the box is (5, 7, 9).
  int along[3] = {0, 0, 0};
  for (int e = 0; e < 12; ++e) {
    const glm::vec3 a(t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 0))[0], t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 0))[1],
                      t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 0))[2]);
    const glm::vec3 b(t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 1))[0], t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 1))[1],
                      t.Texel(0, P9_GEOMETRY_EDGE_TEXEL(6, e, 1))[2]);
    const glm::vec3 d(std::abs(b.x - a.x), std::abs(b.y - a.y), std::abs(b.z - a.z));
    for (int k = 0; k < 3; ++k)
      if (d[k] > 0.0f) {
        ++along[k];
        EXPECT_EQ(d[k], (glm::vec3(5, 7, 9))[k]) << "edge " << e;
        EXPECT_EQ(d[(k + 1) % 3] + d[(k + 2) % 3], 0.0f) << "edge " << e << " is along one axis";
      }
    for (const glm::vec3& end : {a, b})
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(end[k] == (glm::vec3(-1, -2, -3))[k] || end[k] == (glm::vec3(4, 5, 6))[k]) << "edge " << e << " ends at a corner";
  }
  EXPECT_EQ(along[0], 4);
  EXPECT_EQ(along[1], 4);
  EXPECT_EQ(along[2], 4);
  for (int i = 1 + 6 + 24; i < t.width; ++i)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(t.Texel(0, i)[c], 0.0f) << "texel " << i;
  EXPECT_EQ(t.Texel(1, 0)[0], 12.0f);
  EXPECT_EQ(t.Texel(1, 0)[1], 5.0f);
}

TEST(PackGeometry, PlaneDistancesAreMeasuredFromTheSampleOrigin) {
  // A plane with a non-unit normal: it is rescaled, and d becomes the distance from the origin.
  GeometryRowInput row;
  row.origin = {100, 200, 300};
  row.planes = {{0, 0, 2, 2 * 310.0}, {3, 4, 0, 5 * 10.0}};
  const auto result = PackGeometry(std::span(&row, 1));
  ASSERT_TRUE(result.ok()) << Errors(result);
  const float* p0 = result.texture->Texel(0, P9_GEOMETRY_PLANE_TEXEL(0));
  EXPECT_EQ(p0[2], 1.0f);
  EXPECT_EQ(p0[3], 10.0f);  // z = 310 is 10 above the origin
  const float* p1 = result.texture->Texel(0, P9_GEOMETRY_PLANE_TEXEL(1));
  EXPECT_FLOAT_EQ(p1[0], 0.6f);
  EXPECT_FLOAT_EQ(p1[1], 0.8f);
  EXPECT_FLOAT_EQ(p1[3], 10.0f - (0.6f * 100 + 0.8f * 200));
}

TEST(PackGeometry, AVolumeFarFromTheWorldOriginKeepsItsPrecision) {
  // A wall 0.3 units from a sample near the edge of the map (|x| ~ 16000). Stored as a world plane
  // in float, d = 16000.3 rounds to a 2^-10 step; relative, it is 0.3 to float precision.
  const glm::dvec3 origin(15999.7, -15000.1, 12000.9);
  GeometryRowInput row = test::BoxPlanes(origin, {-0.3, -0.7, -0.05}, {0.3, 0.7, 0.05});
  const auto result = PackGeometry(std::span(&row, 1));
  ASSERT_TRUE(result.ok()) << Errors(result);
  const float stored = result.texture->Texel(0, P9_GEOMETRY_PLANE_TEXEL(0))[3];
  EXPECT_NEAR(stored, 0.3, 1e-7);
  // The world-space alternative: float(d) - float(dot(n, origin)) loses about 1e-3.
  const float world = static_cast<float>(origin.x + 0.3) - static_cast<float>(origin.x);
  EXPECT_GT(std::abs(world - 0.3), 1e-4);
  EXPECT_LT(std::abs(stored - 0.3), std::abs(world - 0.3) / 100);
}

TEST(PackGeometry, TrianglesAreThreeTexelsRelativeToTheOrigin) {
  GeometryRowInput row;
  row.origin = {-5000, 4000, 64};
  row.kind = GeometryKind::kConcaveTriangles;
  row.triangles = {{glm::dvec3(-4990, 4000, 64), glm::dvec3(-5000, 4010.5, 64), glm::dvec3(-5000, 4000, 63.25)},
                   {glm::dvec3(-5000, 4000, 64), glm::dvec3(-5001, 4000, 64), glm::dvec3(-5000, 3999, 64)}};
  const auto result = PackGeometry(std::span(&row, 1));
  ASSERT_TRUE(result.ok()) << Errors(result);
  const GeometryTexture& t = *result.texture;
  EXPECT_EQ(t.width, 7);
  const float expected[6][4] = {{10, 0, 0, 0}, {0, 10.5f, 0, 0}, {0, 0, -0.75f, 0}, {0, 0, 0, 0}, {-1, 0, 0, 0}, {0, -1, 0, 0}};
  for (int tri = 0; tri < 2; ++tri)
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 4; ++c)
        EXPECT_EQ(t.Texel(0, P9_GEOMETRY_TRIANGLE_TEXEL(tri, v))[c], expected[tri * 3 + v][c]) << tri << " " << v << " " << c;
}

TEST(PackGeometry, TwoThousandAndFortyEightRowsAndMinWidth) {
  std::vector<GeometryRowInput> rows;
  for (int i = 0; i < 2048; ++i) rows.push_back(test::BoxPlanes({i * 64.0, 0, 0}, {-8, -8, -8}, {8, 8, 8 + i % 5}));
  GeometryPackOptions options;
  options.min_width = 32;
  const auto result = PackGeometry(rows, options);
  ASSERT_TRUE(result.ok()) << Errors(result);
  EXPECT_EQ(result.texture->rows, 2048);
  EXPECT_EQ(result.texture->width, 32);
  EXPECT_EQ(result.texture->Texel(2047, P9_GEOMETRY_PLANE_TEXEL(4))[3], 8.0f + 2047 % 5);
}

TEST(PackGeometry, LimitsAreReportedWithTheirNumbers) {
  GeometryRowInput planes = test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  planes.planes.resize(256, glm::dvec4(0, 0, 1, 1));
  auto result = PackGeometry(std::span(&planes, 1));
  EXPECT_FALSE(result.ok());
  EXPECT_TRUE(HasError(result, "row 0: 256 planes; at most 255 per row")) << Errors(result);

  GeometryRowInput triangles = test::BoxTriangles({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  triangles.triangles.resize(1366, triangles.triangles[0]);
  result = PackGeometry(std::span(&triangles, 1));
  EXPECT_TRUE(HasError(result, "row 0: 1366 triangles; at most 1365 per row")) << Errors(result);
  EXPECT_TRUE(HasError(result, "texture width 4099 texels exceeds 4096")) << Errors(result);

  GeometryPackOptions options;
  options.limits.max_rows = 3;
  const std::vector<GeometryRowInput> four(4, test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1}));
  result = PackGeometry(four, options);
  EXPECT_TRUE(HasError(result, "4 rows; at most 3")) << Errors(result);
  EXPECT_TRUE(HasError(PackGeometry({}), "no rows"));

  GeometryRowInput flags = test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  flags.flags = 4096;
  EXPECT_TRUE(HasError(PackGeometry(std::span(&flags, 1)), "row 0: flags 4096 exceed 2047"));

  GeometryRowInput mixed = test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  mixed.triangles.push_back({});
  EXPECT_TRUE(HasError(PackGeometry(std::span(&mixed, 1)), "row 0: a convex-planes row has 1 triangles"));
}

TEST(PackGeometry, NonFiniteAndDegenerateInputIsRefusedNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<GeometryRowInput> rows(4, test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1}));
  rows[0].planes[2].w = nan;
  rows[1].origin.y = inf;
  rows[2].planes[3] = {0, 0, 0, 1};
  rows[3] = test::BoxTriangles({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  rows[3].triangles[7][1].z = -inf;
  const auto result = PackGeometry(rows);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.layout.size(), 4u);
  EXPECT_TRUE(HasError(result, "row 0: plane 2: value is not finite (0, 1, 0, nan)")) << Errors(result);
  EXPECT_TRUE(HasError(result, "row 1: sample origin is not finite (0, inf, 0)")) << Errors(result);
  EXPECT_TRUE(HasError(result, "row 2: plane 3: normal is zero")) << Errors(result);
  EXPECT_TRUE(HasError(result, "row 3: triangle 7 vertex 1: not finite")) << Errors(result);
}

TEST(PackGeometry, ValuesTheStoragePrecisionCannotHoldAreRefused) {
  GeometryRowInput row = test::BoxTriangles({-16384, 0, 0}, {0, 0, 0}, {1, 1, 1});
  row.triangles[0][2] = {60000, 0, 0};  // 76384 from the origin
  GeometryPackOptions half;
  half.precision = GeometryPrecision::kRGBA16F;
  auto result = PackGeometry(std::span(&row, 1), half);
  EXPECT_TRUE(HasError(result, "row 0: triangle 0 vertex 2: 76384 relative to the sample origin does not fit rgba16f (|x| <= 65504)"))
      << Errors(result);
  EXPECT_TRUE(PackGeometry(std::span(&row, 1)).ok());

  GeometryRowInput huge = test::BoxPlanes({0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  huge.planes[0].w = 1e300;  // finite in double, infinite in float
  result = PackGeometry(std::span(&huge, 1));
  EXPECT_TRUE(HasError(result, "row 0: plane 0 distance: 1e+300 relative to the sample origin does not fit rgba32f")) << Errors(result);
}

TEST(PackGeometry, HalfPrecisionStoresHalfExactValues) {
  GeometryRowInput row = test::BoxPlanes({0.1, 0.2, 0.3}, {-100.1, -3.3, -1}, {200.7, 1.1, 1});
  GeometryPackOptions half;
  half.precision = GeometryPrecision::kRGBA16F;
  const auto result = PackGeometry(std::span(&row, 1), half);
  ASSERT_TRUE(result.ok()) << Errors(result);
  EXPECT_EQ(result.texture->precision, GeometryPrecision::kRGBA16F);
  EXPECT_EQ(result.texture->Texel(0, 1)[3], RoundToPrecision(200.7, GeometryPrecision::kRGBA16F));
  EXPECT_EQ(result.texture->Texel(0, 1)[3], 200.75f);  // half spacing at 128..256 is 1/8
}

}  // namespace
}  // namespace p9
