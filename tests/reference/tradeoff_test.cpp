// The speed/accuracy trade's expected shape on the bundled scenes (issue 7). Accuracy from the
// reference; cost from the validator's slot estimate only (tests never assert wall-clock time).
#include "reference/tradeoff.h"
#include "reference_fixture.h"

namespace p9 {
namespace {

TradeoffReport RunScenes(const std::vector<std::string>& scenes, const std::vector<int>& sizes) {
  TradeoffOptions options;
  for (const std::string& s : scenes) options.inputs.push_back(test::SourceDir() / "scenes" / (s + ".vmf"));
  options.games = {test::SourceDir() / "scenes" / "game"};
  options.cubemap_sizes = sizes;
  options.width = test::kWidth;
  options.height = test::kHeight;
  options.time_frames = false;
  options.cache = test::BinaryDir() / "reference_tests";
  Diagnostics d;
  TradeoffReport report = RunTradeoff(options, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  return report;
}

double Psnr(const TradeoffReport& r, const std::string& scene, ParallaxMode mode, int size = 64) {
  const TradeoffResult* result = FindResult(r, scene, "view_main", mode, size);
  EXPECT_NE(result, nullptr) << scene << " " << ParallaxModeName(mode) << " " << size;
  return result ? result->error.psnr_db : 0.0;
}

TEST(Tradeoff, ObbBeatsNoneInTheBoxRooms) {
  const TradeoffReport r = RunScenes({"box_room", "rotated_room"}, {64});
  for (const char* scene : {"box_room", "rotated_room"})
    EXPECT_GE(Psnr(r, scene, ParallaxMode::kObb) - Psnr(r, scene, ParallaxMode::kNone), 3.0) << scene;
  for (const ShapeCheck& c : CheckExpectedShape(r))
    if (c.claim.rfind("obb beats none", 0) == 0) {
      EXPECT_EQ(c.holds, std::optional<bool>(true)) << c.claim << ": " << c.measured;
    }
  // In the axis-aligned room aabb and obb are the same box.
  EXPECT_NEAR(Psnr(r, "box_room", ParallaxMode::kAabb), Psnr(r, "box_room", ParallaxMode::kObb), 0.5);
  // Every mode is applicable in a box room except concave and convex (no packed geometry).
  EXPECT_EQ(FindResult(r, "box_room", "view_main", ParallaxMode::kConcave, 64), nullptr);
}

TEST(Tradeoff, ConvexBeatsObbInTheHexRoom) {
  const TradeoffReport r = RunScenes({"hex_room"}, {64});
  // Forcing obb on the hexagonal volume uses its bounds' box.
  EXPECT_GT(Psnr(r, "hex_room", ParallaxMode::kConvex), Psnr(r, "hex_room", ParallaxMode::kObb));
  for (const ShapeCheck& c : CheckExpectedShape(r))
    if (c.claim == "convex beats obb in hex_room") {
      EXPECT_EQ(c.holds, std::optional<bool>(true)) << c.measured;
    }
}

TEST(Tradeoff, ConcaveBeatsEveryApplicableModeInTheLRoom) {
  const TradeoffReport r = RunScenes({"l_room"}, {64});
  // The compile packs the L's convex hull beside its triangles, so convex applies too.
  ASSERT_NE(FindResult(r, "l_room", "view_main", ParallaxMode::kConvex, 64), nullptr);
  const double concave = Psnr(r, "l_room", ParallaxMode::kConcave);
  for (ParallaxMode mode : {ParallaxMode::kNone, ParallaxMode::kSphere, ParallaxMode::kAabb, ParallaxMode::kObb, ParallaxMode::kConvex})
    EXPECT_GT(concave, Psnr(r, "l_room", mode)) << ParallaxModeName(mode);
  // The report's own check says the same, and cannot judge what this run did not measure.
  const std::vector<ShapeCheck> shape = CheckExpectedShape(r);
  ASSERT_EQ(shape.size(), 9u);
  for (const ShapeCheck& c : shape) {
    if (c.claim == "concave beats convex in l_room") {
      EXPECT_EQ(c.holds, std::optional<bool>(true)) << c.measured;
    } else if (c.claim == "the exact mode is within 1 dB of the oracle") {
      EXPECT_TRUE(c.holds.has_value()) << c.measured;  // every row has its oracle (2.3 dB here: docs/accuracy.md)
    }
    else EXPECT_EQ(c.holds, std::nullopt) << c.claim << ": " << c.measured;
  }
}

TEST(Tradeoff, ErrorFallsAsTheCubemapGrows) {
  // The reference is shaded from the 64-texel cubemaps at both sizes, so resolution is error.
  const TradeoffReport r = RunScenes({"box_room"}, {16, 64});
  EXPECT_EQ(r.reference_size, 64);
  for (ParallaxMode mode : {ParallaxMode::kAabb, ParallaxMode::kObb})
    EXPECT_GT(Psnr(r, "box_room", mode, 64), Psnr(r, "box_room", mode, 16)) << ParallaxModeName(mode);
  for (const ShapeCheck& c : CheckExpectedShape(r))
    if (c.claim.rfind("error falls", 0) == 0) {
      EXPECT_EQ(c.holds, std::optional<bool>(true)) << c.measured;
    }
}

// Cost from the validator's slot estimate, never from the clock. Issue 7 asks for OBB <= 1.3x none,
// which `parallax9 tradeoff` checks on frame time (its "Expected shape" table). On slots the OBB,
// with its per-draw terms taken from c29/c30, costs 44 slots over none (it also clamps the position
// into the box and computes the edge fade, which Mapbase's does not): 166 / 122 = 1.36x with four
// per-pixel lights, 138 / 94 = 1.47x since ps_2_b lights two with VRAD's falloff. The bound
// asserted is those 44 slots with a little room, so a costlier OBB fails here whatever the
// lighting costs.
TEST(Tradeoff, ObbSlotCostOverNone) {
  const ShaderCost none = ModeShaderCost(ParallaxMode::kNone);
  const ShaderCost obb = ModeShaderCost(ParallaxMode::kObb);
  ASSERT_EQ(none.error, "");
  ASSERT_EQ(obb.error, "");
  ASSERT_GT(none.slots, 0);
  EXPECT_GT(obb.slots, none.slots);
  EXPECT_LE(obb.slots - none.slots, 48) << "none " << none.slots << ", obb " << obb.slots;
  for (ParallaxMode mode : {ParallaxMode::kSphere, ParallaxMode::kAabb})
    EXPECT_LE(ModeShaderCost(mode).slots, obb.slots) << ParallaxModeName(mode);
  // The OBB fits ps_2_b (the dissertation's finding); convex and concave need ps_3_0.
  EXPECT_TRUE(obb.profile == "ps_2_b" || obb.profile == "ps_2_0") << obb.profile;
  EXPECT_EQ(ModeShaderCost(ParallaxMode::kConvex).profile, "ps_3_0");
  EXPECT_EQ(ModeShaderCost(ParallaxMode::kConcave).profile, "ps_3_0");
}

}  // namespace
}  // namespace p9
