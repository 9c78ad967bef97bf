// The tradeoff contact sheet as a golden image: TradeoffSheetLayout on a made-up report (fixed
// images and figures, so the picture depends on the layout, the labels and the font only, not on
// llvmpipe or Embree) drawn by bitmap's RenderContactSheet. The two layers are held to different
// standards:
//  * the image panels (ContactSheetGeometry::images of panels with an image) are CPU arithmetic
//    and must equal the golden's 8-bit values exactly;
//  * the text (everything else: captions, headers, title, key) is set by the system's FreeType in
//    DejaVu Sans, which a font or FreeType package update may re-hint. Each text band is compared
//    by its ink (the darkness it adds over kSheetBackground): the total within 10% of the golden's
//    and its centroid within 2 px. Re-hinted or sub-pixel-shifted glyphs pass; a missing, extra or
//    misplaced line of text fails. What the text says is checked by TradeoffSheet.* below.
// On failure the actual sheet and an 8x diff go to build/test-output/golden/sheets/;
// P9_UPDATE_GOLDEN=1 (scripts/rebaseline) rewrites the golden instead.
#include <cmath>
#include <cstdlib>
#include <sstream>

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

// Largest per-channel difference inside `r`, in 8-bit steps.
int MaxStepsIn(const Image& a, const Image& b, const SheetRect& r) {
  int worst = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, static_cast<int>(std::lround(std::abs(a.At(x, y)[c] - b.At(x, y)[c]) * 255.0f)));
  return worst;
}

struct Ink {
  double amount = 0, cx = 0, cy = 0;  // total darkness over the background, and its centroid
};

Ink InkIn(const Image& image, const SheetRect& r) {
  Ink ink;
  const float background = kSheetBackground[0], text = kSheetText[0];
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const float* p = image.At(x, y);
      const double d = std::clamp((background - (p[0] + p[1] + p[2]) / 3.0) / (background - text), 0.0, 1.0);
      ink.amount += d, ink.cx += d * x, ink.cy += d * y;
    }
  if (ink.amount > 0) ink.cx /= ink.amount, ink.cy /= ink.amount;
  return ink;
}

// Empty when `actual` matches `golden` by the rules above; otherwise every band that does not.
std::string CompareSheet(const Image& actual, const Image& golden, const ContactSheetGeometry& g, const ContactSheetLayout& layout) {
  if (actual.width != golden.width || actual.height != golden.height) return "the size differs from the golden's";
  std::ostringstream problems;
  for (std::size_t i = 0; i < g.images.size(); ++i) {
    if (layout.panels[i].image.width == 0) continue;
    if (const int steps = MaxStepsIn(actual, golden, g.images[i]); steps > 0)
      problems << "image panel " << i << " differs by up to " << steps << "/255 (must be exact)\n";
  }
  std::vector<std::pair<std::string, SheetRect>> bands = {{"title", g.title}, {"key", g.key}};
  for (std::size_t i = 0; i < g.captions.size(); ++i) bands.push_back({"caption " + std::to_string(i), g.captions[i]});
  for (std::size_t i = 0; i < g.column_headers.size(); ++i) bands.push_back({"column header " + std::to_string(i), g.column_headers[i]});
  for (std::size_t i = 0; i < g.row_headers.size(); ++i) bands.push_back({"row header " + std::to_string(i), g.row_headers[i]});
  for (const auto& [name, rect] : bands) {
    if (rect.Empty()) continue;
    const Ink a = InkIn(actual, rect), e = InkIn(golden, rect);
    const double shift = std::hypot(a.cx - e.cx, a.cy - e.cy);
    if (std::abs(a.amount - e.amount) > 0.10 * e.amount + 1.0 || (e.amount > 0 && shift > 2.0))
      problems << name << ": ink " << std::lround(a.amount) << " against the golden's " << std::lround(e.amount) << ", centroid moved "
               << std::lround(shift) << " px\n";
  }
  return problems.str();
}

// An 8-bit round trip, as the golden is stored.
Image Stored(const Image& image, const std::filesystem::path& path) {
  Image stored;
  EXPECT_EQ(WriteImageFile(path.string(), image), "");
  EXPECT_EQ(ReadImageFile(path.string(), stored), "");
  return stored;
}

std::filesystem::path GoldenPath() { return test::SourceDir() / "tests" / "golden" / "sheets" / "tradeoff.png"; }

TEST(TradeoffSheetGolden, MatchesTheGoldenImage) {
  const ContactSheetLayout layout = TradeoffSheetLayout(MadeUpReport());
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const auto golden = GoldenPath();
  if (std::getenv("P9_UPDATE_GOLDEN") != nullptr) {
    ASSERT_EQ(WriteImageFile(golden.string(), sheet.image), "");
    return;
  }
  Image expected;
  ASSERT_EQ(ReadImageFile(golden.string(), expected), "") << "missing golden " << golden << "; run scripts/rebaseline";
  const auto out = test::BinaryDir() / "test-output" / "golden" / "sheets";
  const Image stored = Stored(sheet.image, out / "tradeoff.actual.png");
  const std::string problems = CompareSheet(stored, expected, sheet.geometry, layout);
  if (!problems.empty()) {
    if (stored.width == expected.width && stored.height == expected.height) {
      EXPECT_EQ(WriteImageFile((out / "tradeoff.diff.png").string(), DifferenceImage(stored, expected)), "");
    }
    ADD_FAILURE() << "tradeoff sheet:\n" << problems << "actual and diff written to " << out;
  } else {
    std::filesystem::remove(out / "tradeoff.actual.png");
  }
}

// The comparison's own tolerance, on the golden itself: text moved by a pixel (as re-hinted glyphs
// move) passes; a panel pixel one step off, a caption line gone, or a header moved 4 px fail.
TEST(TradeoffSheetGolden, TheComparisonToleratesHintingButNotMissingTextOrPanelChanges) {
  const ContactSheetLayout layout = TradeoffSheetLayout(MadeUpReport());
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  Image golden;
  ASSERT_EQ(ReadImageFile(GoldenPath().string(), golden), "");
  const ContactSheetGeometry& g = sheet.geometry;
  // Moves the contents of `r` right by `dx` (background fills the gap).
  const auto shifted = [&](Image image, const SheetRect& r, int dx) {
    const Image original = image;
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x) {
        const int from = x - dx;
        for (int c = 0; c < 3; ++c)
          image.At(x, y)[c] = from >= r.x && from < r.x + r.width ? original.At(from, y)[c] : kSheetBackground[static_cast<std::size_t>(c)];
      }
    return image;
  };
  Image hinted = golden;
  for (const SheetRect& r : g.captions) hinted = shifted(hinted, r, 1);
  EXPECT_EQ(CompareSheet(hinted, golden, g, layout), "");

  Image panel = golden;
  panel.At(g.images[0].x + 5, g.images[0].y + 5)[1] += 1.0f / 255.0f;
  EXPECT_NE(CompareSheet(panel, golden, g, layout).find("image panel 0 differs by up to 1/255"), std::string::npos);

  Image missing = golden;
  const SheetRect& caption = g.captions[2];
  for (int y = caption.y; y < caption.y + caption.height; ++y)
    for (int x = caption.x; x < caption.x + caption.width; ++x)
      for (int c = 0; c < 3; ++c) missing.At(x, y)[c] = kSheetBackground[static_cast<std::size_t>(c)];
  EXPECT_NE(CompareSheet(missing, golden, g, layout).find("caption 2: ink 0 against"), std::string::npos) << CompareSheet(missing, golden, g, layout);

  EXPECT_NE(CompareSheet(shifted(golden, g.column_headers[1], 4), golden, g, layout).find("column header 1"), std::string::npos);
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
