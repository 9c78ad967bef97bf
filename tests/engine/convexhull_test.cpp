// ConvexHullPlanes: the convex proxy of a concave parallax volume (qhull).
#include "vbsp/convexhull.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

std::vector<glm::dvec3> BoxCorners(glm::dvec3 lo, glm::dvec3 hi) {
  std::vector<glm::dvec3> out;
  for (int i = 0; i < 8; ++i) out.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  return out;
}

TEST(ConvexHull, ABoxIsSixPlanesWhateverPointsLieInsideOrOnItsFaces) {
  std::vector<glm::dvec3> points = BoxCorners({-64, -32, 0}, {64, 32, 128});
  points.push_back({0, 0, 64});    // inside
  points.push_back({0, 0, 128});   // on the top face
  points.push_back({64, 0, 0});    // on an edge
  const ConvexHullResult hull = ConvexHullPlanes(points);
  ASSERT_EQ(hull.error, "");
  ASSERT_EQ(hull.planes.size(), 6u);
  for (const Plane& p : hull.planes) {
    EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
    for (const glm::dvec3& v : points) EXPECT_LE(glm::dot(p.normal, v) - p.dist, 1e-9);
  }
  // Outward: the top plane is +z at 128.
  bool top = false;
  for (const Plane& p : hull.planes) top = top || (glm::distance(p.normal, glm::dvec3(0, 0, 1)) < 1e-12 && std::abs(p.dist - 128) < 1e-9);
  EXPECT_TRUE(top);
}

TEST(ConvexHull, AnLShapeLosesItsNotch) {
  std::vector<glm::dvec3> points = BoxCorners({0, 0, 0}, {64, 16, 16});
  const std::vector<glm::dvec3> arm = BoxCorners({0, 16, 0}, {16, 64, 16});
  points.insert(points.end(), arm.begin(), arm.end());
  const ConvexHullResult hull = ConvexHullPlanes(points);
  ASSERT_EQ(hull.error, "");
  EXPECT_EQ(hull.planes.size(), 7u) << "a pentagon in plan, plus top and bottom";
}

TEST(ConvexHull, FlatOrTooFewPointsAreAnErrorNotAHull) {
  EXPECT_NE(ConvexHullPlanes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).error, "");
  const ConvexHullResult flat = ConvexHullPlanes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 3, 0}});
  EXPECT_NE(flat.error, "");
  EXPECT_TRUE(flat.planes.empty());
}

}  // namespace
}  // namespace p9
