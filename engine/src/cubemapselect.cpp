#include "engine/cubemapselect.h"

#include <cstddef>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

struct Rank {
  bool inside = false;  // the point is in the candidate's priority volume
  int priority = 0;     // counts only inside the volume
  double distance = 0;  // point to sample origin
};

// Rules 3 and 4: whether `a` beats `b`. Strict, so equal ranks keep the earlier (lower) index.
bool Beats(const Rank& a, const Rank& b) {
  if (a.inside != b.inside) return a.inside;
  if (a.priority != b.priority) return a.priority > b.priority;
  return a.distance < b.distance;
}

}  // namespace

int SelectCubemap(const glm::vec3& point, std::uint32_t geometry, std::span<const ICubemapTexture* const> candidates) {
  int best = -1;
  Rank best_rank;
  const glm::dvec3 p(point);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const ICubemapTexture* c = candidates[i];
    if (c == nullptr || !c->AppliesTo(geometry) || !c->MayApplyAt(point)) continue;  // rules 1 and 2
    Rank rank;
    rank.inside = c->IsPointInPriorityVolume(point);
    rank.priority = rank.inside ? c->GetParallaxParams().priority : 0;
    rank.distance = glm::distance(p, glm::dvec3(c->GetSampleOrigin()));
    if (best >= 0 && !Beats(rank, best_rank)) continue;
    best = static_cast<int>(i);
    best_rank = rank;
  }
  return best;
}

}  // namespace p9
