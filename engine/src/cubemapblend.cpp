#include "engine/cubemapblend.h"

#include <algorithm>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "stdshaders/envmapblend.h"

namespace p9 {
namespace {

bool IsGeometryMode(ParallaxMode mode) { return mode == ParallaxMode::kConvex || mode == ParallaxMode::kConcave; }

bool Eligible(const ICubemapTexture* c, const glm::vec3& lo, const glm::vec3& hi, std::uint32_t geometry) {
  return c != nullptr && c->AppliesTo(geometry) && FitsBlendLoops(c->GetParallaxParams()) && InfluenceMeetsBox(c->GetParallaxParams(), lo, hi);
}

}  // namespace

bool FitsBlendLoops(const CubemapParallaxParams& p) {
  if (p.mode == ParallaxMode::kConvex) return p.geometry_count > 0 && p.geometry_count <= kMaxBlendPlanes;
  if (p.mode == ParallaxMode::kConcave)
    return p.geometry_count > 0 && p.geometry_count <= kMaxBlendTriangles && (ConcaveHullRow(p) < 0 || p.hull_count <= kMaxBlendPlanes);
  return true;
}

bool InfluenceMeetsBox(const CubemapParallaxParams& params, const glm::vec3& lo, const glm::vec3& hi) {
  const BlendInfluence influence = MakeBlendInfluence(params);
  if (influence.everywhere) return true;
  if (influence.shape == InfluenceShape::kSphere) {
    const glm::vec3 centre = 0.5f * (influence.bounds_min + influence.bounds_max);
    const float radius = 0.5f * (influence.bounds_max.x - influence.bounds_min.x);
    const glm::vec3 nearest = glm::clamp(centre, lo, hi);
    return glm::distance(nearest, centre) <= radius;
  }
  return glm::all(glm::lessThanEqual(influence.bounds_min, hi)) && glm::all(glm::lessThanEqual(lo, influence.bounds_max));
}

BlendChoice ChooseBlendSamples(int base, const glm::vec3& lo, const glm::vec3& hi, std::uint32_t geometry,
                               std::span<const ICubemapTexture* const> candidates, int max_samples, bool ps30) {
  BlendChoice choice;
  choice.ps30 = ps30;
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  auto params = [&](int i) -> const CubemapParallaxParams& { return candidates[static_cast<std::size_t>(i)]->GetParallaxParams(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (candidates[static_cast<std::size_t>(a)] == nullptr || candidates[static_cast<std::size_t>(b)] == nullptr)
      return candidates[static_cast<std::size_t>(b)] == nullptr && candidates[static_cast<std::size_t>(a)] != nullptr;
    return BlendsBefore(params(a), params(b));
  });
  std::vector<int> chosen{base};
  std::vector<int> modes{static_cast<int>(params(base).mode)};
  for (int i : order) {
    if (static_cast<int>(chosen.size()) >= max_samples) break;
    if (i == base || !Eligible(candidates[static_cast<std::size_t>(i)], lo, hi, geometry)) continue;
    modes.push_back(static_cast<int>(params(i).mode));
    if (!BlendComboFits(modes, ps30)) {
      modes.pop_back();
      continue;
    }
    chosen.push_back(i);
  }
  for (int i : order)  // rule 4: blending order
    if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) choice.samples.push_back(i);
  for (int i : choice.samples) {
    const CubemapParallaxParams& p = params(i);
    if (p.mode == ParallaxMode::kConvex) choice.planes = std::max(choice.planes, p.geometry_count);
    if (p.mode == ParallaxMode::kConcave) {
      choice.triangles = std::max(choice.triangles, p.geometry_count);
      if (ConcaveHullRow(p) >= 0) choice.planes = std::max(choice.planes, p.hull_count);
    }
  }
  return choice;
}

bool BlendNeedsPs30(int base, const glm::vec3& lo, const glm::vec3& hi, std::uint32_t geometry,
                    std::span<const ICubemapTexture* const> candidates, int max_samples) {
  if (IsGeometryMode(candidates[static_cast<std::size_t>(base)]->GetParallaxMode())) return true;
  return ChooseBlendSamples(base, lo, hi, geometry, candidates, max_samples, false).samples !=
         ChooseBlendSamples(base, lo, hi, geometry, candidates, max_samples, true).samples;
}

}  // namespace p9
