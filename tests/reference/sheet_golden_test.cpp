// The tradeoff contact sheet as a golden image: TradeoffSheetLayout on a made-up report (fixed
// images and figures, so the picture depends on the layout, the labels and the font only, not on
// llvmpipe or Embree) drawn by bitmap's RenderContactSheet. Everything is CPU arithmetic and
// FreeType, so the tolerance is tight: 2/255 per channel, no pixel over it. On failure the actual
// sheet and an 8x diff go to build/test-output/golden/sheets/; P9_UPDATE_GOLDEN=1
// (scripts/rebaseline) rewrites the golden instead.
#include <cstdlib>

#include "bitmap/imageio.h"
#include "reference/tradeoff.h"
#include "reference_fixture.h"

namespace p9 {
namespace {

constexpr int kW = 160, kH = 120;

// A checkerboard of coloured squares, shifted `shift` pixels to the right (a parallax error).
Image Checker(int shift, float tint = 0.0f) {
  Image image(kW, kH);
  const float colours[4][3] = {{0.9f, 0.3f, 0.2f}, {0.2f, 0.6f, 0.9f}, {0.95f, 0.9f, 0.3f}, {0.3f, 0.8f, 0.4f}};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int cx = ((x + shift) / 20) % 2, cy = (y / 20) % 2;
      const float* c = colours[cx + 2 * cy];
      float* p = image.At(x, y);
      p[0] = c[0] + tint, p[1] = c[1], p[2] = c[2], p[3] = 1.0f;
    }
  return image;
}

// The lower half reflects.
Image Mask() {
  Image image(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      float* p = image.At(x, y);
      const float v = y >= kH / 2 ? 1.0f : 0.0f;
      p[0] = p[1] = p[2] = v, p[3] = 1.0f;
    }
  return image;
}

TradeoffResult Result(const std::string& scene, ParallaxMode mode, double psnr, double rmse, double max_error, double ms) {
  TradeoffResult r;
  r.scene = scene;
  r.view = "view_main";
  r.mode = mode;
  r.cubemap_size = 64;
  r.error.psnr_db = psnr;
  r.error.rmse = rmse;
  r.error.max_error = max_error;
  r.frame_ms = {ms * 0.9, ms, ms * 1.2};
  return r;
}

TradeoffReport MadeUpReport() {
  TradeoffReport report;
  report.reference_size = 64;
  TradeoffView box{"box_room", "view_main", 64, Checker(0), Mask(), {}, Checker(0, 0.01f)};
  box.reflections = {{ParallaxMode::kNone, Checker(9)}, {ParallaxMode::kAabb, Checker(1)}, {ParallaxMode::kObb, Checker(1, 0.02f)}};
  TradeoffView hex{"hex_room", "view_main", 64, Checker(3), Mask(), {}, {}};
  hex.reflections = {{ParallaxMode::kNone, Checker(13)}, {ParallaxMode::kObb, Checker(6)}, {ParallaxMode::kConvex, Checker(3, 0.03f)}};
  report.views = {box, hex};
  report.results = {Result("box_room", ParallaxMode::kNone, 14.52, 0.1883, 0.702, 2.41),
                    Result("box_room", ParallaxMode::kAabb, 29.87, 0.0321, 0.702, 2.55),
                    Result("box_room", ParallaxMode::kObb, 29.61, 0.0331, 0.702, 2.58),
                    Result("hex_room", ParallaxMode::kNone, 12.08, 0.2490, 0.702, 2.39),
                    Result("hex_room", ParallaxMode::kObb, 17.33, 0.1362, 0.702, 2.60),
                    Result("hex_room", ParallaxMode::kConvex, 34.10, 0.0197, 0.030, 3.87)};
  report.skipped = {"box_room: convex not applicable (c0_0_64: keeps aabb (the compile packed no planes for it))"};
  return report;
}

TEST(TradeoffSheetGolden, MatchesTheGoldenImage) {
  const ContactSheet sheet = RenderContactSheet(TradeoffSheetLayout(MadeUpReport()));
  ASSERT_EQ(sheet.error, "");
  const auto golden = test::SourceDir() / "tests" / "golden" / "sheets" / "tradeoff.png";
  if (std::getenv("P9_UPDATE_GOLDEN") != nullptr) {
    ASSERT_EQ(WriteImageFile(golden.string(), sheet.image), "");
    return;
  }
  Image expected;
  ASSERT_EQ(ReadImageFile(golden.string(), expected), "") << "missing golden " << golden << "; run scripts/rebaseline";
  // The golden is an 8-bit PNG: compare the sheet as it would be stored.
  Image stored;
  const auto out = test::BinaryDir() / "test-output" / "golden" / "sheets";
  ASSERT_EQ(WriteImageFile((out / "tradeoff.actual.png").string(), sheet.image), "");
  ASSERT_EQ(ReadImageFile((out / "tradeoff.actual.png").string(), stored), "");
  const ImageDifference diff = CompareImages(stored, expected, 2.0f / 255.0f);
  if (diff.size_mismatch || diff.failing_pixels > 0) {
    EXPECT_EQ(WriteImageFile((out / "tradeoff.diff.png").string(), DifferenceImage(stored, expected)), "");
    ADD_FAILURE() << "tradeoff sheet: " << (diff.size_mismatch ? "size differs from the golden's; " : "") << diff.failing_pixels
                  << " pixels differ by more than 2/255 (max " << diff.max_error << "); actual and diff written to " << out;
  } else {
    std::filesystem::remove(out / "tradeoff.actual.png");
  }
}

// The sheet's own structure, independent of the golden: the oracle's column and a column per mode
// measured anywhere, two rows per view, and a "not applicable" cell (text only) where a view lacks
// a mode (or the oracle was not measured).
TEST(TradeoffSheet, ColumnsPerModeRowsPerViewAndNotApplicableCells) {
  const ContactSheetLayout layout = TradeoffSheetLayout(MadeUpReport());
  ASSERT_EQ(layout.columns, 6);  // reference, oracle, none, aabb, obb, convex
  EXPECT_EQ(layout.column_headers,
            (std::vector<std::string>{"reference (ray traced)", "oracle (exact hits, this cube)", "none", "aabb", "obb", "convex"}));
  ASSERT_EQ(layout.row_headers.size(), 4u);
  EXPECT_NE(layout.row_headers[0].find("box_room\nview_main\ncubemap 64"), std::string::npos) << layout.row_headers[0];
  EXPECT_NE(layout.row_headers[3].find("hex_room"), std::string::npos);
  ASSERT_EQ(layout.panels.size(), 24u);
  // box_room's convex cell (row 0, column 5) says why; hex_room's aabb cell (row 2, column 3) too.
  const SheetPanel& box_convex = layout.panels[5];
  EXPECT_EQ(box_convex.image.width, 0);
  ASSERT_EQ(box_convex.caption.size(), 2u);
  EXPECT_EQ(box_convex.caption[1], "c0_0_64: keeps aabb (the compile packed no planes for it)");
  EXPECT_EQ(layout.panels[15].image.width, 0);
  // The oracle's cells: box_room's with its PSNR against the reference (red 0.01 off: RMSE
  // 0.01 / sqrt(3), 44.77 dB),
  // hex_room's without an image.
  EXPECT_EQ(layout.panels[1].caption, (std::vector<std::string>{"PSNR 44.77 dB", "the capture floor"}));
  EXPECT_EQ(layout.panels[13].image.width, 0);
  EXPECT_EQ(layout.panels[13].caption, (std::vector<std::string>{"oracle: not measured"}));
  // Figures under the images: PSNR and time on the reflection row, RMSE on the error row.
  EXPECT_EQ(layout.panels[3].caption, (std::vector<std::string>{"PSNR 29.87 dB", "median 2.55 ms"}));
  EXPECT_EQ(layout.panels[9].caption.front(), "RMSE 0.0321");
  EXPECT_FALSE(layout.key.ramp.empty());
  EXPECT_EQ(layout.key.ramp.back(), ErrorHeatColour(kErrorHeatFullScale));
}

}  // namespace
}  // namespace p9
