// Labelled contact sheets: images in a grid, each with a caption under it, optional column headers
// above the grid and row headers to its left, a title across the top, and a key (legend). The key
// fills the spare cells at the end of the last row when there are any and it fits there, else it
// is a strip under the grid, so a sheet with a key has no blank cell.
//
// Text is drawn with OpenImageIO's ImageBufAlgo::render_text (FreeType) in DejaVu Sans, from
// Debian's fonts-dejavu-core. Without the font there is no sheet: RenderContactSheet says which
// file and package are missing rather than drawing an unlabelled one.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bitmap/image.h"

namespace p9 {

using SheetColour = std::array<float, 3>;  // linear RGB 0..1, as written to the PNG

// The font the labels are set in: DejaVuSans.ttf of fonts-dejavu-core (the CMake cache variable
// P9_LABEL_FONT, default /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf).
std::filesystem::path LabelFontPath();
// Empty when `font` is a font file OpenImageIO can draw with; otherwise a message naming the file
// and the Debian package that provides it.
std::string LabelFontProblem(const std::filesystem::path& font);

struct SheetPanel {
  Image image;                       // drawn top-left in its cell, clamped to 0..1; empty: a text-only cell
  std::vector<std::string> caption;  // lines under the image (in the cell for a text-only one), wrapped to the cell
};

// A key: a title, lines of text, a colour ramp with tick labels, and colour swatches with their meaning.
struct SheetKey {
  std::string title;
  std::vector<std::string> lines;  // wrapped to the key's width
  // The ramp is a bar from left to right through these colours (blended linearly between them);
  // ramp_ticks are spread evenly under it, the first at its left end and the last at its right.
  std::vector<SheetColour> ramp;
  std::vector<std::string> ramp_ticks;
  std::vector<std::pair<SheetColour, std::string>> swatches;  // one line each
  bool Empty() const { return title.empty() && lines.empty() && ramp.empty() && swatches.empty(); }
};

struct ContactSheetLayout {
  std::string title;                        // across the top, wrapped to the sheet width
  int columns = 3;                          // >= 1
  std::vector<std::string> column_headers;  // none, or one per column (above it)
  std::vector<std::string> row_headers;     // none, or one per row (left of it); '\n' separates lines
  std::vector<SheetPanel> panels;           // row-major
  SheetKey key;
  int text_px = 16;                         // font size in pixels (line pitch 1.25x)
  std::filesystem::path font = LabelFontPath();
};

struct SheetRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool Empty() const { return width <= 0 || height <= 0; }
};

// Where everything landed (tests check the layout with it).
struct ContactSheetGeometry {
  int rows = 0, columns = 0;
  std::vector<SheetRect> images;    // per panel: its image area (the cell's image area for a text-only panel)
  std::vector<SheetRect> captions;  // per panel: the caption band under the image
  std::vector<SheetRect> column_headers, row_headers;
  SheetRect title;
  SheetRect key;                    // the spare cells or the strip under the grid; empty without a key
  bool key_in_spare_cells = false;
};

struct ContactSheet {
  Image image;                    // RGBA, alpha 1; empty when `error` is set
  ContactSheetGeometry geometry;
  std::string error;              // why there is no sheet (the font is missing, text could not be drawn)
};

// Lays out and draws the sheet. The background is kSheetBackground, text kSheetText.
[[nodiscard]] ContactSheet RenderContactSheet(const ContactSheetLayout& layout);

inline constexpr SheetColour kSheetBackground{0.93f, 0.93f, 0.93f};
inline constexpr SheetColour kSheetText{0.08f, 0.08f, 0.08f};

}  // namespace p9
