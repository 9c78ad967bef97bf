// parallax9's compile of the fixture room's VMF next to the BSP bsp_fixture.h writes as VBSP and
// Mapbase would (CompareCompiles): matched samples, sizes, patched materials and OBB rows, checked
// against values worked out from the room's box by hand, not from either reader.
#include "engine/compilediff.h"

#include <gtest/gtest.h>

#include "../bsp/bsp_fixture.h"
#include "compare_fixture.h"
#include "scratch_dir.h"
#include "materialsystem/envmapparallaxkeys.h"
#include "vmf/vmf.h"

namespace p9 {
namespace {

// The room's inside is x, y in -256..256 and z in 0..256, so the world -> [0,1]^3 rows are
// x/512 + 1/2, y/512 + 1/2 and z/256.
const ObbRows kRoomRows = {glm::dvec4(1.0 / 512, 0, 0, 0.5), glm::dvec4(0, 1.0 / 512, 0, 0.5), glm::dvec4(0, 0, 1.0 / 256, 0)};

struct Sides {
  CompiledMap ours;
  BspMap theirs;
};

Sides Compile(const std::string& test, const test::CompareVmfOptions& options = {}) {
  const auto dir = test::ScratchDir("compare_tests", test);
  const auto fixture = test::WriteBspFixture(dir);
  const auto vmf_path = test::WriteCompareVmf(dir, options);
  Diagnostics d;
  const auto vmf = LoadVmf(vmf_path, d);
  EXPECT_TRUE(vmf) << d.ToString();
  CompileOptions compile;
  compile.games = {dir / "vmfgame"};
  Sides s{CompileMap(*vmf, compile, d), {}};
  auto bsp = ReadBspMap(fixture.bsp, d);
  EXPECT_TRUE(bsp) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  s.theirs = std::move(*bsp);
  return s;
}

void ExpectRows(const ObbRows& rows, const ObbRows& expected, const std::string& side) {
  for (std::size_t r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(rows[r][c], expected[r][c], 1e-9) << side << " row " << r + 1 << " value " << c;
}

TEST(CompareCompiles, TheSameRoomMatchesSampleSizeMaterialsAndRows) {
  const Sides s = Compile("same");
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 1u);
  const SampleComparison& sample = c.samples[0];
  EXPECT_EQ(sample.origin, glm::ivec3(0, 0, 64));
  ASSERT_TRUE(sample.ours && sample.theirs);
  EXPECT_EQ(sample.ours->size, 16);
  EXPECT_EQ(sample.theirs->size, 16);
  EXPECT_EQ(sample.ours->mode, "aabb");
  EXPECT_EQ(sample.theirs->mode, "obb");
  EXPECT_EQ(sample.ours->materials, std::vector<std::string>{"maps/p9_box/dev/p9_floor_0_0_64"});
  EXPECT_EQ(sample.theirs->materials, std::vector<std::string>{"maps/p9_box/dev/p9_floor_0_0_64"});
  ASSERT_TRUE(sample.ours->obb_rows && sample.theirs->obb_rows);
  ExpectRows(*sample.ours->obb_rows, kRoomRows, "parallax9");
  ExpectRows(*sample.theirs->obb_rows, kRoomRows, "VBSP");
  ASSERT_TRUE(sample.row_difference && sample.box_difference);
  EXPECT_LE(*sample.row_difference, kObbRowTolerance);
  EXPECT_NEAR(*sample.box_difference, 0.0, 1e-6);
  EXPECT_LE(*sample.reordered_row_difference, kObbRowTolerance);
  EXPECT_TRUE(sample.Same()) << sample.differences[0];
  EXPECT_EQ(c.same, 1);
  EXPECT_EQ(c.differ + c.only_ours + c.only_theirs, 0);
  EXPECT_TRUE(c.unbound_theirs.empty());
}

TEST(CompareCompiles, ADifferentCubemapSizeIsReported) {
  const Sides s = Compile("size", {.cubemapsize = "6"});  // 2^5 = 32 px against the BSP's 16
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 1u);
  ASSERT_TRUE(c.samples[0].ours && c.samples[0].theirs);
  EXPECT_EQ(c.samples[0].ours->size, 32);
  EXPECT_EQ(c.samples[0].theirs->size, 16);
  ASSERT_EQ(c.samples[0].differences.size(), 1u);
  EXPECT_EQ(c.samples[0].differences[0], "size: parallax9 32 px, VBSP 16 px");
  EXPECT_EQ(c.differ, 1);
}

TEST(CompareCompiles, OriginsMatchAfterTruncationTowardsZero) {
  // (int) -0.6 is 0 (floor would give -1), as VBSP's Cubemap_InsertSample casts.
  const Sides s = Compile("truncate", {.cubemap_origin = "0.9 -0.6 64.7"});
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 1u);
  ASSERT_TRUE(c.samples[0].ours && c.samples[0].theirs);
  EXPECT_EQ(c.samples[0].ours->origin, glm::dvec3(0.9, -0.6, 64.7));
  EXPECT_EQ(c.samples[0].ours->materials, std::vector<std::string>{"maps/p9_box/dev/p9_floor_0_0_64"});
  EXPECT_TRUE(c.samples[0].Same()) << c.samples[0].differences[0];
}

TEST(CompareCompiles, SamplesAndMaterialsOnlyOneSideHas) {
  const Sides s = Compile("one_side", {.cubemap_origin = "100.5 0 64"});
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[0].origin, glm::ivec3(100, 0, 64));
  ASSERT_TRUE(c.samples[0].ours);
  EXPECT_FALSE(c.samples[0].theirs);
  EXPECT_EQ(c.samples[0].ours->materials, std::vector<std::string>{"maps/p9_box/dev/p9_floor_100_0_64"});
  EXPECT_EQ(c.samples[1].origin, glm::ivec3(0, 0, 64));
  EXPECT_FALSE(c.samples[1].ours);
  ASSERT_TRUE(c.samples[1].theirs);
  EXPECT_EQ(c.samples[1].theirs->materials, std::vector<std::string>{"maps/p9_box/dev/p9_floor_0_0_64"});
  EXPECT_EQ(c.only_ours, 1);
  EXPECT_EQ(c.only_theirs, 1);
  EXPECT_EQ(c.same + c.differ, 0);
}

TEST(CompareCompiles, MaterialsBindingOnlyOneSideAreListed) {
  Sides s = Compile("materials");
  s.ours.materials[0].name = "maps/p9_box/dev/p9_other_0_0_64";
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 1u);
  EXPECT_EQ(c.samples[0].materials_only_ours, std::vector<std::string>{"maps/p9_box/dev/p9_other_0_0_64"});
  EXPECT_EQ(c.samples[0].materials_only_theirs, std::vector<std::string>{"maps/p9_box/dev/p9_floor_0_0_64"});
  EXPECT_FALSE(c.samples[0].Same());
}

TEST(CompareCompiles, RowsInAnotherOrderAreTheSameBoxAndWrongRowsAreNot) {
  Sides s = Compile("rows");
  ASSERT_EQ(s.theirs.materials.size(), 1u);
  auto set = [&](const std::string& key, const std::string& value) {
    for (auto& [k, v] : s.theirs.materials[0].params)
      if (k == key) v = value;
  };
  // Mapbase's rows come from the first winding, so x and y may swap and an axis may run backwards.
  set("$envmapparallaxobb1", "[0 0.001953 0 0.5]");
  set("$envmapparallaxobb2", "[-0.001953125 0 0 0.5]");
  set("$envmapparallaxobb3", "[0 0 -0.00390625 1]");  // z from the ceiling down: 1 - z/256
  CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_TRUE(c.samples[0].row_difference && c.samples[0].box_difference);
  EXPECT_NEAR(*c.samples[0].row_difference, 1.0, 1e-9);  // row 3's w: 0 against 1
  ASSERT_TRUE(c.samples[0].reordered_row_difference);
  EXPECT_NEAR(*c.samples[0].reordered_row_difference, 0.001953125 - 0.001953, 1e-12);
  EXPECT_LT(*c.samples[0].box_difference, 0.1);  // %f's 6 decimals: 1.25e-7 * 256 units
  ASSERT_EQ(c.samples[0].differences.size(), 1u);
  EXPECT_NE(c.samples[0].differences[0].find("the same box"), std::string::npos) << c.samples[0].differences[0];

  set("$envmapparallaxobb3", "[0 0 0.0078125 0]");  // a room 128 units high
  c = CompareCompiles(s.ours, s.theirs);
  ASSERT_TRUE(c.samples[0].box_difference);
  EXPECT_NEAR(*c.samples[0].box_difference, 128.0, 1e-3);
  EXPECT_NE(c.samples[0].differences[0].find("the boxes by 128 units"), std::string::npos) << c.samples[0].differences[0];

  set("$envmapparallaxobb3", "[0 0 zero 0]");
  c = CompareCompiles(s.ours, s.theirs);
  EXPECT_FALSE(c.samples[0].theirs->obb_rows);
  EXPECT_NE(c.samples[0].differences[0].find("'[0 0 zero 0]' is not four numbers [a b c d]"), std::string::npos) << c.samples[0].differences[0];
}

TEST(CompareCompiles, ASampleWithoutAVolumeHasRowsOnlyOnVbspsSide) {
  const Sides s = Compile("no_volume", {.volume = false});
  const CompileComparison c = CompareCompiles(s.ours, s.theirs);
  ASSERT_EQ(c.samples.size(), 1u);
  EXPECT_EQ(c.samples[0].ours->mode, "none");
  EXPECT_FALSE(c.samples[0].ours->obb_rows);
  ASSERT_EQ(c.samples[0].differences.size(), 1u);
  EXPECT_EQ(c.samples[0].differences[0], "OBB rows only in VBSP's materials (parallax9 mode none)");
}

TEST(ParseVmtVector, RowsAreFourNumbersInBrackets) {
  EXPECT_EQ(ParseVmtVector("[0.001953 0.000000 0.000000 0.500000]", 4), glm::dvec4(0.001953, 0, 0, 0.5));
  EXPECT_EQ(ParseVmtVector(" [1 2 3 4] ", 4), glm::dvec4(1, 2, 3, 4));
  EXPECT_EQ(ParseVmtVector("[\t0  64 -8 ]", 3), glm::dvec4(0, 64, -8, 0));
  EXPECT_FALSE(ParseVmtVector("[1 2 3]", 4));
  EXPECT_FALSE(ParseVmtVector("[1 2 3 4 5]", 4));
  EXPECT_FALSE(ParseVmtVector("1 2 3 4", 4)) << "without brackets Source's material var is not a vector";
  EXPECT_FALSE(ParseVmtVector("{1 2 3 4}", 4)) << "a 0-255 colour, not a row";
  EXPECT_FALSE(ParseVmtVector("[1 2 nan 4]", 4));
  EXPECT_FALSE(ParseVmtVector("[1 2 3 4]]", 4));
}

}  // namespace
}  // namespace p9
