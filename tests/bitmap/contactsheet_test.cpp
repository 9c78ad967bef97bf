// Contact sheet layout: panels where the geometry says, labels drawn where they belong, the key in
// a spare cell or under the grid, and no sheet without its font.
#include <gtest/gtest.h>

#include <cmath>

#include "bitmap/contactsheet.h"

namespace p9 {
namespace {

Image Solid(int w, int h, SheetColour c) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.At(x, y);
      p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 1.0f;
    }
  return image;
}

bool Near(const float* p, SheetColour c, float tolerance = 0.02f) {
  for (int i = 0; i < 3; ++i)
    if (std::fabs(p[i] - c[static_cast<std::size_t>(i)]) > tolerance) return false;
  return true;
}

// Pixels of `r` that are dark like text (well below the background and the key's white).
int TextPixels(const Image& sheet, const SheetRect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x)
      if (sheet.At(x, y)[0] < 0.5f && sheet.At(x, y)[1] < 0.5f && sheet.At(x, y)[2] < 0.5f) ++n;
  return n;
}

bool Inside(const SheetRect& r, const Image& sheet) {
  return r.x >= 0 && r.y >= 0 && r.x + r.width <= sheet.width && r.y + r.height <= sheet.height && !r.Empty();
}

bool Overlap(const SheetRect& a, const SheetRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

const SheetColour kColours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};

ContactSheetLayout FivePanels() {
  ContactSheetLayout layout;
  layout.columns = 3;
  for (int i = 0; i < 5; ++i)
    layout.panels.push_back({Solid(120, 80, kColours[i]), {"panel " + std::to_string(i)}});
  layout.key.title = "Key";
  layout.key.lines = {"what the panels show"};
  return layout;
}

TEST(ContactSheet, PanelsLandWhereTheGeometrySaysWithACaptionUnderEach) {
  const ContactSheet sheet = RenderContactSheet(FivePanels());
  ASSERT_EQ(sheet.error, "");
  const ContactSheetGeometry& g = sheet.geometry;
  EXPECT_EQ(g.rows, 2);
  EXPECT_EQ(g.columns, 3);
  ASSERT_EQ(g.images.size(), 5u);
  ASSERT_EQ(g.captions.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const SheetRect& r = g.images[i];
    EXPECT_EQ(r.width, 120);
    EXPECT_EQ(r.height, 80);
    ASSERT_TRUE(Inside(r, sheet.image)) << i;
    // Every pixel of the image area is the panel's own (images are pasted, never scaled).
    for (int y = r.y; y < r.y + r.height; y += 7)
      for (int x = r.x; x < r.x + r.width; x += 7) ASSERT_TRUE(Near(sheet.image.At(x, y), kColours[i])) << i << " at " << x << "," << y;
    // The caption band is under the image and has text in it.
    const SheetRect& c = g.captions[i];
    ASSERT_TRUE(Inside(c, sheet.image)) << i;
    EXPECT_EQ(c.y, r.y + r.height);
    EXPECT_GT(TextPixels(sheet.image, c), 30) << "caption of panel " << i << " is blank";
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(Overlap(r, g.images[j])) << i << " overlaps " << j;
  }
  // Row-major: panel 3 starts the second row under panel 0.
  EXPECT_EQ(g.images[3].x, g.images[0].x);
  EXPECT_GT(g.images[3].y, g.captions[0].y + g.captions[0].height - 1);
  EXPECT_GT(g.images[1].x, g.images[0].x + 119);
}

TEST(ContactSheet, KeyFillsTheSpareCellSoNoCellIsBlank) {
  const ContactSheet sheet = RenderContactSheet(FivePanels());
  ASSERT_EQ(sheet.error, "");
  const ContactSheetGeometry& g = sheet.geometry;
  ASSERT_TRUE(g.key_in_spare_cells);
  ASSERT_TRUE(Inside(g.key, sheet.image));
  // The sixth cell: right of panel 4, level with it.
  EXPECT_EQ(g.key.y, g.images[4].y);
  EXPECT_GT(g.key.x, g.images[4].x + g.images[4].width - 1);
  EXPECT_GT(TextPixels(sheet.image, g.key), 50);
  // No strip under the grid: the sheet ends just below the last row.
  EXPECT_LT(sheet.image.height - (g.captions[4].y + g.captions[4].height), 20);
}

TEST(ContactSheet, KeyIsAStripUnderTheGridWhenEveryCellIsTaken) {
  ContactSheetLayout layout = FivePanels();
  layout.panels.push_back({Solid(120, 80, kColours[5]), {"panel 5"}});
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const ContactSheetGeometry& g = sheet.geometry;
  EXPECT_FALSE(g.key_in_spare_cells);
  ASSERT_TRUE(Inside(g.key, sheet.image));
  EXPECT_GE(g.key.y, g.captions[5].y + g.captions[5].height);
  EXPECT_EQ(g.key.width, g.images[2].x + g.images[2].width - g.images[0].x) << "the strip spans the grid";
  EXPECT_GT(TextPixels(sheet.image, g.key), 50);
}

TEST(ContactSheet, TitleAndHeadersAreDrawnInTheirBands) {
  ContactSheetLayout layout = FivePanels();
  layout.title = "A title across the top";
  layout.column_headers = {"first", "second", "third"};
  layout.row_headers = {"row one", "row two\nand a second line"};
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const ContactSheetGeometry& g = sheet.geometry;
  ASSERT_TRUE(Inside(g.title, sheet.image));
  EXPECT_GT(TextPixels(sheet.image, g.title), 50);
  EXPECT_LE(g.title.y + g.title.height, g.images[0].y);
  ASSERT_EQ(g.column_headers.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    ASSERT_TRUE(Inside(g.column_headers[c], sheet.image));
    EXPECT_EQ(g.column_headers[c].x, g.images[c].x);
    EXPECT_LE(g.column_headers[c].y + g.column_headers[c].height, g.images[c].y);
    EXPECT_GT(TextPixels(sheet.image, g.column_headers[c]), 20) << "column header " << c;
  }
  ASSERT_EQ(g.row_headers.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_TRUE(Inside(g.row_headers[r], sheet.image));
    EXPECT_LE(g.row_headers[r].x + g.row_headers[r].width, g.images[0].x);
    EXPECT_GT(TextPixels(sheet.image, g.row_headers[r]), 20) << "row header " << r;
  }
  // The second header's second line lies below its first.
  const SheetRect second = g.row_headers[1];
  const int pitch = static_cast<int>(std::lround(layout.text_px * 1.25));
  EXPECT_GT(TextPixels(sheet.image, {second.x, second.y + pitch, second.width, pitch}), 20);
}

TEST(ContactSheet, CaptionsWrapToTheirCell) {
  ContactSheetLayout layout;
  layout.columns = 2;
  layout.panels.push_back({Solid(100, 40, kColours[0]), {"a caption far too long to fit on one line of a hundred pixels"}});
  layout.panels.push_back({Solid(100, 40, kColours[1]), {"short"}});
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const ContactSheetGeometry& g = sheet.geometry;
  const int pitch = static_cast<int>(std::lround(layout.text_px * 1.25));
  EXPECT_GE(g.captions[0].height, 3 * pitch);
  // Nothing of the long caption spills into the neighbour's caption band or the gap before it.
  const SheetRect gap{g.captions[0].x + g.captions[0].width, g.captions[0].y, g.captions[1].x - (g.captions[0].x + g.captions[0].width),
                      g.captions[0].height};
  EXPECT_EQ(TextPixels(sheet.image, gap), 0);
  // The short caption's band below its first line is empty.
  EXPECT_EQ(TextPixels(sheet.image, {g.captions[1].x, g.captions[1].y + pitch + 2, g.captions[1].width, g.captions[1].height - pitch - 2}), 0);
}

TEST(ContactSheet, TextOnlyPanelShowsItsCaptionInTheCell) {
  ContactSheetLayout layout;
  layout.columns = 2;
  layout.panels.push_back({Solid(160, 100, kColours[2]), {"image"}});
  layout.panels.push_back({Image(), {"not applicable", "the reason why"}});
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const SheetRect& cell = sheet.geometry.images[1];
  EXPECT_EQ(cell.width, 160);
  EXPECT_EQ(cell.height, 100);
  EXPECT_GT(TextPixels(sheet.image, cell), 50);
}

TEST(ContactSheet, KeyDrawsTheRampAndSwatches) {
  ContactSheetLayout layout = FivePanels();
  layout.key.ramp = {{1, 0, 0}, {0, 0, 1}};
  layout.key.ramp_ticks = {"low", "high"};
  layout.key.swatches = {{{0, 1, 0}, "green means this"}};
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const SheetRect& k = sheet.geometry.key;
  int red = 0, blue = 0, purple = 0, green = 0;
  for (int y = k.y; y < k.y + k.height; ++y)
    for (int x = k.x; x < k.x + k.width; ++x) {
      const float* p = sheet.image.At(x, y);
      red += Near(p, {1, 0, 0}, 0.05f);
      blue += Near(p, {0, 0, 1}, 0.05f);
      purple += Near(p, {0.5f, 0, 0.5f}, 0.05f);
      green += Near(p, {0, 1, 0}, 0.01f);
    }
  EXPECT_GT(red, 10);
  EXPECT_GT(blue, 10);
  EXPECT_GT(purple, 10) << "the ramp blends between its colours";
  EXPECT_GT(green, 20) << "the swatch";
}

TEST(ContactSheet, NoSheetWithoutItsFont) {
  ContactSheetLayout layout = FivePanels();
  layout.font = "/nonexistent/fonts/DejaVuSans.ttf";
  const ContactSheet sheet = RenderContactSheet(layout);
  EXPECT_NE(sheet.error.find("/nonexistent/fonts/DejaVuSans.ttf"), std::string::npos) << sheet.error;
  EXPECT_NE(sheet.error.find("fonts-dejavu-core"), std::string::npos) << sheet.error;
  EXPECT_EQ(sheet.image.width, 0);
  EXPECT_EQ(LabelFontProblem(layout.font), sheet.error);
  EXPECT_EQ(LabelFontProblem(LabelFontPath()), "");
}

TEST(ContactSheet, RefusesALayoutWithoutPanels) {
  ContactSheetLayout layout;
  EXPECT_NE(RenderContactSheet(layout).error, "");
  layout.panels.push_back({Solid(8, 8, kColours[0]), {}});
  layout.columns = 0;
  EXPECT_NE(RenderContactSheet(layout).error, "");
}

}  // namespace
}  // namespace p9
