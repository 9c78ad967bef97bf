// `tradeoff MAP.bsp`: the map's own baked cubemaps and parallax9's rebuilt ones are separate
// scenes, each measured against the same ray-traced reference. The fixture's baked cubemap is one
// flat colour (bsp_fixture.h), the rebuilt one sees the room: the rebuilt rows must be nearer.
#include <gtest/gtest.h>

#include "bsp_fixture.h"
#include "reference/tradeoff.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

TEST(BspTradeoff, BakedAndRebuiltCubemapsAreSeparateRows) {
  const auto dir = test::ScratchDir("bsp_tests", "tradeoff");
  const test::BspFixture fx = test::WriteBspFixture(dir);
  TradeoffOptions options;
  options.inputs = {fx.bsp};
  options.games = {fx.game};
  options.cubemap_sizes = {16};
  options.modes = {ParallaxMode::kNone, ParallaxMode::kObb};
  options.width = 64, options.height = 48;
  options.time_frames = false;
  options.cache = dir / "cache";
  Diagnostics d;
  const TradeoffReport report = RunTradeoff(options, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  for (ParallaxMode mode : options.modes) {
    const TradeoffResult* rebuilt = FindResult(report, "p9_box (rebuilt)", "view_main", mode, 16);
    const TradeoffResult* baked = FindResult(report, "p9_box (baked)", "view_main", mode, test::kFixtureCubemapPixels);
    ASSERT_NE(rebuilt, nullptr) << ParallaxModeName(mode);
    ASSERT_NE(baked, nullptr) << ParallaxModeName(mode);
    EXPECT_EQ(rebuilt->cubemaps, "rebuilt");
    EXPECT_EQ(baked->cubemaps, "baked");
    EXPECT_GT(rebuilt->error.psnr_db, baked->error.psnr_db + 10) << ParallaxModeName(mode) << ": the flat baked colour is far from the room";
  }
  const nlohmann::json json = TradeoffJson(report);
  EXPECT_EQ(json["results"][0]["cubemaps"], "rebuilt");
}

}  // namespace
}  // namespace p9
