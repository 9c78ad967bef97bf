#include "bitmap/contactsheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace p9 {
namespace {

constexpr SheetColour kKeyBackground{1.0f, 1.0f, 1.0f};
constexpr SheetColour kTextCellBackground{0.84f, 0.84f, 0.84f};

// Text measured and drawn in one font at one size.
class Typesetter {
 public:
  Typesetter(const std::filesystem::path& font, int px) : font_(font.string()), px_(px), pitch_(static_cast<int>(std::lround(px * 1.25))) {}
  int Px() const { return px_; }
  int Pitch() const { return pitch_; }

  int Width(const std::string& text) const {
    if (text.empty()) return 0;
    const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(text, px_, font_);
    return roi.defined() ? roi.xend : 0;
  }

  // `text` split at '\n', each part wrapped at spaces to `width` (a word wider than that stays whole).
  std::vector<std::string> Wrap(const std::string& text, int width) const {
    std::vector<std::string> lines;
    std::istringstream parts(text);
    std::string part;
    while (std::getline(parts, part, '\n')) {
      std::istringstream words(part);
      std::string word, line;
      while (words >> word) {
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && Width(candidate) > width) {
          lines.push_back(line);
          line = word;
        } else {
          line = candidate;
        }
      }
      lines.push_back(line);
    }
    return lines;
  }
  std::vector<std::string> Wrap(const std::vector<std::string>& texts, int width) const {
    std::vector<std::string> lines;
    for (const std::string& t : texts)
      for (std::string& l : Wrap(t, width)) lines.push_back(std::move(l));
    return lines;
  }

  // Draws `lines` from the top of `box` down, clipped to it; false with `error` set when
  // OpenImageIO fails.
  bool Draw(OIIO::ImageBuf& buf, const std::vector<std::string>& lines, const SheetRect& box, std::string& error,
            OIIO::ImageBufAlgo::TextAlignX align = OIIO::ImageBufAlgo::TextAlignX::Left, int x = -1) const {
    const float colour[4] = {kSheetText[0], kSheetText[1], kSheetText[2], 1.0f};
    const OIIO::ROI clip(box.x, box.x + box.width, box.y, box.y + box.height, 0, 1, 0, 4);
    const int anchor = x >= 0 ? x : box.x;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].empty()) continue;
      const int baseline = box.y + static_cast<int>(i) * pitch_ + px_;
      if (baseline - px_ >= box.y + box.height) break;
      if (!OIIO::ImageBufAlgo::render_text(buf, anchor, baseline, lines[i], px_, font_, colour, align,
                                           OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, clip)) {
        error = "cannot draw the label '" + lines[i] + "' in " + font_ + ": " + buf.geterror();
        return false;
      }
    }
    return true;
  }

 private:
  std::string font_;
  int px_, pitch_;
};

OIIO::ROI Roi(const SheetRect& r) { return OIIO::ROI(r.x, r.x + r.width, r.y, r.y + r.height, 0, 1, 0, 4); }

void Fill(OIIO::ImageBuf& buf, const SheetRect& r, const SheetColour& c) {
  const float colour[4] = {c[0], c[1], c[2], 1.0f};
  OIIO::ImageBufAlgo::fill(buf, colour, Roi(r));
}

void Outline(OIIO::ImageBuf& buf, const SheetRect& r) {
  const float colour[4] = {kSheetText[0], kSheetText[1], kSheetText[2], 1.0f};
  OIIO::ImageBufAlgo::render_box(buf, r.x, r.y, r.x + r.width - 1, r.y + r.height - 1, colour, false);
}

void Blit(OIIO::ImageBuf& buf, const Image& image, int x, int y) {
  std::vector<float> clamped(image.pixels.size());
  for (std::size_t i = 0; i < clamped.size(); ++i) clamped[i] = i % 4 == 3 ? 1.0f : std::clamp(image.pixels[i], 0.0f, 1.0f);
  buf.set_pixels(Roi({x, y, image.width, image.height}), OIIO::TypeDesc::FLOAT, clamped.data());
}

// The key's content laid out for an inner width: every line it draws, and its height with padding.
struct KeyLines {
  std::vector<std::string> text;  // title and lines, wrapped
  int ramp_width = 0;
  int tick_rows = 0;  // 2: alternate ticks on a second row (a narrow key)
  int height = 0;
};

KeyLines LayOutKey(const SheetKey& key, const Typesetter& t, int width, int pad) {
  KeyLines k;
  const int inner = std::max(1, width - 2 * pad);
  if (!key.title.empty()) k.text = t.Wrap(key.title, inner);
  for (std::string& l : t.Wrap(key.lines, inner)) k.text.push_back(std::move(l));
  k.height = pad + static_cast<int>(k.text.size()) * t.Pitch();
  if (!key.ramp.empty()) {
    // Ticks are spaced evenly, the first left-aligned at the bar's start, the last right-aligned at
    // its end, the others centred; the bar is made wide enough that neighbours never touch, and
    // where the key is too narrow for that the ticks alternate between two rows.
    const std::size_t n = key.ramp_ticks.size();
    auto extent_left = [&](std::size_t i) { return i == 0 ? 0 : i + 1 == n ? t.Width(key.ramp_ticks[i]) : (t.Width(key.ramp_ticks[i]) + 1) / 2; };
    auto extent_right = [&](std::size_t i) { return i == 0 ? t.Width(key.ramp_ticks[i]) : i + 1 == n ? 0 : (t.Width(key.ramp_ticks[i]) + 1) / 2; };
    auto width_for = [&](std::size_t stride) {  // bar width so that ticks `stride` apart do not touch
      int spacing = 0;
      for (std::size_t i = 0; i + stride < n; ++i)
        spacing = std::max(spacing, (extent_right(i) + extent_left(i + stride) + t.Px() + static_cast<int>(stride) - 1) / static_cast<int>(stride));
      return n > 1 ? spacing * static_cast<int>(n - 1) : (n == 1 ? t.Width(key.ramp_ticks[0]) : 0);
    };
    int ticks = width_for(1);
    k.tick_rows = n == 0 ? 0 : 1;
    if (ticks > inner && n > 2) ticks = width_for(2), k.tick_rows = 2;
    k.ramp_width = std::min(inner, std::max(16 * t.Px(), ticks));
    k.height += pad / 2 + t.Pitch() + k.tick_rows * t.Pitch();
  }
  k.height += static_cast<int>(key.swatches.size()) * t.Pitch() + pad;
  return k;
}

bool DrawKey(OIIO::ImageBuf& buf, const SheetKey& key, const KeyLines& k, const Typesetter& t, const SheetRect& box, int pad,
             std::string& error) {
  Fill(buf, box, kKeyBackground);
  Outline(buf, box);
  const int x = box.x + pad;
  const int inner = std::max(1, box.width - 2 * pad);
  int y = box.y + pad;
  if (!t.Draw(buf, k.text, {x, y, inner, static_cast<int>(k.text.size()) * t.Pitch()}, error)) return false;
  y += static_cast<int>(k.text.size()) * t.Pitch();
  if (!key.ramp.empty()) {
    y += pad / 2;
    const SheetRect bar{x, y, k.ramp_width, t.Pitch() - 2};
    for (int i = 0; i < bar.width; ++i) {
      const float f = bar.width > 1 ? static_cast<float>(i) / static_cast<float>(bar.width - 1) : 0.0f;
      const float pos = f * static_cast<float>(key.ramp.size() - 1);
      const std::size_t lo = std::min(static_cast<std::size_t>(pos), key.ramp.size() - 1);
      const std::size_t hi = std::min(lo + 1, key.ramp.size() - 1);
      const float w = pos - static_cast<float>(lo);
      SheetColour c;
      for (std::size_t ch = 0; ch < 3; ++ch) c[ch] = key.ramp[lo][ch] * (1 - w) + key.ramp[hi][ch] * w;
      Fill(buf, {bar.x + i, bar.y, 1, bar.height}, c);
    }
    Outline(buf, bar);
    y += t.Pitch();
    const std::size_t n = key.ramp_ticks.size();
    for (std::size_t i = 0; i < n; ++i) {
      using Align = OIIO::ImageBufAlgo::TextAlignX;
      const Align align = n == 1 || i == 0 ? Align::Left : i + 1 == n ? Align::Right : Align::Center;
      const int at = n == 1 ? x : x + static_cast<int>(std::lround(static_cast<double>(bar.width - 1) * static_cast<double>(i) / static_cast<double>(n - 1)));
      const int row_y = y + (k.tick_rows == 2 && i % 2 == 1 ? t.Pitch() : 0);
      if (!t.Draw(buf, {key.ramp_ticks[i]}, {box.x, row_y, box.width, t.Pitch()}, error, align, at)) return false;
    }
    y += k.tick_rows * t.Pitch();
  }
  for (const auto& [colour, meaning] : key.swatches) {
    const SheetRect swatch{x, y + 2, t.Pitch() - 4, t.Pitch() - 4};
    Fill(buf, swatch, colour);
    Outline(buf, swatch);
    const int text_x = x + t.Pitch() + pad / 2;
    if (!t.Draw(buf, {meaning}, {text_x, y, box.x + box.width - text_x, t.Pitch()}, error)) return false;
    y += t.Pitch();
  }
  return true;
}

}  // namespace

std::filesystem::path LabelFontPath() { return P9_LABEL_FONT; }

std::string LabelFontProblem(const std::filesystem::path& font) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font, ec))
    return "the font " + font.string() +
           " is missing: contact sheet labels are set in DejaVu Sans from the Debian package fonts-dejavu-core "
           "(scripts/install-deps installs it)";
  const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size("Ag", 16, font.string());
  if (!roi.defined())
    return "the font " + font.string() + " cannot be used for labels (OpenImageIO's render_text through FreeType): " + OIIO::geterror();
  return {};
}

ContactSheet RenderContactSheet(const ContactSheetLayout& layout) {
  ContactSheet sheet;
  if (layout.panels.empty()) {
    sheet.error = "a contact sheet needs at least one panel";
    return sheet;
  }
  if (layout.columns < 1 || layout.text_px < 6) {
    sheet.error = "a contact sheet needs at least one column and text of at least 6 px";
    return sheet;
  }
  if (std::string problem = LabelFontProblem(layout.font); !problem.empty()) {
    sheet.error = std::move(problem);
    return sheet;
  }
  const Typesetter t(layout.font, layout.text_px);
  const int pad = std::max(2, layout.text_px / 2);
  const int n = static_cast<int>(layout.panels.size());
  const int columns = layout.columns;
  const int rows = (n + columns - 1) / columns;
  ContactSheetGeometry& g = sheet.geometry;
  g.rows = rows;
  g.columns = columns;

  int cell_w = 0, image_h = 0;
  for (const SheetPanel& p : layout.panels) cell_w = std::max(cell_w, p.image.width), image_h = std::max(image_h, p.image.height);
  if (cell_w == 0) cell_w = 12 * t.Px();
  if (image_h == 0) image_h = 4 * t.Pitch();
  std::vector<std::vector<std::string>> captions;
  std::size_t caption_lines = 0;
  for (const SheetPanel& p : layout.panels) {
    captions.push_back(t.Wrap(p.caption, p.image.width > 0 ? cell_w : cell_w - 2 * pad));
    if (p.image.width > 0) caption_lines = std::max(caption_lines, captions.back().size());
  }
  const int caption_h = caption_lines > 0 ? static_cast<int>(caption_lines) * t.Pitch() + pad / 2 : pad / 2;
  const int cell_h = image_h + caption_h;

  std::vector<std::vector<std::string>> row_lines;
  int header_w = 0;
  for (const std::string& h : layout.row_headers) {
    row_lines.push_back(t.Wrap(h, 1 << 20));
    for (const std::string& l : row_lines.back()) header_w = std::max(header_w, t.Width(l));
  }
  if (header_w > 0) header_w += pad;
  std::vector<std::vector<std::string>> column_lines;
  std::size_t column_line_count = 0;
  for (const std::string& h : layout.column_headers) {
    column_lines.push_back(t.Wrap(h, cell_w));
    column_line_count = std::max(column_line_count, column_lines.back().size());
  }
  const int column_h = column_line_count > 0 ? static_cast<int>(column_line_count) * t.Pitch() + pad / 2 : 0;

  const int grid_x = pad + header_w;
  const int grid_w = columns * cell_w + (columns - 1) * pad;
  const int width = grid_x + grid_w + pad;
  const std::vector<std::string> title = layout.title.empty() ? std::vector<std::string>{} : t.Wrap(layout.title, width - 2 * pad);
  const int title_h = title.empty() ? 0 : static_cast<int>(title.size()) * t.Pitch() + pad / 2;
  const int grid_y = pad + title_h + column_h;
  const int grid_h = rows * cell_h + (rows - 1) * pad;

  // The key: in the spare cells of the last row when it fits there, else a strip under the grid.
  KeyLines key_lines;
  int height = grid_y + grid_h + pad;
  const int spare = rows * columns - n;
  if (!layout.key.Empty()) {
    if (spare > 0) {
      const int first = n % columns;
      g.key = {grid_x + first * (cell_w + pad), grid_y + (rows - 1) * (cell_h + pad), spare * cell_w + (spare - 1) * pad, cell_h};
      key_lines = LayOutKey(layout.key, t, g.key.width, pad);
      g.key_in_spare_cells = key_lines.height <= g.key.height;
    }
    if (!g.key_in_spare_cells) {
      key_lines = LayOutKey(layout.key, t, grid_w, pad);
      g.key = {grid_x, grid_y + grid_h + pad, grid_w, key_lines.height};
      height += pad + key_lines.height;
    }
  }

  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
  Fill(buf, {0, 0, width, height}, kSheetBackground);
  std::string& error = sheet.error;
  if (!title.empty()) {
    g.title = {pad, pad, width - 2 * pad, title_h};
    if (!t.Draw(buf, title, g.title, error)) return sheet;
  }
  for (std::size_t c = 0; c < column_lines.size() && c < static_cast<std::size_t>(columns); ++c) {
    const SheetRect r{grid_x + static_cast<int>(c) * (cell_w + pad), pad + title_h, cell_w, column_h};
    g.column_headers.push_back(r);
    if (!t.Draw(buf, column_lines[c], r, error)) return sheet;
  }
  for (std::size_t r = 0; r < row_lines.size() && r < static_cast<std::size_t>(rows); ++r) {
    const SheetRect box{pad, grid_y + static_cast<int>(r) * (cell_h + pad), header_w - pad, cell_h};
    g.row_headers.push_back(box);
    if (!t.Draw(buf, row_lines[r], box, error)) return sheet;
  }
  for (int i = 0; i < n; ++i) {
    const SheetPanel& p = layout.panels[static_cast<std::size_t>(i)];
    const int x = grid_x + (i % columns) * (cell_w + pad), y = grid_y + (i / columns) * (cell_h + pad);
    if (p.image.width > 0 && p.image.height > 0) {
      g.images.push_back({x, y, p.image.width, p.image.height});
      g.captions.push_back({x, y + image_h, cell_w, caption_h});
      Blit(buf, p.image, x, y);
      if (!t.Draw(buf, captions[static_cast<std::size_t>(i)], g.captions.back(), error)) return sheet;
    } else {
      g.images.push_back({x, y, cell_w, image_h});
      g.captions.push_back({x, y + image_h, cell_w, 0});
      Fill(buf, g.images.back(), kTextCellBackground);
      if (!t.Draw(buf, captions[static_cast<std::size_t>(i)], {x + pad, y + pad, cell_w - 2 * pad, image_h - 2 * pad}, error)) return sheet;
    }
  }
  if (!g.key.Empty() && !DrawKey(buf, layout.key, key_lines, t, g.key, pad, error)) return sheet;

  sheet.image = Image(width, height);
  if (!buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, sheet.image.pixels.data())) {
    error = "cannot read the sheet back: " + buf.geterror();
    sheet.image = Image();
  }
  return sheet;
}

}  // namespace p9
