#include "vbsp/brush.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

const std::string kData = P9_ENGINE_TEST_DATA;

std::pair<double, double> ZRange(const CompiledBrush& brush) {
  double lo = 1e30, hi = -1e30;
  for (const auto& side : brush.sides)
    for (const auto& v : side.winding) {
      lo = std::min(lo, v.z);
      hi = std::max(hi, v.z);
    }
  return {lo, hi};
}

// cube_clip_up.vmf: a 128-unit cube clipped at z = d; "<d>_front" keeps z >= d, "<d>_back" z <= d
// ("n32" is d = -32). Ground truth from the file's own construction.
TEST(Brush, CubesClippedByPlanesHaveTheExpectedExtents) {
  Diagnostics d;
  const auto map = LoadVmf(kData + "/cube_clip_up.vmf", d);
  ASSERT_TRUE(map.has_value());
  const auto brushes = BuildMapBrushes(*map, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(brushes.size(), map->entities.size());
  for (const CompiledBrush& brush : brushes) {
    const std::string& name = brush.owner.targetname;
    const auto underscore = name.find('_');
    ASSERT_NE(underscore, std::string::npos) << name;
    std::string number = name.substr(0, underscore);
    if (number[0] == 'n') number = "-" + number.substr(1);
    const double clip = std::clamp(std::stod(number), -64.0, 64.0);
    const bool front = name.substr(underscore + 1) == "front";
    const auto [lo, hi] = ZRange(brush);
    EXPECT_DOUBLE_EQ(lo, front ? clip : -64.0) << name;
    EXPECT_DOUBLE_EQ(hi, front ? 64.0 : clip) << name;
    for (const auto& side : brush.sides) {
      for (const auto& v : side.winding) EXPECT_NEAR(glm::dot(v, side.plane.normal), side.plane.dist, 1e-9) << name;
      if (!side.winding.empty()) {
        EXPECT_GE(side.winding.size(), 4u) << name;
      }
    }
  }
}

TEST(Brush, WindingsAreClockwiseFromOutside) {
  Diagnostics d;
  const auto map = LoadVmf(kData + "/cube_clip_up.vmf", d);
  const auto brushes = BuildMapBrushes(*map, d);
  for (const auto& brush : brushes)
    for (const auto& side : brush.sides) {
      if (side.winding.size() < 3) continue;
      Plane again;
      ASSERT_TRUE(PlaneFromPoints(side.winding[0], side.winding[1], side.winding[2], again));
      EXPECT_NEAR(glm::dot(again.normal, side.plane.normal), 1.0, 1e-9);
    }
}

VmfSolid Box(glm::dvec3 lo, glm::dvec3 hi) {
  // Six sides in Hammer's convention (points clockwise seen from outside).
  VmfSolid s{1, {}};
  auto side = [&](int id, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) { s.sides.push_back({id, {a, b, c}, "dev/x", {}, {}, 0, 16, 0, false}); };
  side(1, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z});  // top
  side(2, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z});  // bottom
  side(3, {lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}, {lo.x, lo.y, lo.z});  // -x
  side(4, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z});  // +x
  side(5, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z});  // +y
  side(6, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z});  // -y
  return s;
}

TEST(Brush, ABoxHasSixQuads) {
  Diagnostics d;
  CompiledBrush brush;
  ASSERT_TRUE(BuildBrush(Box({0, 0, 0}, {16, 32, 64}), {1, "worldspawn", ""}, "t.vmf", d, brush)) << d.ToString();
  for (const auto& side : brush.sides) EXPECT_EQ(side.winding.size(), 4u);
}

TEST(Brush, BadBrushesAreReportedWithIdsAndSkipped) {
  const BrushOwner owner{42, "func_detail", "room"};
  auto expect_error = [&](VmfSolid solid, const std::string& fragment) {
    Diagnostics d;
    CompiledBrush brush;
    EXPECT_FALSE(BuildBrush(solid, owner, "bad.vmf", d, brush)) << fragment;
    ASSERT_TRUE(d.HasErrors()) << fragment;
    const std::string text = d.ToString();
    EXPECT_NE(text.find(fragment), std::string::npos) << text;
    EXPECT_NE(text.find("entity 42 (func_detail 'room') solid 1"), std::string::npos) << text;
  };
  VmfSolid open = Box({0, 0, 0}, {16, 16, 16});
  open.sides.pop_back();
  expect_error(open, "open brush");
  VmfSolid collinear = Box({0, 0, 0}, {16, 16, 16});
  collinear.sides[2].points = {glm::dvec3(0), glm::dvec3(1), glm::dvec3(2)};
  expect_error(collinear, "side 3: degenerate plane");
  VmfSolid duplicate = Box({0, 0, 0}, {16, 16, 16});
  duplicate.sides.push_back(duplicate.sides[0]);
  duplicate.sides.back().id = 7;
  expect_error(duplicate, "side 7: duplicate plane (same as side 1)");
  expect_error(Box({0, 0, 0}, {20000, 16, 16}), "outside the map limit");
  VmfSolid three{1, {}};
  expect_error(three, "0 sides cannot enclose");
  VmfSolid empty = Box({0, 0, 0}, {16, 16, 16});
  empty.sides[1].points = {glm::dvec3(0, 0, 32), glm::dvec3(16, 0, 32), glm::dvec3(16, 16, 32)};  // bottom above top
  expect_error(empty, "no volume");
}

}  // namespace
}  // namespace p9
