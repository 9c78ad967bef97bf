// The precision report against half rounding done independently here (Imath's half).
#include <gtest/gtest.h>

#include <Imath/half.h>
#include <glm/geometric.hpp>

#include "texturepack/precision.h"
#include "tp_helpers.h"

namespace p9 {
namespace {

double HalfRounding(double value) { return static_cast<float>(Imath::half(static_cast<float>(value))) - value; }

TEST(RowPrecisionError, TrianglesEqualTheLargestHalfRoundingOfAVertex) {
  const GeometryRowInput row = test::BoxTriangles({1000.25, -2000.5, 37.125}, {-300.3, -120.7, -0.9}, {511.9, 1.01, 250.6});
  double worst = 0.0;
  for (const auto& t : RelativeTriangles(row))
    for (const auto& v : t) worst = std::max(worst, std::sqrt(HalfRounding(v.x) * HalfRounding(v.x) + HalfRounding(v.y) * HalfRounding(v.y) + HalfRounding(v.z) * HalfRounding(v.z)));
  const GeometryPrecisionError error = RowPrecisionError(row, GeometryPrecision::kRGBA16F);
  EXPECT_DOUBLE_EQ(error.position, worst);
  EXPECT_GT(error.position, 0.1);   // coordinates in 256..512 have a 1/4 step
  EXPECT_LE(error.position, 0.25 * std::sqrt(3.0));
  const GeometryPrecisionError full = RowPrecisionError(row, GeometryPrecision::kRGBA32F);
  EXPECT_LT(full.position, 1e-4);
  EXPECT_GT(full.position, 0.0);
  std::printf("room 812 x 122 x 251: vertex error rgba16f %.4g, rgba32f %.4g world units\n", error.position, full.position);
}

TEST(RowPrecisionError, PlanesBoundTheDisplacementOfPointsWithinTheRadius) {
  GeometryRowInput row;
  row.origin = {12000.5, -9000.25, 300};
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.7, 0.2));
  row.planes = {glm::dvec4(n, glm::dot(n, row.origin) + 173.37), {0, 0, 1, 300 + 64.1}};
  const double radius = 400.0;
  const GeometryPrecisionError error = RowPrecisionError(row, GeometryPrecision::kRGBA16F, radius);
  EXPECT_EQ(error.radius, radius);
  // The stored plane 0 computed independently.
  const glm::dvec3 stored_n(n.x + HalfRounding(n.x), n.y + HalfRounding(n.y), n.z + HalfRounding(n.z));
  const double stored_d = 173.37 + HalfRounding(173.37);
  EXPECT_NEAR(error.normal, glm::length(stored_n - n), 1e-9);
  EXPECT_GE(error.distance, std::abs(stored_d - 173.37));
  // Sampled points of the exact plane within the radius are never further than the bound from
  // the stored plane, and the bound is nearly reached.
  double seen = 0.0;
  const glm::dvec3 u = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1))), w = glm::cross(n, u);
  for (int a = 0; a < 360; ++a)
    for (double s : {0.0, 0.5, 1.0}) {
      const double in_plane = std::sqrt(radius * radius - 173.37 * 173.37) * s;
      const glm::dvec3 q = n * 173.37 + in_plane * (std::cos(a * 0.01745) * u + std::sin(a * 0.01745) * w);
      seen = std::max(seen, std::abs(glm::dot(stored_n, q) - stored_d) / glm::length(stored_n));
    }
  EXPECT_LE(seen, error.position);
  EXPECT_GT(seen, error.position * 0.25);
  // The default radius is the farthest plane's distance.
  EXPECT_NEAR(RowPrecisionError(row, GeometryPrecision::kRGBA16F).radius, 173.37, 1e-9);
  std::printf("plane at 173 units, radius 400: rgba16f %.4g, rgba32f %.4g world units\n", error.position,
              RowPrecisionError(row, GeometryPrecision::kRGBA32F, radius).position);
}

TEST(RowPrecisionError, GrowsWithDistanceFromTheOriginNotFromTheWorldOrigin) {
  // The same room near the world origin and at the map's edge: the same error, because stored
  // values are relative to the sample.
  const auto near = RowPrecisionError(test::BoxTriangles({1.5, 2.5, 3.5}, {-200.1, -150.3, -60.7}, {200.9, 150.2, 60.1}), GeometryPrecision::kRGBA32F);
  const auto far = RowPrecisionError(test::BoxTriangles({15001.5, -14002.5, 9003.5}, {-200.1, -150.3, -60.7}, {200.9, 150.2, 60.1}), GeometryPrecision::kRGBA32F);
  EXPECT_LT(far.position, 2e-5);
  EXPECT_LT(near.position, 2e-5);
  // Stored in world space it would be about (16384 float step = 2^-9) / 2.
  std::printf("400-unit room, rgba32f, relative: near %.3g far %.3g world units\n", near.position, far.position);
}

// The figures docs/texturepack.md quotes, asserted: the error scales with the room (it is relative
// to the farthest plane), and half floats are 2^13 times coarser than floats (10 vs 23 mantissa bits).
TEST(RowPrecisionError, ScalesWithTheRoomAndHalfIsCoarserByTheMantissa) {
  double previous32 = 0, previous16 = 0;
  for (double extent : {64.0, 256.0, 1024.0, 4096.0, 16384.0}) {
    SCOPED_TRACE(extent);
    const GeometryRowInput row = test::BoxTriangles({0.37, 0.11, 0.23}, glm::dvec3(-extent * 0.731), glm::dvec3(extent * 0.977));
    const double e32 = RowPrecisionError(row, GeometryPrecision::kRGBA32F).position;
    const double e16 = RowPrecisionError(row, GeometryPrecision::kRGBA16F).position;
    EXPECT_GT(e32, previous32 * 3.0);  // 4x the extent: close to 4x the error (rounding steps vary)
    EXPECT_GT(e16, previous16 * 3.0);
    EXPECT_GT(e16 / e32, 8192.0 / 4.0);
    EXPECT_LT(e16 / e32, 8192.0 * 4.0);
    EXPECT_LT(e32, extent * 1e-6);  // float: a few ulps of the farthest plane
    previous32 = e32;
    previous16 = e16;
  }
}

}  // namespace
}  // namespace p9
