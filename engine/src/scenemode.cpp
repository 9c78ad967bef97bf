// Scene::ForceMode: every sample corrected with one mode, for comparisons (`render --mode`,
// `tradeoff`), where the sample's data allows it.
#include <cmath>

#include "engine/scene.h"
#include "engine/mapload.h"

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace p9 {
namespace {

bool HasVolume(const VpdData& v) { return !v.volume_name.empty() && glm::all(glm::lessThan(v.aabb_min, v.aabb_max)); }

// Why `mode` cannot be applied to the sample, or empty when it can (and `params` is updated).
std::string Apply(const VpdData& v, ParallaxMode mode, CubemapParallaxParams& params) {
  switch (mode) {
    case ParallaxMode::kNone: break;
    case ParallaxMode::kSphere:
      if (params.sphere_radius <= 0) {
        if (!HasVolume(v)) return "no parallaxradius and no volume to take a radius from";
        params.sphere_radius = static_cast<float>(0.5 * glm::distance(v.aabb_min, v.aabb_max));  // the volume's bounding sphere
      }
      break;
    case ParallaxMode::kAabb:
      if (!HasVolume(v)) return "no parallax volume";
      break;
    case ParallaxMode::kObb:
      if (!HasVolume(v)) return "no parallax volume";
      if (v.obb_rows[0] == glm::dvec4(0.0)) params.obb = BoundsRows(v.aabb_min, v.aabb_max);
      break;
    case ParallaxMode::kConvex:
      if (v.mode == ParallaxMode::kConcave && v.hull_row >= 0) {
        params.geometry_row = v.hull_row;  // the concave volume's convex hull
        params.geometry_count = v.hull_count;
        break;
      }
      [[fallthrough]];
    case ParallaxMode::kConcave:
      if (v.mode != mode || v.geometry_row < 0) return "the compile packed no " + std::string(ParallaxModeName(mode)) + " geometry for it";
      break;
  }
  params.mode = mode;
  return {};
}

// Sets the sample's data; true when it changed. Materials re-snapshot only after a change, so
// rendering frame after frame in one mode costs no snapshot (the renderer forces a mode per frame).
bool Set(const LoadedCubemap& c, const CubemapParallaxParams& params) {
  if (c.cubemap->GetParallaxParams() == params) return false;
  c.cubemap->SetParallaxParams(params);
  return true;
}

}  // namespace

std::vector<std::string> Scene::ForceMode(ParallaxMode mode) {
  std::vector<std::string> kept;
  bool changed = false;
  for (const LoadedCubemap& c : Compiled().cubemaps) {
    CubemapParallaxParams params = ParallaxParamsFromVpd(c.vpd);
    const std::string why = Apply(c.vpd, mode, params);
    if (!why.empty()) {
      kept.push_back(c.vpd.name + ": keeps " + std::string(ParallaxModeName(c.vpd.mode)) + " (" + why + ")");
      params = ParallaxParamsFromVpd(c.vpd);
    }
    changed = Set(c, params) || changed;
  }
  if (changed) CubemapsChanged();
  return kept;
}

void Scene::RestoreModes() {
  bool changed = false;
  for (const LoadedCubemap& c : Compiled().cubemaps) changed = Set(c, ParallaxParamsFromVpd(c.vpd)) || changed;
  if (changed) CubemapsChanged();
}

}  // namespace p9
