#include "vbsp/displacement.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include <glm/geometric.hpp>

#include "vbsp/brush.h"
#include "vbsp/worldmesh.h"

namespace p9 {
namespace {

const std::string kData = P9_ENGINE_TEST_DATA;

// A power-2 displacement on the top (z = 16) of the box [0, 64] x [0, 64] x [0, 16]. The top's
// winding is clockwise seen from above, so with the start position at (0, 0, 16) the base quad is
// (0 0) (0 64) (64 64) (64 0): row r runs along +y, column c along +x, flat(r, c) = (16c, 16r, 16).
struct Disp {
  std::string power = "2";
  std::string start = "[0 0 16]";
  std::string elevation = "0";
  std::function<glm::dvec3(int, int)> normal = [](int, int) { return glm::dvec3(0, 0, 1); };
  std::function<double(int, int)> distance = [](int, int) { return 0.0; };
  std::function<glm::dvec3(int, int)> offset = [](int, int) { return glm::dvec3(0.0); };
  std::function<double(int, int)> alpha = [](int, int) { return 0.0; };
  std::string cut_side;  // an extra side that clips the box, making the top a pentagon
};

std::string Rows(const char* name, const std::function<std::string(int, int)>& value) {
  std::ostringstream out;
  out << name << " {\n";
  for (int r = 0; r < 5; ++r) {
    out << "  \"row" << r << "\" \"";
    for (int c = 0; c < 5; ++c) out << (c ? " " : "") << value(r, c);
    out << "\"\n";
  }
  out << "}\n";
  return out.str();
}

std::string Vec(const glm::dvec3& v) {
  std::ostringstream out;
  out << v.x << ' ' << v.y << ' ' << v.z;
  return out.str();
}

std::string Vmf(const Disp& d) {
  auto side = [](int id, const char* plane, const char* material, const char* u, const char* v, const std::string& extra = "") {
    return "side { \"id\" \"" + std::to_string(id) + "\" \"plane\" \"" + plane + "\" \"material\" \"" + material +
           "\" \"uaxis\" \"" + u + "\" \"vaxis\" \"" + v + "\"\n" + extra + "}\n";
  };
  std::string dispinfo = "dispinfo {\n\"power\" \"" + d.power + "\" \"startposition\" \"" + d.start + "\" \"flags\" \"0\"\n" +
                         "\"elevation\" \"" + d.elevation + "\" \"subdiv\" \"0\"\n";
  dispinfo += Rows("normals", [&](int r, int c) { return Vec(d.normal(r, c)); });
  dispinfo += Rows("distances", [&](int r, int c) {
    std::ostringstream out;
    out << d.distance(r, c);
    return out.str();
  });
  dispinfo += Rows("offsets", [&](int r, int c) { return Vec(d.offset(r, c)); });
  dispinfo += Rows("offset_normals", [&](int, int) { return std::string("0 0 1"); });
  dispinfo += Rows("alphas", [&](int r, int c) {
    std::ostringstream out;
    out << d.alpha(r, c);
    return out.str();
  });
  dispinfo += "triangle_tags { \"row0\" \"9 9 9 9 9 9 9 9\" }\nallowed_verts { \"10\" \"-1 -1 -1 -1 -1 -1 -1 -1 -1 -1\" }\n}\n";
  std::string solid = "solid { \"id\" \"2\"\n";
  solid += side(1, "(0 64 16) (64 64 16) (64 0 16)", "nature/blendrockgrass", "[1 0 0 0] 0.25", "[0 -1 0 0] 0.25", dispinfo);
  solid += side(2, "(0 0 0) (64 0 0) (64 64 0)", "dev/wall", "[1 0 0 0] 0.25", "[0 -1 0 0] 0.25");
  solid += side(3, "(0 64 16) (0 0 16) (0 0 0)", "dev/wall", "[0 1 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(4, "(64 64 0) (64 0 0) (64 0 16)", "dev/wall", "[0 1 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(5, "(64 64 16) (0 64 16) (0 64 0)", "dev/wall", "[1 0 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(6, "(64 0 0) (0 0 0) (0 0 16)", "dev/wall", "[1 0 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += d.cut_side;
  solid += "}\n";
  return "world { \"id\" \"1\" \"classname\" \"worldspawn\"\n" + solid + "}\n";
}

struct Compiled {
  Diagnostics diagnostics;
  std::vector<CompiledBrush> brushes;
  const BrushSide* top = nullptr;
};

void Compile(const std::string& text, Compiled& out) {
  const auto map = LoadVmfFromBuffer("disp.vmf", text, out.diagnostics);
  ASSERT_TRUE(map.has_value());
  out.brushes = BuildMapBrushes(*map, out.diagnostics);
  for (const CompiledBrush& brush : out.brushes)
    for (const BrushSide& side : brush.sides)
      if (side.id == 1) out.top = &side;
}

DisplacementSurface Surface(const Disp& d) {
  Compiled c;
  Compile(Vmf(d), c);
  EXPECT_FALSE(c.diagnostics.HasErrors()) << c.diagnostics.ToString();
  if (c.top == nullptr || !c.top->dispinfo) {
    ADD_FAILURE() << "no displacement on side 1";
    return {};
  }
  const auto surface = BuildDisplacementSurface(c.top->winding, c.top->plane.normal, *c.top->dispinfo);
  EXPECT_TRUE(surface.has_value());
  return surface.value_or(DisplacementSurface{});
}

void ExpectNear(const glm::dvec3& actual, const glm::dvec3& expected, const std::string& what) {
  EXPECT_NEAR(actual.x, expected.x, 1e-9) << what;
  EXPECT_NEAR(actual.y, expected.y, 1e-9) << what;
  EXPECT_NEAR(actual.z, expected.z, 1e-9) << what;
}

TEST(Displacement, ParsesEveryBlockOfTheDispinfo) {
  Disp d;
  d.elevation = "2.5";
  d.distance = [](int r, int c) { return r * 10.0 + c; };
  d.offset = [](int r, int c) { return glm::dvec3(r, c, 1); };
  Diagnostics diagnostics;
  const auto map = LoadVmfFromBuffer("disp.vmf", Vmf(d), diagnostics);
  ASSERT_TRUE(map.has_value());
  EXPECT_FALSE(diagnostics.HasErrors()) << diagnostics.ToString();
  const VmfSide& top = map->world.solids.at(0).sides.at(0);
  ASSERT_TRUE(top.has_dispinfo);
  ASSERT_TRUE(top.dispinfo.has_value());
  const VmfDispInfo& disp = *top.dispinfo;
  EXPECT_EQ(disp.power, 2);
  EXPECT_EQ(disp.VertsPerSide(), 5);
  EXPECT_EQ(disp.start_position, glm::dvec3(0, 0, 16));
  EXPECT_EQ(disp.elevation, 2.5);
  ASSERT_EQ(disp.normals.size(), 25u);
  ASSERT_EQ(disp.distances.size(), 25u);
  ASSERT_EQ(disp.offsets.size(), 25u);
  ASSERT_EQ(disp.offset_normals.size(), 25u);
  ASSERT_EQ(disp.alphas.size(), 25u);
  EXPECT_EQ(disp.distances[1 * 5 + 3], 13.0);  // row1, fourth value
  EXPECT_EQ(disp.offsets[2 * 5 + 4], glm::dvec3(2, 4, 1));
  EXPECT_EQ(disp.normals[7], glm::dvec3(0, 0, 1));
}

TEST(Displacement, MissingBlocksStayZeroAsInVbsp) {
  Diagnostics diagnostics;
  const auto map = LoadVmfFromBuffer("d.vmf", R"vmf(world { "id" "1" solid { "id" "2" side { "id" "3"
    "plane" "(0 64 16) (64 64 16) (64 0 16)" dispinfo { "power" "3" "startposition" "[0 0 16]" } } } })vmf",
                                     diagnostics);
  ASSERT_TRUE(map.has_value());
  EXPECT_FALSE(diagnostics.HasErrors()) << diagnostics.ToString();
  const auto& disp = map->world.solids.at(0).sides.at(0).dispinfo;
  ASSERT_TRUE(disp.has_value());
  ASSERT_EQ(disp->normals.size(), 81u);
  EXPECT_EQ(disp->normals[40], glm::dvec3(0.0));
  EXPECT_EQ(disp->distances[80], 0.0);
  EXPECT_EQ(disp->elevation, 0.0);
}

TEST(Displacement, FlatGridInterpolatesTheBaseQuadFromTheStartCorner) {
  const DisplacementSurface s = Surface(Disp{});
  ASSERT_EQ(s.positions.size(), 25u);
  ExpectNear(s.corners[0], {0, 0, 16}, "corner 0");
  ExpectNear(s.corners[1], {0, 64, 16}, "corner 1");
  ExpectNear(s.corners[2], {64, 64, 16}, "corner 2");
  ExpectNear(s.corners[3], {64, 0, 16}, "corner 3");
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) ExpectNear(s.positions[static_cast<std::size_t>(r * 5 + c)], {16.0 * c, 16.0 * r, 16}, "flat");
  EXPECT_EQ(s.indices.size(), 2u * 16u * 3u);  // 2 * 4^power triangles
}

TEST(Displacement, DistancesMoveAlongTheNormals) {
  Disp d;
  d.normal = [](int, int c) { return c == 4 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1); };
  d.distance = [](int r, int c) { return r * 10.0 + c; };
  const DisplacementSurface s = Surface(d);
  ASSERT_EQ(s.positions.size(), 25u);
  ExpectNear(s.positions[1 * 5 + 3], {48, 16, 16 + 13}, "row 1 column 3");
  ExpectNear(s.positions[3 * 5 + 0], {0, 48, 16 + 30}, "row 3 column 0");
  ExpectNear(s.positions[2 * 5 + 4], {64 + 24, 32, 16}, "row 2 column 4, normal +x");
  ExpectNear(s.flat_positions[1 * 5 + 3], {48, 16, 16}, "flat row 1 column 3");
}

TEST(Displacement, OffsetsAndElevationAddToTheDisplacedPosition) {
  Disp d;
  d.elevation = "8";
  d.distance = [](int r, int c) { return r == 2 && c == 2 ? 4.0 : 0.0; };
  d.offset = [](int r, int c) { return r == 2 && c == 2 ? glm::dvec3(1, 2, 3) : glm::dvec3(0.0); };
  const DisplacementSurface s = Surface(d);
  ASSERT_EQ(s.positions.size(), 25u);
  // flat (32, 32, 16) + elevation 8 * (0, 0, 1) + 4 * (0, 0, 1) + (1, 2, 3)
  ExpectNear(s.positions[12], {33, 34, 16 + 8 + 4 + 3}, "centre");
  ExpectNear(s.positions[0], {0, 0, 24}, "corner: elevation only");
  ExpectNear(s.positions[24], {64, 64, 24}, "far corner: elevation only");
}

TEST(Displacement, StartPositionAtAnotherCornerRotatesTheGrid) {
  Disp d;
  d.start = "[63 65 17]";  // nearest to the winding corner (64, 64, 16)
  d.distance = [](int r, int c) { return r * 10.0 + c; };
  const DisplacementSurface s = Surface(d);
  ASSERT_EQ(s.positions.size(), 25u);
  ExpectNear(s.corners[0], {64, 64, 16}, "corner 0");
  ExpectNear(s.corners[1], {64, 0, 16}, "corner 1");  // still clockwise seen from above
  ExpectNear(s.corners[3], {0, 64, 16}, "corner 3");
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      ExpectNear(s.positions[static_cast<std::size_t>(r * 5 + c)], {64 - 16.0 * c, 64 - 16.0 * r, 16 + r * 10.0 + c}, "rotated");
}

TEST(Displacement, TrianglesAlternateTheirDiagonalsLikeSource) {
  const DisplacementSurface s = Surface(Disp{});
  ASSERT_EQ(s.indices.size(), 96u);
  // Cell (0, 0), vertex 0 even: split 0-6 (BuildTriBLtoTR). Cell (0, 1), vertex 1 odd: split 2-6.
  EXPECT_EQ(std::vector<std::uint32_t>(s.indices.begin(), s.indices.begin() + 12),
            (std::vector<std::uint32_t>{0, 5, 6, 0, 6, 1, 1, 6, 2, 2, 6, 7}));
  // Row 1 starts at vertex 5 (odd), so the checkerboard continues: cell (1, 0) splits 6-10.
  EXPECT_EQ(std::vector<std::uint32_t>(s.indices.begin() + 24, s.indices.begin() + 30),
            (std::vector<std::uint32_t>{5, 10, 6, 6, 10, 11}));
}

TEST(Displacement, TrianglesFaceTheWayTheDistancesPush) {
  Disp d;
  d.distance = [](int r, int c) { return r == 2 && c == 2 ? 8.0 : (r > 0 && r < 4 && c > 0 && c < 4 ? 4.0 : 0.0); };
  const DisplacementSurface s = Surface(d);
  ASSERT_EQ(s.indices.size(), 96u);
  for (std::size_t t = 0; t < s.indices.size(); t += 3) {
    const glm::dvec3 &a = s.positions[s.indices[t]], &b = s.positions[s.indices[t + 1]], &c = s.positions[s.indices[t + 2]];
    // Clockwise seen from the front: (a - b) x (c - b) points to the front, here up.
    EXPECT_GT(glm::cross(a - b, c - b).z, 0.0) << "triangle " << t / 3;
  }
  for (const glm::dvec3& n : s.normals) {
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_GT(n.z, 0.0);
  }
}

TEST(Displacement, VertexNormalsFollowTheDisplacedSurface) {
  Disp d;
  d.distance = [](int, int c) { return 4.0 * c; };  // z rises 4 per 16 units of x: a ramp
  const DisplacementSurface s = Surface(d);
  ASSERT_EQ(s.normals.size(), 25u);
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-1, 0, 4));
  for (const glm::dvec3& n : s.normals) ExpectNear(n, expected, "ramp normal");
}

// The "alphas" rows reach the world vertices as alpha / 255 (WorldVertexTransition's blend), in
// the grid's order, clamped to 0..1 as DisplacementBlend does.
TEST(Displacement, AlphasBecomeTheWorldVertexBlend) {
  Disp d;
  d.alpha = [](int r, int c) { return r == 4 && c == 4 ? 300.0 : r == 0 && c == 1 ? -20.0 : 10.0 * (5 * r + c); };
  Compiled c;
  Compile(Vmf(d), c);
  ASSERT_FALSE(c.diagnostics.HasErrors()) << c.diagnostics.ToString();
  const WorldMesh mesh = BuildWorldMesh(c.brushes);
  ASSERT_EQ(mesh.vertices.size(), 25u);
  for (std::size_t k = 2; k < 24; ++k) EXPECT_FLOAT_EQ(mesh.vertices[k].alpha, 10.0f * static_cast<float>(k) / 255.0f) << k;
  EXPECT_EQ(mesh.vertices[0].alpha, 0.0f);
  EXPECT_EQ(mesh.vertices[1].alpha, 0.0f) << "-20 clamps to 0";
  EXPECT_EQ(mesh.vertices[24].alpha, 1.0f) << "300 clamps to 255";
}

TEST(Displacement, WorldMeshDrawsOnlyTheDisplacementOfADisplacedBrush) {
  Disp d;
  d.distance = [](int r, int c) { return r * 10.0 + c; };
  d.offset = [](int r, int c) { return r == 1 && c == 3 ? glm::dvec3(8, 0, 0) : glm::dvec3(0.0); };
  Compiled c;
  Compile(Vmf(d), c);
  ASSERT_FALSE(c.diagnostics.HasErrors()) << c.diagnostics.ToString();
  const WorldMesh mesh = BuildWorldMesh(c.brushes, [](std::string_view) { return glm::ivec2(256, 256); });
  ASSERT_EQ(mesh.batches.size(), 1u);  // vbsp drops the brush's other faces (dev/wall)
  EXPECT_EQ(mesh.batches[0].material, "nature/blendrockgrass");
  EXPECT_EQ(mesh.batches[0].index_count, 96u);
  ASSERT_EQ(mesh.vertices.size(), 25u);
  const WorldVertex& v = mesh.vertices[1 * 5 + 3];
  EXPECT_FLOAT_EQ(v.position.x, 56.0f);  // flat 48 + offset 8
  EXPECT_FLOAT_EQ(v.position.z, 29.0f);  // 16 + distance 13
  // Texture coordinates from the undisplaced position (48, 16, 16), not (56, 16, 29).
  EXPECT_FLOAT_EQ(v.uv.x, (48.0f / 0.25f) / 256.0f);
  EXPECT_FLOAT_EQ(v.uv.y, (-16.0f / 0.25f) / 256.0f);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto &a = mesh.vertices[mesh.indices[t]].position, &b = mesh.vertices[mesh.indices[t + 1]].position,
               &cc = mesh.vertices[mesh.indices[t + 2]].position;
    EXPECT_GT(glm::cross(a - b, cc - b).z, 0.0f);
  }
}

void ExpectRefused(const std::string& text, const std::string& message) {
  Diagnostics diagnostics;
  const auto map = LoadVmfFromBuffer("bad.vmf", text, diagnostics);
  ASSERT_TRUE(map.has_value());
  const std::string report = diagnostics.ToString();
  EXPECT_EQ(diagnostics.ErrorCount(), 1u) << report;
  EXPECT_NE(report.find("bad.vmf"), std::string::npos) << report;
  EXPECT_NE(report.find("entity 1 solid 2 side 1:"), std::string::npos) << report;
  EXPECT_NE(report.find(message), std::string::npos) << report;
  // Only the displacement is dropped: the solid keeps all its sides, and nothing of it is drawn.
  ASSERT_EQ(map->world.solids.size(), 1u);
  ASSERT_EQ(map->world.solids[0].sides.size(), 6u);
  EXPECT_TRUE(map->world.solids[0].sides[0].has_dispinfo);
  EXPECT_FALSE(map->world.solids[0].sides[0].dispinfo.has_value());
  const auto brushes = BuildMapBrushes(*map, diagnostics);
  EXPECT_EQ(brushes.size(), 1u);
  EXPECT_TRUE(BuildWorldMesh(brushes).indices.empty());
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Displacement, MalformedRowsAreReportedWithIdsAndDropTheDisplacement) {
  const std::string good = Vmf(Disp{});
  ExpectRefused(Replace(good, "distances {\n  \"row0\" \"0 0 0 0 0\"", "distances {\n  \"row0\" \"0 0 0 0\""),
                "dispinfo distances row0 '0 0 0 0' has 4 numbers, not 5;");
  ExpectRefused(Replace(good, "normals {\n  \"row0\" \"0 0 1 ", "normals {\n  \"row0\" \"0 nan 1 "),
                "dispinfo normals row0 value 'nan' is not a finite number");
  ExpectRefused(Replace(good, "offsets {\n  \"row0\" \"0 0 0 ", "offsets {\n  \"row0\" \"0 0 0 1e999 "),
                "dispinfo offsets row0 value '1e999' is not a finite number");
  ExpectRefused(Replace(good, "alphas {\n  \"row0\"", "alphas {\n  \"row7\""), "dispinfo alphas key 'row7' is not row0..row4");
  ExpectRefused(Replace(good, "\"elevation\" \"0\"", "\"elevation\" \"high\""), "dispinfo \"elevation\" 'high' is not a number");
  ExpectRefused(Replace(good, "\"startposition\" \"[0 0 16]\"", "\"startposition\" \"[0 16]\""),
                "dispinfo startposition '[0 16]' is not \"[x y z]\"");
}

TEST(Displacement, PowersOtherThanTwoToFourAreRefused) {
  Disp d;
  d.power = "5";
  ExpectRefused(Vmf(d), "dispinfo power '5' is not 2, 3 or 4");
  d.power = "1";
  ExpectRefused(Vmf(d), "dispinfo power '1' is not 2, 3 or 4");
  d.power = "2.5";
  ExpectRefused(Vmf(d), "dispinfo power '2.5' is not 2, 3 or 4");
}

TEST(Displacement, AFaceThatIsNotAQuadIsReportedAndNotDisplaced) {
  Disp d;
  // A vertical cut through (64, 32) and (32, 64) makes the top a pentagon.
  d.cut_side = "side { \"id\" \"7\" \"plane\" \"(64 32 0) (64 32 16) (32 64 16)\" \"material\" \"dev/wall\" }\n";
  Compiled c;
  Compile(Vmf(d), c);
  const std::string report = c.diagnostics.ToString();
  EXPECT_EQ(c.diagnostics.ErrorCount(), 1u) << report;
  EXPECT_NE(report.find("solid 2 side 1: a displacement needs a 4-sided face, this one has 5 corners"), std::string::npos)
      << report;
  ASSERT_EQ(c.brushes.size(), 1u);  // the brush itself is fine
  ASSERT_NE(c.top, nullptr);
  EXPECT_FALSE(c.top->dispinfo.has_value());
  EXPECT_FALSE(BuildDisplacementSurface(c.top->winding, c.top->plane.normal, VmfDispInfo{}).has_value());
  EXPECT_TRUE(BuildWorldMesh(c.brushes).indices.empty());
}

TEST(Displacement, HammerPowerThreeDisplacementBuilds) {
  Diagnostics diagnostics;
  const auto map = LoadVmf(kData + "/test_regression.vmf", diagnostics);
  ASSERT_TRUE(map.has_value());
  const auto brushes = BuildMapBrushes(*map, diagnostics);
  EXPECT_FALSE(diagnostics.HasErrors()) << diagnostics.ToString();
  std::size_t built = 0;
  for (const CompiledBrush& brush : brushes) {
    for (const BrushSide& side : brush.sides) {
      if (!side.dispinfo) continue;
      const auto surface = BuildDisplacementSurface(side.winding, side.plane.normal, *side.dispinfo);
      ASSERT_TRUE(surface.has_value());
      EXPECT_EQ(surface->positions.size(), static_cast<std::size_t>(surface->VertsPerSide() * surface->VertsPerSide()));
      EXPECT_EQ(surface->indices.size(), 3u * 2u * (1u << (2 * surface->power)));
      ++built;
    }
  }
  EXPECT_GE(built, 1u);
}

}  // namespace
}  // namespace p9
