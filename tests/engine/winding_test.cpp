#include "vbsp/winding.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

TEST(Plane, FollowsVbspsConventionFromThreePoints) {
  // Hammer's bottom face of a cube: points clockwise seen from below (outside): normal -Z.
  Plane plane;
  ASSERT_TRUE(PlaneFromPoints({-64, -64, -64}, {64, -64, -64}, {64, 64, -64}, plane));
  EXPECT_DOUBLE_EQ(plane.normal.z, -1.0);
  EXPECT_DOUBLE_EQ(plane.dist, 64.0);
  EXPECT_FALSE(PlaneFromPoints({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, plane));
  EXPECT_FALSE(PlaneFromPoints({5, 5, 5}, {5, 5, 5}, {1, 0, 0}, plane));
}

TEST(Winding, BaseWindingLiesOnThePlaneAndIsClockwiseFromTheFront) {
  for (const Plane plane : {Plane{{0, 0, 1}, 10}, Plane{{0, 0, -1}, 3}, Plane{glm::normalize(glm::dvec3(1, 2, -3)), -50}}) {
    const Winding w = BaseWindingForPlane(plane);
    ASSERT_EQ(w.size(), 4u);
    for (const auto& p : w) EXPECT_NEAR(glm::dot(p, plane.normal), plane.dist, 1e-6);
    Plane back;
    ASSERT_TRUE(PlaneFromPoints(w[0], w[1], w[2], back));  // the same convention gives the same normal
    EXPECT_NEAR(glm::dot(back.normal, plane.normal), 1.0, 1e-9);
  }
}

TEST(Winding, ClipKeepsTheBackSide) {
  const Winding square = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
  const Winding half = ClipWinding(square, {{1, 0, 0}, 0.0});
  ASSERT_EQ(half.size(), 4u);
  for (const auto& p : half) EXPECT_LE(p.x, 1e-12);
  EXPECT_NEAR(WindingArea(half), 2.0, 1e-12);
  EXPECT_TRUE(ClipWinding(square, {{1, 0, 0}, -2.0}).empty());  // all in front
  EXPECT_EQ(ClipWinding(square, {{1, 0, 0}, 2.0}).size(), 4u);  // all behind
  // Within epsilon counts as on the plane: nothing is cut off.
  EXPECT_EQ(ClipWinding(square, {{1, 0, 0}, 0.995}), square);
}

TEST(Winding, AxisAlignedClipsLandExactlyOnThePlane) {
  const Winding w = ClipWinding(BaseWindingForPlane({{1, 0, 0}, 0}), {{0, 0, 1}, 32});
  bool found = false;
  for (const auto& p : w) found = found || p.z == 32.0;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace p9
