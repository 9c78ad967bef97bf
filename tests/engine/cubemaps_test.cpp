#include "vbsp/cubemaps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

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

namespace p9 {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

// x += z tan(20 degrees): a parallelepiped whose faces pair up exactly but whose -x/+x faces meet
// the top and bottom at 70 and 110 degrees.
glm::dvec3 Shear20(glm::dvec3 p) { return {p.x + p.z * std::tan(20 * kDegree), p.y, p.z}; }

// 35 degrees about z, then 20 about x, then moved to coordinates in the thousands, where Hammer's
// "%g" keeps two decimals.
glm::dvec3 RotateTwoAxes(glm::dvec3 p) {
  const double cz = std::cos(35 * kDegree), sz = std::sin(35 * kDegree), cx = std::cos(20 * kDegree), sx = std::sin(20 * kDegree);
  const glm::dvec3 a(cz * p.x - sz * p.y, sz * p.x + cz * p.y, p.z);
  return glm::dvec3(a.x, cx * a.y - sx * a.z, sx * a.y + cx * a.z) + glm::dvec3(3000, -2000, 1500);
}

// The side points as Hammer writes them into a VMF (MapFace.cpp: "(%g %g %g) ...", six
// significant digits), read back as the loader reads them.
VmfSolid AsHammerWrites(VmfSolid solid) {
  for (VmfSide& side : solid.sides)
    for (glm::dvec3& p : side.points)
      for (int k = 0; k < 3; ++k) {
        char text[32];
        std::snprintf(text, sizeof(text), "%g", p[k]);
        p[k] = std::strtod(text, nullptr);
      }
  return solid;
}

// Every side point moved by up to `amount` per coordinate (a fixed mt19937 sequence, whose raw
// output the standard fixes, so the brush is the same everywhere).
VmfSolid Jittered(VmfSolid solid, double amount, unsigned seed) {
  std::mt19937 random(seed);
  for (VmfSide& side : solid.sides)
    for (glm::dvec3& p : side.points)
      for (int k = 0; k < 3; ++k) p[k] += amount * (2.0 * static_cast<double>(random()) / 4294967295.0 - 1.0);
  return solid;
}

// A 1000 x 1000 x 256 room whose +x wall turns by `degrees` about its vertical edge at y = 0, so
// its far end is 1000 tan(degrees) inside.
VmfSolid RoomWithTiltedWall(double degrees) {
  VmfSolid solid = Box(1, {0, 0, 0}, {1000, 1000, 256});
  solid.sides[3].points[0].x -= 1000 * std::tan(degrees * kDegree);  // the +x side's point at y = 1000
  return solid;
}

// The box the rows describe, as world points: corner + the columns of the rows' inverse.
struct RowsBox {
  glm::dvec3 corner;
  std::array<glm::dvec3, 3> edges;
};
RowsBox BoxOf(const std::array<glm::dvec4, 3>& rows) {
  const glm::dmat3 m = glm::transpose(glm::dmat3(glm::dvec3(rows[0]), glm::dvec3(rows[1]), glm::dvec3(rows[2])));
  const glm::dmat3 inverse = glm::inverse(m);
  return {inverse * -glm::dvec3(rows[0].w, rows[1].w, rows[2].w), {inverse[0], inverse[1], inverse[2]}};
}

// The largest distance from a brush vertex to the corresponding corner of the box the rows
// describe: how far the walls the shader corrects against are from the real ones.
double DistanceToBrush(const std::array<glm::dvec4, 3>& rows, const CompiledBrush& brush) {
  const RowsBox box = BoxOf(rows);
  double worst = 0;
  for (const glm::dvec3& v : Corners(brush)) {
    const glm::dvec3 bits = glm::round(glm::clamp(Apply(rows, v), 0.0, 1.0));
    worst = std::max(worst, glm::distance(v, box.corner + bits.x * box.edges[0] + bits.y * box.edges[1] + bits.z * box.edges[2]));
  }
  return worst;
}

// The largest shear offset of the rows' box: how far one edge leans along another, |e_i . e_j| / |e_j|.
double ShearOffset(const std::array<glm::dvec4, 3>& rows) {
  const RowsBox box = BoxOf(rows);
  double worst = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (i != j) worst = std::max(worst, std::fabs(glm::dot(box.edges[i], box.edges[j])) / glm::length(box.edges[j]));
  return worst;
}

ParallaxMode AutoMode(const CompiledBrush& brush) {
  Diagnostics d;
  const auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "0 0 0"}, {"parallaxobb", brush.owner.targetname}}), {brush}, d);
  EXPECT_EQ(samples.size(), 1u);
  return samples.empty() ? ParallaxMode::kNone : samples[0].mode;
}

TEST(Cubemaps, AShearedParallelepipedIsConvexNotObb) {
  // The OBB shader maps its clamp back with the transpose of right-angled rows; a sheared box
  // would get the wrong nearest point outside it. Convex is exact for it.
  const CompiledBrush sheared = Compile(Box(1, {0, 0, 0}, {256, 128, 128}, Shear20), "parallax_obb", "sheared");
  EXPECT_FALSE(UnitBoxMatrix(sheared).has_value());
  EXPECT_FALSE(IsAxisAlignedBox(sheared));
  Diagnostics d;
  const auto samples = CollectCubemapSamples(MapWithCubemap({{"origin", "128 64 64"}, {"parallaxobb", "sheared"}}), {sheared}, d);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].mode, ParallaxMode::kConvex);
  EXPECT_EQ(samples[0].planes.size(), 6u);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  for (const char* forced : {"obb", "aabb"}) {
    Diagnostics f;
    const auto refused =
        CollectCubemapSamples(MapWithCubemap({{"origin", "128 64 64"}, {"parallaxobb", "sheared"}, {"parallaxmode", forced}}), {sheared}, f);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].mode, ParallaxMode::kConvex) << forced;
    EXPECT_NE(f.ToString().find("\"parallaxmode\" '" + std::string(forced) + "' does not fit the volume 'sheared'; using convex"),
              std::string::npos)
        << f.ToString();
  }
}

TEST(Cubemaps, AWallOffParallelByAFractionOfADegreeIsNotABox) {
  // 0.8 degrees puts the far end of a 1000-unit wall 14 units in, 0.05 degrees 0.87 units: far
  // beyond the compile's 0.01 and visible in the reflection. Convex follows the real wall.
  for (double degrees : {0.8, 0.05}) {
    const CompiledBrush room = Compile(RoomWithTiltedWall(degrees), "parallax_obb", "room");
    EXPECT_FALSE(UnitBoxMatrix(room).has_value()) << degrees << " degrees";
    EXPECT_EQ(AutoMode(room), ParallaxMode::kConvex) << degrees << " degrees";
  }
}

TEST(Cubemaps, ARotatedBoxWithHammersRoundedOrJitteredPointsIsStillAnObb) {
  const VmfSolid exact = Box(1, {0, 0, 0}, {512, 256, 192}, RotateTwoAxes);
  std::vector<VmfSolid> solids = {exact, AsHammerWrites(exact)};
  for (unsigned seed = 1; seed <= 40; ++seed) solids.push_back(Jittered(exact, 0.005, seed));
  for (std::size_t k = 0; k < solids.size(); ++k) {
    const CompiledBrush box = Compile(solids[k], "parallax_obb", "hall");
    const auto rows = UnitBoxMatrix(box);
    ASSERT_TRUE(rows.has_value()) << "solid " << k;
    EXPECT_EQ(AutoMode(box), ParallaxMode::kObb) << "solid " << k;
    EXPECT_LE(DistanceToBrush(*rows, box), 0.02) << "solid " << k << ": within kBoxTolerance of the real vertices";
    EXPECT_LT(ShearOffset(*rows), 1e-9) << "solid " << k << ": right-angled rows, so the shader's transpose is their inverse";
  }
}

TEST(Cubemaps, AnAxisAlignedRoomIsStillAabbAndExact) {
  const CompiledBrush room = Compile(Box(1, {0, 0, 0}, {1000, 1000, 256}), "parallax_obb", "room");
  ASSERT_TRUE(IsAxisAlignedBox(room));
  EXPECT_EQ(AutoMode(room), ParallaxMode::kAabb);
  EXPECT_EQ(DistanceToBrush(*UnitBoxMatrix(room), room), 0.0);
}

TEST(Cubemaps, FitBoxSaysHowFarTheBrushIsFromItsBox) {
  // The figures quoted at kBoxTolerance.
  auto fitted = [](const VmfSolid& solid) {
    const auto fit = FitBox(Compile(solid, "parallax_obb", "v"));
    EXPECT_TRUE(fit.has_value());
    return fit ? fit->vertex_distance : -1.0;
  };
  EXPECT_NEAR(fitted(RoomWithTiltedWall(0.8)), 5.52, 0.01);
  EXPECT_NEAR(fitted(RoomWithTiltedWall(0.05)), 0.345, 0.001);
  EXPECT_GT(fitted(RoomWithTiltedWall(0.003)), kBoxTolerance);
  EXPECT_LT(fitted(RoomWithTiltedWall(0.0025)), kBoxTolerance);
  EXPECT_GT(fitted(Box(1, {0, 0, 0}, {256, 128, 128}, Shear20)), 20.0);
  EXPECT_EQ(fitted(Box(1, {0, 0, 0}, {1000, 1000, 256})), 0.0);
  // It is the distance the rows' own box has to the vertices.
  const CompiledBrush rounded = Compile(AsHammerWrites(Box(1, {0, 0, 0}, {512, 256, 192}, RotateTwoAxes)), "parallax_obb", "v");
  const auto fit = FitBox(rounded);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->vertex_distance, DistanceToBrush(fit->rows, rounded), 1e-9);
  EXPECT_GT(fit->vertex_distance, 1e-3) << "the rounding moved the vertices";
  EXPECT_LT(fit->vertex_distance, kBoxTolerance);
  // Faces that do not pair up give no box at all.
  VmfSolid wedge = Box(2, {-128, -64, 0}, {128, 64, 96});
  wedge.sides[0].points[1].z += 45;
  EXPECT_FALSE(FitBox(Compile(wedge, "parallax_obb", "w")).has_value());
}

}  // namespace
}  // namespace p9
