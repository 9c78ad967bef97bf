// `parallax9 tradeoff --blend` and `--prop-path` (issue 16): the seam metrics on synthetic images
// with answers worked out by hand, the --prop-path parser, and the two_rooms scene, where
// blending two samples must make the doorway's seam closer to the reference and the chrome
// sphere's reflection change smoothly as it crosses into the hall.
#include <cmath>

#include "reference/tradeoff.h"
#include "reference/tradeoffjobs.h"
#include "reference_fixture.h"

namespace p9 {
namespace {

constexpr int kW = 10, kH = 4;

void Set(Image& image, int x, int y, float r, float g, float b, float a) {
  float* p = image.At(x, y);
  p[0] = r, p[1] = g, p[2] = b, p[3] = a;
}

// Rows 0..2 reflect, row 3 does not. Origins: (10, 20, 30) left of x = 5, (110, 20, 30) from it.
Image Origins(bool split = true) {
  Image image(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) Set(image, x, y, split && x >= 5 ? 110.0f : 10.0f, 20.0f, 30.0f, y < 3 ? 1.0f : 0.0f);
  return image;
}

Image Mask() {
  Image image(kW, kH);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < kW; ++x) Set(image, x, y, 1, 1, 1, 1);
  return image;
}

// The reference rises 0.1 per column; the raster is 0.2 above it from the boundary on, and 0.5
// more in the last column (outside the band, so a band that grew would see it).
Image Reference() {
  Image image(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float v = 0.1f * static_cast<float>(x);
      Set(image, x, y, v, v, v, 1);
    }
  return image;
}

Image Raster() {
  Image image = Reference();
  for (int y = 0; y < kH; ++y)
    for (int x = 5; x < kW; ++x)
      for (int c = 0; c < 3; ++c) image.At(x, y)[c] += x == kW - 1 ? 0.7f : 0.2f;
  return image;
}

TEST(TradeoffSeams, BandAndJumpOnAVerticalBoundary) {
  const SeamBand band = FindSeamBand({Origins()}, Mask());
  // One pair per reflective row, (4, y)-(5, y); none in the non-reflective row, none vertical.
  ASSERT_EQ(band.pairs.size(), 3u);
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(band.pairs[static_cast<std::size_t>(y)].first, y * kW + 4);
    EXPECT_EQ(band.pairs[static_cast<std::size_t>(y)].second, y * kW + 5);
  }
  // kSeamBandHalfWidth = 3 columns each side, x = 2..7, in the three reflective rows.
  EXPECT_EQ(band.pixels, 18);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) EXPECT_EQ(band.mask.At(x, y)[0], y < 3 && x >= 2 && x <= 7 ? 1.0f : 0.0f) << x << "," << y;

  const std::optional<SeamError> seam = MeasureSeams(Raster(), Reference(), band);
  ASSERT_TRUE(seam.has_value());
  EXPECT_EQ(seam->pixels, 18);
  EXPECT_EQ(seam->pairs, 3);
  // 9 of the 18 band pixels are 0.2 off in every channel: MSE 0.02, RMSE 0.1414, PSNR 16.99 dB.
  EXPECT_NEAR(seam->psnr_db, 20.0 * std::log10(1.0 / std::sqrt(0.02)), 1e-4);
  EXPECT_NEAR(seam->psnr_db, 16.9897, 1e-3);
  // Across each pair the raster changes by 0.5 + 0.2 - 0.4 = 0.3, the reference by 0.1.
  ASSERT_TRUE(seam->jump.has_value());
  EXPECT_NEAR(*seam->jump, 3.0, 1e-5);
  // The reference itself across its own seam: exact, and as smooth as itself.
  const std::optional<SeamError> truth = MeasureSeams(Reference(), Reference(), band);
  ASSERT_TRUE(truth.has_value());
  EXPECT_EQ(truth->psnr_db, 200.0);
  EXPECT_NEAR(*truth->jump, 1.0, 1e-6);
}

TEST(TradeoffSeams, NarrowerBandAndSeveralOriginImages) {
  // Half-width 1: only the pair's own pixels; the step covers half of them (MSE 0.02 again).
  const SeamBand narrow = FindSeamBand({Origins()}, Mask(), 1);
  EXPECT_EQ(narrow.pixels, 6);
  // A boundary in either image counts (tradeoff passes K = 1's and the strongest slot's).
  const SeamBand both = FindSeamBand({Origins(false), Origins(true)}, Mask());
  EXPECT_EQ(both.pairs.size(), 3u);
  EXPECT_EQ(both.pixels, 18);
}

TEST(TradeoffSeams, NoBoundaryOrAFlatReference) {
  const SeamBand none = FindSeamBand({Origins(false)}, Mask());
  EXPECT_TRUE(none.pairs.empty());
  EXPECT_EQ(none.pixels, 0);
  EXPECT_FALSE(MeasureSeams(Raster(), Reference(), none).has_value());
  // A reference that does not change across the boundary: PSNR still, no jump ratio.
  Image flat(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) Set(flat, x, y, 0.5f, 0.5f, 0.5f, 1);
  const std::optional<SeamError> seam = MeasureSeams(Raster(), flat, FindSeamBand({Origins()}, Mask()));
  ASSERT_TRUE(seam.has_value());
  EXPECT_FALSE(seam->jump.has_value());
}

TEST(TradeoffPropPath, Parses) {
  std::string error;
  const std::optional<PropPath> path = ParsePropPath("mover:160,256,64:1000, 256 ,64:24", error);
  ASSERT_TRUE(path.has_value()) << error;
  EXPECT_EQ(path->prop, "mover");
  EXPECT_EQ(path->from, glm::vec3(160, 256, 64));
  EXPECT_EQ(path->to, glm::vec3(1000, 256, 64));
  EXPECT_EQ(path->steps, 24);
  const std::pair<const char*, const char*> bad[] = {
      {"mover:1,2,3:4,5,6", "four parts"},      {":1,2,3:4,5,6:5", "prop name"},      {"mover:1,2:4,5,6:5", "the start '1,2'"},
      {"mover:1,2,3:4,5,x:5", "the end '4,5,x'"}, {"mover:1,2,3:4,5,6:1", "STEPS '1'"}, {"mover:1,2,3:4,5,6:2.5", "STEPS '2.5'"},
      {"mover:1,2,3:4,5,6:5:", "four parts"}};
  for (const auto& [text, expected] : bad) {
    error.clear();
    EXPECT_FALSE(ParsePropPath(text, error).has_value()) << text;
    EXPECT_NE(error.find(expected), std::string::npos) << text << ": " << error;
  }
}

// two_rooms at K = 1 and 2 in its own mode (aabb): the floor is one face, which K = 1 draws with
// the hall's sample, so the square room's floor reflects the hall; blended, each room's floor
// takes its own sample and the two cross over near the doorway, where the seam band lies.
TEST(TradeoffBlend, TwoRoomsSeamAndPropPath) {
  TradeoffOptions options;
  options.inputs = {test::SourceDir() / "scenes" / "two_rooms.vmf"};
  options.games = {test::SourceDir() / "scenes" / "game"};
  options.views = {"two_rooms_camera", "view_hall"};
  options.cubemap_sizes = {16};
  options.modes = {ParallaxMode::kAabb};
  options.blends = {1, 2};
  options.width = test::kWidth;
  options.height = test::kHeight;
  options.time_frames = false;
  options.cache = test::BinaryDir() / "reference_tests";
  std::string error;
  options.prop_path = ParsePropPath("mover:160,256,64:1000,256,64:24", error);
  ASSERT_TRUE(options.prop_path.has_value()) << error;
  Diagnostics d;
  const TradeoffReport r = RunTradeoff(options, d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  for (const char* view : {"two_rooms_camera", "view_hall"}) {
    const TradeoffResult* one = FindResult(r, "two_rooms", view, ParallaxMode::kAabb, 16, 1);
    const TradeoffResult* two = FindResult(r, "two_rooms", view, ParallaxMode::kAabb, 16, 2);
    ASSERT_NE(one, nullptr) << view;
    ASSERT_NE(two, nullptr) << view;
    ASSERT_TRUE(one->seam && two->seam) << view;
    // 9.8 -> 19.7 dB and 12.6 -> 15.0 dB: the exact pass keeps each room's box to its own sample,
    // so the crossover (and the band, which follows K = 4's strongest slot) is the doorway.
    EXPECT_GE(two->seam->psnr_db - one->seam->psnr_db, 2.0) << view << ": " << one->seam->psnr_db << " dB at K = 1, " << two->seam->psnr_db
                                                          << " dB at K = 2";
    EXPECT_EQ(one->rerender_identical, std::optional<bool>(true)) << view;
    EXPECT_EQ(two->rerender_identical, std::nullopt) << view;
  }
  for (const ShapeCheck& c : CheckExpectedShape(r))
    if (c.claim.rfind("blending raises", 0) == 0 || c.claim.rfind("at K = 1", 0) == 0) {
      EXPECT_EQ(c.holds, std::optional<bool>(true)) << c.claim << ": " << c.measured;
    }
  // From view_hall the sphere is seen through the doorway the whole way (two_rooms_camera never
  // sees it: it starts behind that camera's left edge, and stays there).
  const PropPathResult* k1 = nullptr;
  const PropPathResult* k2 = nullptr;
  for (const PropPathResult& p : r.prop_path_results)
    if (p.view == "view_hall") (p.blend == 1 ? k1 : k2) = &p;
    else EXPECT_FALSE(p.max_step.has_value()) << p.view;
  ASSERT_NE(k1, nullptr);
  ASSERT_NE(k2, nullptr);
  ASSERT_EQ(k1->step_rmse.size(), 23u);
  ASSERT_TRUE(k1->max_step && k2->max_step);
  EXPECT_GT(k1->prop_pixels.front(), 10);
  // Blending spreads the switch between the rooms' samples over the steps the influences overlap:
  // the largest step and the step where K = 1 switches both fall. (With VRAD's shadowed light the
  // doorway itself changes the sphere's reflection over three steps at every K, so the fall is
  // no longer the 0.23x of the unshadowed lighting: docs/blending.md.)
  EXPECT_LT(*k2->max_step, *k1->max_step) << "K = 1 " << *k1->max_step << " at step " << k1->max_at << ", K = 2 " << *k2->max_step;
  const auto at_switch = k2->step_rmse.at(static_cast<std::size_t>(k1->max_at - 1));
  ASSERT_TRUE(at_switch.has_value());
  EXPECT_LT(*at_switch, 0.75 * *k1->max_step) << "K = 1 " << *k1->max_step << " at step " << k1->max_at << ", K = 2 " << *at_switch << " there";
  // report.json read back (TradeoffReportFromJson) writes the same JSON: `sweep merge` joins shards
  // through this pair, so a field written but not read fails here.
  const nlohmann::json json = TradeoffJson(r);
  TradeoffReport back = TradeoffReportFromJson(json);
  back.prop_path = r.prop_path;  // the options', not the report's (sweep merge sets it the same way)
  EXPECT_EQ(TradeoffJson(back).dump(1), json.dump(1));
}

}  // namespace
}  // namespace p9
