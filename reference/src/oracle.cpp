// The oracle: exact hits looked up in each pixel's own cube as the shader samples it (mips,
// trilinear, the quad's level of detail).
#include "reference/oracle.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// Face coordinates of `d` on `face` (not necessarily its major axis): the face table's s, t over
// the face's own axis. False when `d` points away from the face.
bool OnFace(const glm::dvec3& d, int face, double& s, double& t) {
  const int axis = face / 2;
  const double ma = face % 2 == 0 ? d[axis] : -d[axis];
  if (ma <= 1e-12) return false;
  double sc = 0, tc = 0;
  switch (face) {
    case 0: sc = -d.z, tc = -d.y; break;
    case 1: sc = d.z, tc = -d.y; break;
    case 2: sc = d.x, tc = d.z; break;
    case 3: sc = d.x, tc = -d.z; break;
    case 4: sc = d.x, tc = -d.y; break;
    default: sc = -d.x, tc = -d.y; break;
  }
  s = sc / ma, t = tc / ma;
  return true;
}

}  // namespace

CubeMips::CubeMips(const CubeImage& top) {
  levels_.push_back(top);
  while (levels_.back().Size() > 1) levels_.push_back(levels_.back().HalfSize());
}

glm::vec3 CubeMips::Sample(const glm::dvec3& dir, double lod) const {
  const double l = std::clamp(lod, 0.0, static_cast<double>(Levels() - 1));
  const int l0 = static_cast<int>(std::floor(l)), l1 = std::min(l0 + 1, Levels() - 1);
  const float a = static_cast<float>(l - l0);
  const glm::vec3 c0 = levels_[static_cast<std::size_t>(l0)].Sample(dir);
  if (a <= 0.0f || l1 == l0) return c0;
  return c0 * (1.0f - a) + levels_[static_cast<std::size_t>(l1)].Sample(dir) * a;
}

double CubeMips::Lod(const glm::dvec3& dir, const glm::dvec3& dx, const glm::dvec3& dy) const {
  int face = 0;
  double s = 0, t = 0, sx = 0, tx = 0, sy = 0, ty = 0;
  CubeImage::FaceCoords(dir, face, s, t);
  if (!OnFace(dx, face, sx, tx) || !OnFace(dy, face, sy, ty)) return 0.0;
  const double texels = 0.5 * levels_.front().Size();  // face coordinates span 2
  const double rho = texels * std::max(std::hypot(sx - s, tx - t), std::hypot(sy - s, ty - t));
  return rho > 0 ? std::log2(rho) : 0.0;
}

std::vector<std::optional<CubeMips>> ReadCubeMips(Renderer& renderer, const std::filesystem::path& dir, std::string& error) {
  std::vector<std::optional<CubeMips>> cubes;
  for (const LoadedCubemap& c : renderer.GetScene().Compiled().cubemaps) {
    std::string e;
    const std::optional<CubeImage> cube = CubeImage::Read(dir / (c.vpd.name + ".exr"), &e);
    if (!cube && error.empty()) error = e;
    cubes.push_back(cube ? std::optional<CubeMips>(CubeMips(*cube)) : std::nullopt);
  }
  return cubes;
}

OracleView OracleReflection(const ReflectionHits& hits, const Image& sample_origin, const std::vector<glm::vec3>& origins,
                            const std::vector<std::optional<CubeMips>>& cubes) {
  OracleView out;
  const int w = hits.width, h = hits.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out.reflection = Image(w, h);
  out.directions.assign(n, glm::dvec3(0.0));
  out.lods.assign(n, 0.0f);
  std::vector<int> sample(n, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (hits.state[at] == ReflectionHits::kNone) continue;
      const float* o = sample_origin.At(x, y);
      const glm::vec3 own(o[0], o[1], o[2]);
      float best_distance = 0.5f;
      for (std::size_t i = 0; i < origins.size(); ++i)
        if (const float d = glm::length(origins[i] - own); d < best_distance && cubes[i]) sample[at] = static_cast<int>(i), best_distance = d;
      if (sample[at] < 0) {
        ++out.unmatched_origin;
        continue;
      }
      // The exact direction from the sample's origin to the hit (the reflection itself when the
      // ray escapes: an infinitely distant hit).
      glm::dvec3 d = hits.point[at];
      if (hits.state[at] == ReflectionHits::kHit) d -= glm::dvec3(origins[static_cast<std::size_t>(sample[at])]);
      out.directions[at] = glm::length(d) > 1e-9 ? d : glm::dvec3(0, 0, 1);
    }
  // The level of detail of each 2x2 quad (GL's coarse derivatives: the quad's first pixel and its
  // neighbours along x and y), from the pixel's own direction field; a quad missing a neighbour
  // uses the pixel's row or column neighbour, else level 0 (magnification).
  auto direction = [&](int x, int y, int s) -> const glm::dvec3* {
    if (x < 0 || y < 0 || x >= w || y >= h) return nullptr;
    const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
    return sample[at] == s ? &out.directions[at] : nullptr;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const int s = sample[at];
      if (s < 0) continue;
      const int x0 = x & ~1, y0 = y & ~1;
      const glm::dvec3 *a = direction(x0, y0, s), *bx = direction(x0 + 1, y0, s), *by = direction(x0, y0 + 1, s);
      if (a == nullptr || bx == nullptr || by == nullptr) {
        a = &out.directions[at];
        bx = direction(x + 1, y, s) ? direction(x + 1, y, s) : direction(x - 1, y, s);
        by = direction(x, y + 1, s) ? direction(x, y + 1, s) : direction(x, y - 1, s);
      }
      const CubeMips& cube = *cubes[static_cast<std::size_t>(s)];
      const double lod = bx != nullptr && by != nullptr ? cube.Lod(*a, *bx, *by) : 0.0;
      out.lods[at] = static_cast<float>(lod);
      const glm::vec3 c = cube.Sample(out.directions[at], lod);
      float* r = out.reflection.At(x, y);
      r[0] = c.r, r[1] = c.g, r[2] = c.b, r[3] = 1.0f;
    }
  return out;
}

}  // namespace p9
