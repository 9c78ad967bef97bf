// Seams and prop paths for `parallax9 tradeoff --blend` (issue 16): where the K = 1 sample choice
// changes between neighbouring pixels, how wrong and how abrupt the reflection is there, and the
// `--prop-path` argument.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "reference/tradeoff.h"

namespace p9 {
namespace {

bool Reflective(const Image& origin, const Image& mask, int x, int y) { return origin.At(x, y)[3] > 0.5f && mask.At(x, y)[0] > 0.5f; }

bool OriginsDiffer(const Image& origin, int x0, int y0, int x1, int y1) {
  const float* a = origin.At(x0, y0);
  const float* b = origin.At(x1, y1);
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz > 0.25f;  // samples' origins are whole units apart
}

// Both pixels reflective and their samples differ in one of the images.
bool IsBoundary(const std::vector<Image>& origins, const Image& mask, int x0, int y0, int x1, int y1) {
  bool differ = false;
  for (const Image& o : origins) {
    if (!Reflective(o, mask, x0, y0) || !Reflective(o, mask, x1, y1)) return false;
    differ = differ || OriginsDiffer(o, x0, y0, x1, y1);
  }
  return differ;
}

// Mean over pairs of the mean over RGB of |image(p) - image(q)|.
double MeanChange(const Image& image, const std::vector<std::pair<int, int>>& pairs) {
  double sum = 0;
  for (const auto& [p, q] : pairs) {
    const float* a = &image.pixels[static_cast<std::size_t>(p) * 4];
    const float* b = &image.pixels[static_cast<std::size_t>(q) * 4];
    sum += (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) / 3.0;
  }
  return pairs.empty() ? 0.0 : sum / static_cast<double>(pairs.size());
}

}  // namespace

SeamBand FindSeamBand(const std::vector<Image>& origins, const Image& mask, int half_width) {
  SeamBand band;
  band.width = mask.width;
  band.height = mask.height;
  band.mask = Image(mask.width, mask.height);
  for (const Image& o : origins)
    if (o.width != mask.width || o.height != mask.height) return band;
  if (origins.empty()) return band;
  std::vector<char> boundary(static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height), 0);
  auto pair = [&](int x0, int y0, int x1, int y1) {
    if (!IsBoundary(origins, mask, x0, y0, x1, y1)) return;
    const int p = y0 * mask.width + x0, q = y1 * mask.width + x1;
    band.pairs.emplace_back(p, q);
    boundary[static_cast<std::size_t>(p)] = boundary[static_cast<std::size_t>(q)] = 1;
  };
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      if (x + 1 < mask.width) pair(x, y, x + 1, y);
      if (y + 1 < mask.height) pair(x, y, x, y + 1);
    }
  // Both pixels of a pair are boundary pixels, so a square of half-width - 1 around each reaches
  // half_width pixels to either side of the boundary line between them.
  const int r = std::max(half_width - 1, 0);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      if (mask.At(x, y)[0] <= 0.5f) continue;
      bool hit = false;
      for (int v = std::max(y - r, 0); v <= std::min(y + r, mask.height - 1) && !hit; ++v)
        for (int u = std::max(x - r, 0); u <= std::min(x + r, mask.width - 1) && !hit; ++u)
          hit = boundary[static_cast<std::size_t>(v * mask.width + u)] != 0;
      if (!hit) continue;
      std::fill_n(band.mask.At(x, y), 4, 1.0f);
      ++band.pixels;
    }
  return band;
}

std::optional<SeamError> MeasureSeams(const Image& raster, const Image& reference, const SeamBand& band) {
  if (band.pairs.empty() || raster.width != band.width || raster.height != band.height || reference.width != band.width ||
      reference.height != band.height)
    return std::nullopt;
  SeamError e;
  const ReflectionError error = CompareReflection(raster, reference, band.mask);
  e.psnr_db = error.psnr_db;
  e.pixels = error.pixels;
  e.pairs = static_cast<int>(band.pairs.size());
  // Below this the reference is flat across the boundary and a ratio means nothing.
  const double truth = MeanChange(reference, band.pairs);
  if (truth > 1e-6) e.jump = MeanChange(raster, band.pairs) / truth;
  return e;
}

std::optional<PropPath> ParsePropPath(std::string_view text, std::string& error) {
  const std::string quoted = "--prop-path '" + std::string(text) + "'";
  std::vector<std::string> parts;
  std::istringstream in{std::string(text)};
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (!text.empty() && text.back() == ':') parts.emplace_back();
  if (parts.size() != 4) {
    error = quoted + " is not NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS (four parts separated by colons; it has " + std::to_string(parts.size()) + ")";
    return std::nullopt;
  }
  PropPath path;
  path.prop = parts[0];
  if (path.prop.empty()) {
    error = quoted + ": the prop name (before the first colon) is empty";
    return std::nullopt;
  }
  const char* what[2] = {"the start", "the end"};
  for (int i = 0; i < 2; ++i) {
    std::string ignored;
    const std::optional<glm::dvec3> v = ParseCameraOrigin(parts[static_cast<std::size_t>(i) + 1], ignored);
    if (!v) {
      error = quoted + ": " + what[i] + " '" + parts[static_cast<std::size_t>(i) + 1] + "' is not X,Y,Z (three numbers separated by commas)";
      return std::nullopt;
    }
    (i == 0 ? path.from : path.to) = glm::vec3(*v);
  }
  const std::string& steps = parts[3];
  try {
    std::size_t used = 0;
    path.steps = std::stoi(steps, &used);
    if (used != steps.size()) path.steps = 0;
  } catch (const std::exception&) {
    path.steps = 0;
  }
  if (path.steps < 2 || path.steps > 10000) {
    error = quoted + ": STEPS '" + steps + "' is not a whole number of positions 2..10000 (both ends included)";
    return std::nullopt;
  }
  return path;
}

}  // namespace p9
