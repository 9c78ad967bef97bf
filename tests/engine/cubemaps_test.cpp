#include "engine/cubemaps.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "map_builders.h"

namespace p9 {
namespace {

using test::Box;
using test::MapWithCubemap;
using test::Rotate30;

CompiledBrush Compile(const VmfSolid& solid, const std::string& classname, const std::string& name) {
  Diagnostics d;
  CompiledBrush b;
  EXPECT_TRUE(BuildBrush(solid, {10 + solid.id, classname, name}, "t.vmf", d, b)) << d.ToString();
  return b;
}

glm::dvec3 ToUnit(const CubemapSample& s, glm::dvec3 p) {
  return {glm::dot(glm::dvec3(s.obb_rows[0]), p) + s.obb_rows[0].w, glm::dot(glm::dvec3(s.obb_rows[1]), p) + s.obb_rows[1].w,
          glm::dot(glm::dvec3(s.obb_rows[2]), p) + s.obb_rows[2].w};
}

TEST(Cubemaps, AnAxisAlignedBoxVolumeIsAabbWithAUnitBoxMatrix) {
  const std::vector<CompiledBrush> brushes = {Compile(Box(1, {-128, -64, 0}, {128, 64, 96}), "Parallax_obb", "room")};
  Diagnostics d;
  const auto samples = CollectCubemapSamples(
      MapWithCubemap({{"origin", "0 0 48"}, {"parallaxobb", "room"}, {"cubemapsize", "7"}, {"sides", "3 9"}}), brushes, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(samples.size(), 1u);
  const CubemapSample& s = samples[0];
  EXPECT_EQ(s.mode, ParallaxMode::kAabb);
  EXPECT_TRUE(s.auto_mode);
  EXPECT_EQ(s.size, 64);
  EXPECT_EQ(s.sides, (std::vector<int>{3, 9}));
  EXPECT_EQ(s.aabb_min, glm::dvec3(-128, -64, 0));
  EXPECT_EQ(s.aabb_max, glm::dvec3(128, 64, 96));
  const glm::dvec3 lo = ToUnit(s, {-128, -64, 0}), hi = ToUnit(s, {128, 64, 96}), mid = ToUnit(s, {0, 0, 48});
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lo[k], 0.0, 1e-12);
    EXPECT_NEAR(hi[k], 1.0, 1e-12);
    EXPECT_NEAR(mid[k], 0.5, 1e-12);
  }
}

TEST(Cubemaps, ARotatedBoxIsObbAndItsCornersMapToTheUnitCube) {
  const std::vector<CompiledBrush> brushes = {Compile(Box(1, {0, 0, 0}, {200, 100, 50}, Rotate30), "cubemap_obb", "hall")};
  Diagnostics d;
  const auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "100 -50 25"}, {"target", "hall"}}), brushes, d);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].mode, ParallaxMode::kObb);
  for (const auto& side : brushes[0].sides)
    for (const auto& v : side.winding) {
      const glm::dvec3 u = ToUnit(samples[0], v);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::fabs(u[k]) < 1e-9 || std::fabs(u[k] - 1.0) < 1e-9) << u[k];
    }
  EXPECT_EQ(samples[0].planes.size(), 6u);
}

TEST(Cubemaps, OtherConvexVolumesAreConvexAndSeveralBrushesConcave) {
  VmfSolid cut = Box(1, {0, 0, 0}, {16, 16, 16});
  cut.sides.push_back({7, {glm::dvec3(16, 16, 8), glm::dvec3(16, 8, 16), glm::dvec3(8, 16, 16)}, "x", {}, {}, 0, 16, 0, false});
  std::vector<CompiledBrush> brushes = {Compile(cut, "parallax_obb", "corner")};
  Diagnostics d;
  auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "4 4 4"}, {"parallaxobb", "corner"}}), brushes, d);
  EXPECT_EQ(samples[0].mode, ParallaxMode::kConvex);
  EXPECT_EQ(samples[0].planes.size(), 7u);

  brushes = {Compile(Box(1, {0, 0, 0}, {64, 16, 16}), "parallax_obb", "ell"), Compile(Box(2, {0, 16, 0}, {16, 64, 16}), "parallax_obb", "ell")};
  samples = CollectCubemapSamples(MapWithCubemap({{"origin", "8 8 8"}, {"parallaxobb", "ell"}}), brushes, d);
  EXPECT_EQ(samples[0].mode, ParallaxMode::kConcave);
  EXPECT_EQ(samples[0].triangles.size(), 24u);  // 2 boxes x 6 quads x 2 triangles
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  // Shared faces marked tools/toolsskip are internal and culled.
  VmfSolid a = Box(1, {0, 0, 0}, {64, 16, 16}), b = Box(2, {0, 16, 0}, {16, 64, 16});
  a.sides[4].material = "TOOLS\\TOOLSSKIP";  // +y face of a
  b.sides[5].material = "tools/toolsskip";    // -y face of b
  brushes = {Compile(a, "parallax_obb", "ell"), Compile(b, "parallax_obb", "ell")};
  samples = CollectCubemapSamples(MapWithCubemap({{"origin", "8 8 8"}, {"parallaxobb", "ell"}}), brushes, d);
  EXPECT_EQ(samples[0].triangles.size(), 20u);
}

TEST(Cubemaps, NoVolumeIsNoneOrSphereWithARadius) {
  Diagnostics d;
  EXPECT_EQ(CollectCubemapSamples(MapWithCubemap({{"origin", "0 0 0"}}), {}, d)[0].mode, ParallaxMode::kNone);
  const auto sphere = CollectCubemapSamples(MapWithCubemap({{"origin", "0 0 0"}, {"parallaxradius", "256"}}), {}, d);
  EXPECT_EQ(sphere[0].mode, ParallaxMode::kSphere);
  EXPECT_EQ(sphere[0].sphere_radius, 256.0);
  EXPECT_EQ(sphere[0].size, 32);  // cubemapsize 0 / absent: Source's default
  EXPECT_FALSE(d.HasErrors());
}

TEST(Cubemaps, AForcedModeIsKeptWhenItFitsAndReportedWhenNot) {
  VmfSolid cut = Box(1, {0, 0, 0}, {16, 16, 16});
  cut.sides.push_back({7, {glm::dvec3(16, 16, 8), glm::dvec3(16, 8, 16), glm::dvec3(8, 16, 16)}, "x", {}, {}, 0, 16, 0, false});
  const std::vector<CompiledBrush> brushes = {Compile(cut, "parallax_obb", "corner"),
                                              Compile(Box(2, {0, 0, 0}, {32, 32, 32}), "parallax_obb", "box")};
  Diagnostics d;
  auto forced = CollectCubemapSamples(MapWithCubemap({{"origin", "4 4 4"}, {"parallaxobb", "box"}, {"parallaxmode", "Convex"}}), brushes, d);
  EXPECT_EQ(forced[0].mode, ParallaxMode::kConvex);
  EXPECT_FALSE(forced[0].auto_mode);
  EXPECT_FALSE(d.HasErrors());
  auto bad = CollectCubemapSamples(MapWithCubemap({{"origin", "4 4 4"}, {"parallaxobb", "corner"}, {"parallaxmode", "obb"}}), brushes, d);
  EXPECT_EQ(bad[0].mode, ParallaxMode::kConvex);
  ASSERT_TRUE(d.HasErrors());
  EXPECT_NE(d.ToString().find("env_cubemap entity 7: \"parallaxmode\" 'obb' does not fit the volume 'corner'"), std::string::npos)
      << d.ToString();
}

TEST(Cubemaps, BadKeysNameTheEntityAndTheValue) {
  Diagnostics d;
  const auto samples = CollectCubemapSamples(
      MapWithCubemap({{"origin", "0 0 0"}, {"parallaxobb", "nowhere"}, {"cubemapsize", "99"}, {"applyto", "x"},
                      {"influence", "cone"}, {"parallaxmode", "bspline"}}),
      {}, d);
  ASSERT_EQ(samples.size(), 1u);
  const std::string text = d.ToString();
  for (const char* fragment : {"'nowhere' not found", "\"cubemapsize\" '99'", "\"applyto\" 'x'", "\"influence\" 'cone'",
                               "\"parallaxmode\" 'bspline'"})
    EXPECT_NE(text.find(fragment), std::string::npos) << fragment << "\n" << text;
  Diagnostics o;
  EXPECT_TRUE(CollectCubemapSamples(MapWithCubemap({{"origin", "1 2"}}), {}, o).empty());
  EXPECT_NE(o.ToString().find("'1 2' is not three numbers"), std::string::npos) << o.ToString();
}

}  // namespace
}  // namespace p9

namespace p9 {
namespace {

std::vector<glm::dvec3> Corners(const CompiledBrush& b) {
  std::vector<glm::dvec3> out;
  for (const BrushSide& side : b.sides)
    for (const glm::dvec3& v : side.winding) {
      bool seen = false;
      for (const glm::dvec3& u : out) seen = seen || glm::distance(u, v) < 1e-3;
      if (!seen) out.push_back(v);
    }
  return out;
}

glm::dvec3 Apply(const std::array<glm::dvec4, 3>& rows, glm::dvec3 p) {
  return {glm::dot(glm::dvec3(rows[0]), p) + rows[0].w, glm::dot(glm::dvec3(rows[1]), p) + rows[1].w,
          glm::dot(glm::dvec3(rows[2]), p) + rows[2].w};
}

// Largest distance from a mapped corner to the nearest unit-cube corner, and whether all 8 unit
// corners are hit.
double CornerError(const std::array<glm::dvec4, 3>& rows, const std::vector<glm::dvec3>& corners) {
  double worst = 0;
  std::vector<bool> hit(8, false);
  for (const glm::dvec3& c : corners) {
    const glm::dvec3 u = Apply(rows, c);
    const glm::dvec3 snapped = glm::round(u);
    worst = std::max(worst, glm::distance(u, snapped));
    if (glm::all(glm::greaterThanEqual(snapped, glm::dvec3(0))) && glm::all(glm::lessThanEqual(snapped, glm::dvec3(1))))
      hit[static_cast<std::size_t>(snapped.x + 2 * snapped.y + 4 * snapped.z)] = true;
  }
  for (bool h : hit)
    if (!h) return 1e9;
  return worst;
}

TEST(Cubemaps, BothObbConstructionsMapHammerBoxesOntoTheUnitCube) {
  for (test::Transform t : {static_cast<test::Transform>(test::Identity), static_cast<test::Transform>(test::Rotate30)}) {
    const CompiledBrush box = Compile(Box(1, {-40, -20, 0}, {200, 100, 50}, t), "parallax_obb", "hall");
    const auto corners = Corners(box);
    ASSERT_EQ(corners.size(), 8u);
    const auto independent = UnitBoxMatrix(box);
    const auto from_windings = UnitBoxMatrixFromWindings(box);
    ASSERT_TRUE(independent && from_windings);
    EXPECT_LT(CornerError(*independent, corners), 1e-9);
    EXPECT_LT(CornerError(*from_windings, corners), 1e-9);
    // They describe the same box: any point is inside for both or for neither.
    for (double x = -60; x <= 220; x += 7)
      for (double y = -60; y <= 160; y += 9) {
        const glm::dvec3 p = t({x, y, 25});
        auto inside = [&](const std::array<glm::dvec4, 3>& rows) {
          const glm::dvec3 u = Apply(rows, p);
          return glm::all(glm::greaterThanEqual(u, glm::dvec3(-1e-12))) && glm::all(glm::lessThanEqual(u, glm::dvec3(1 + 1e-12)));
        };
        EXPECT_EQ(inside(*independent), inside(*from_windings)) << x << " " << y;
      }
  }
}

TEST(Cubemaps, OnlyTheOrderIndependentObbSurvivesAnotherSideOrder) {
  VmfSolid solid = Box(1, {0, 0, 0}, {64, 32, 16}, test::Rotate30);
  std::swap(solid.sides[1], solid.sides[2]);  // first and third sides now opposite faces
  const CompiledBrush box = Compile(solid, "parallax_obb", "b");
  EXPECT_FALSE(UnitBoxMatrixFromWindings(box).has_value());
  ASSERT_TRUE(UnitBoxMatrix(box).has_value());
  EXPECT_LT(CornerError(*UnitBoxMatrix(box), Corners(box)), 1e-9);
}

TEST(Cubemaps, ABoxWithAVertexOffByASevenThousandthIsStillAnObb) {
  VmfSolid solid = Box(1, {-128, -64, 0}, {128, 64, 96});
  solid.sides[0].points[1].z += 0.007;  // the top face tilts by 0.007 over 256 units, as real maps do
  const CompiledBrush box = Compile(solid, "parallax_obb", "room");
  const auto rows = UnitBoxMatrix(box);
  ASSERT_TRUE(rows.has_value()) << "not exactly parallel, but a box";
  EXPECT_FALSE(IsAxisAlignedBox(box));
  EXPECT_LT(CornerError(*rows, Corners(box)), 1e-3) << "the 8 corners land on the unit cube within the tilt";
  Diagnostics d;
  const auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "0 0 48"}, {"parallaxobb", "room"}}), {box}, d);
  EXPECT_EQ(samples[0].mode, ParallaxMode::kObb);
  // A real wedge (tilted by 10 degrees) is not a box.
  VmfSolid wedge = Box(2, {-128, -64, 0}, {128, 64, 96});
  wedge.sides[0].points[1].z += 45;
  EXPECT_FALSE(UnitBoxMatrix(Compile(wedge, "parallax_obb", "w")).has_value());
}

TEST(Cubemaps, VolumesThatMissTheirSampleOrHaveNoValidBrushAreReported) {
  const std::vector<CompiledBrush> brushes = {Compile(Box(1, {0, 0, 0}, {64, 64, 64}), "parallax_obb", "room")};
  Diagnostics d;
  auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "100 32 32"}, {"parallaxobb", "room"}}), brushes, d);
  EXPECT_FALSE(d.HasErrors()) << "a warning, not an error";
  EXPECT_NE(d.ToString().find("env_cubemap entity 7: origin (100 32 32) is outside its parallax volume 'room'"), std::string::npos)
      << d.ToString();
  Diagnostics inside;
  CollectCubemapSamples(MapWithCubemap({{"origin", "64 32 32"}, {"parallaxobb", "room"}}), brushes, inside);
  EXPECT_TRUE(inside.Empty()) << "on a face is inside: " << inside.ToString();

  VmfMap map = MapWithCubemap({{"origin", "0 0 0"}, {"parallaxobb", "broken"}});
  test::AddVolume(map, 9, "broken", {});  // its only solid was degenerate and skipped
  Diagnostics b;
  CollectCubemapSamples(map, {}, b);
  EXPECT_NE(b.ToString().find("'broken' has no valid brush"), std::string::npos) << b.ToString();
}

}  // namespace
}  // namespace p9
