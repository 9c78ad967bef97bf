// Local cubemap selection for models (Source: the nearest env_cubemap to the model's lighting
// origin, R_FindCubemapForPoint / the static prop's and light cache's cubemap), with the
// dissertation's priority rules on top. Pure: no state, no I/O.
//
// Rules, in order (docs/entities.md "Cubemap selection for models"):
//   1. A candidate that does not apply to the geometry (AppliesTo(geometry) is false: its
//      `applyto` key excludes brushes, static props or dynamic props) is out. Null entries are out.
//   2. A require-inside candidate is out when the point is outside its priority volume
//      (MayApplyAt(point) is false).
//   3. If any remaining candidate's priority volume contains the point (IsPointInPriorityVolume),
//      only those compete (the influence volume is an override when inside): the highest
//      GetParallaxParams().priority wins, then the nearest sample origin (GetSampleOrigin), then
//      the lowest index.
//   4. Otherwise the nearest sample origin wins, ties to the lowest index; priority is ignored
//      outside priority volumes.
// Distances are Euclidean, computed in double from the float positions.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "materialsystem/icubemaptexture.h"

namespace p9 {

// The index into `candidates` of the cubemap for a model at `point` (its lighting origin), or -1
// when no candidate may be used. `geometry` is one CUBEMAP_APPLY_* flag: CUBEMAP_APPLY_BRUSHES,
// CUBEMAP_APPLY_STATIC_PROPS or CUBEMAP_APPLY_DYNAMIC_PROPS (PropInstance::CubemapGeometry()).
int SelectCubemap(const glm::vec3& point, std::uint32_t geometry, std::span<const ICubemapTexture* const> candidates);

}  // namespace p9
