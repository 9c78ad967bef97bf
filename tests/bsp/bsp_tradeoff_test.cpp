// `tradeoff MAP.bsp`: the map's own baked cubemaps and parallax9's rebuilt ones are separate
// scenes, each measured against the same ray-traced reference. The fixture's baked cubemap is one
// flat colour (bsp_fixture.h), the rebuilt one sees the room: the rebuilt rows must be nearer.
#include <gtest/gtest.h>

#include <cmath>

#include "bitmap/imageio.h"
#include "bsp_fixture.h"
#include "engine/bspmap.h"
#include "reference/tradeoff.h"
#include "reference/tradeoffjobs.h"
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
    // The rebuilt cubes are EXRs the oracle reads; the baked ones are the pakfile's VTFs: no oracle.
    EXPECT_TRUE(rebuilt->oracle_gap_db.has_value()) << ParallaxModeName(mode);
    EXPECT_FALSE(baked->oracle_gap_db.has_value()) << ParallaxModeName(mode);
  }
  const nlohmann::json json = TradeoffJson(report);
  EXPECT_EQ(json["results"][0]["cubemaps"], "rebuilt");
  // Read back, the report writes the same JSON, captures included (sweep merge relies on it).
  EXPECT_EQ(TradeoffJson(TradeoffReportFromJson(json)).dump(1), json.dump(1));
  // Like with like: the one sample's rebuilt cube against its baked HDR VTF, at the baked size.
  ASSERT_EQ(report.captures.size(), 1u);
  const CaptureComparison& c = report.captures[0];
  EXPECT_EQ(c.sample, fx.cubemap);
  EXPECT_EQ(c.size, test::kFixtureCubemapPixels);
  EXPECT_EQ(c.baked, "hdr");
  EXPECT_EQ(c.problem, "");
  EXPECT_GT(c.overall.rmse, 0.1) << "the baked cube is one flat colour, the rebuilt one sees the room";
  ASSERT_EQ(json["capture"].size(), 1u);
  EXPECT_EQ(json["capture"][0]["sample"], fx.cubemap);
  EXPECT_EQ(json["capture"][0]["faces"].size(), 6u);
  EXPECT_EQ(json["capture"][0]["faces"][4]["face"], "+z");
  EXPECT_DOUBLE_EQ(json["capture"][0]["psnr_db"].get<double>(), c.overall.psnr_db);
}

// CompareCapture against known errors: the baked HDR faces are the fixture's one colour; a strip
// whose face k is that colour plus (k + 1) / 64 on every channel (exact in half floats) has an RMSE
// of (k + 1) / 64 on face k, and sqrt(91 / 6) / 64 over the whole cube.
TEST(BspTradeoff, CaptureComparisonMeasuresEachFaceInD3DOrder) {
  const auto dir = test::ScratchDir("bsp_tests", "capture");
  const test::BspFixture fx = test::WriteBspFixture(dir);
  Diagnostics d;
  const auto map = ReadBspMap(fx.bsp, d);
  ASSERT_TRUE(map.has_value()) << d.ToString();
  const int n = test::kFixtureCubemapPixels;
  Image strip(n, 6 * n);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        float* p = strip.At(x, face * n + y);
        for (int k = 0; k < 3; ++k) p[k] = test::kFixtureHdrColour[k] + static_cast<float>(face + 1) / 64.0f;
        p[3] = 1.0f;
      }
  ASSERT_EQ(WriteImageFile(dir / "rebuilt.exr", strip), "");
  const CaptureComparison c = CompareCapture(*map, map->cubemaps.at(0), dir / "rebuilt.exr");
  ASSERT_EQ(c.problem, "");
  EXPECT_EQ(c.baked, "hdr");
  for (int face = 0; face < 6; ++face) {
    EXPECT_NEAR(c.faces[static_cast<std::size_t>(face)].rmse, (face + 1) / 64.0, 1e-6) << "face " << face;
    EXPECT_NEAR(c.faces[static_cast<std::size_t>(face)].psnr_db, 20 * std::log10(64.0 / (face + 1)), 1e-4) << "face " << face;
  }
  EXPECT_NEAR(c.overall.rmse, std::sqrt(91.0 / 6.0) / 64.0, 1e-6);
  // A rebuilt cube of another size is not compared, and says why.
  ASSERT_EQ(WriteImageFile(dir / "small.exr", Image(n / 2, 3 * n)), "");
  const CaptureComparison small = CompareCapture(*map, map->cubemaps.at(0), dir / "small.exr");
  EXPECT_NE(small.problem.find("the rebuilt cube is 8 px, the baked one 16x16"), std::string::npos) << small.problem;
}

}  // namespace
}  // namespace p9
