// Which cubemap samples a blended draw uses (--blend K >= 2; docs/blending.md, "Which samples a
// draw gets"). Pure: no state, no I/O. The per-pixel weights are the shaders'; this picks the
// slots and their order.
//
// Rules, in order:
//   1. The draw's own sample (`base`: the patched material's for a brush, SelectCubemap's for a
//      prop; the K = 1 choice) is always a slot, and takes the weight no influence covers.
//   2. Other candidates must apply to the geometry (AppliesTo), have an influence that meets the
//      draw's world bounds [lo, hi], and fit the blend loop bounds (kMaxBlendPlanes,
//      kMaxBlendTriangles).
//   3. They are taken in blending order (BlendsBefore: priority, then the smaller influence, then
//      the lower index) while the set still has a combo under the profile (BlendComboFits) and
//      fewer than `max_samples` slots.
//   4. The slots are returned in blending order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "materialsystem/icubemaptexture.h"

namespace p9 {

struct BlendChoice {
  std::vector<int> samples;  // indices into the candidates, in blending order
  bool ps30 = false;         // the profile the set was chosen for
  int planes = 1;            // the loop bounds its convex/concave slots need
  int triangles = 1;
};

// Whether a sample can be a blended slot at all (rule 2's loop bounds).
bool FitsBlendLoops(const CubemapParallaxParams& params);

// Whether the sample's influence meets the box [lo, hi] (inclusive; conservative for a turned box:
// its world bounds).
bool InfluenceMeetsBox(const CubemapParallaxParams& params, const glm::vec3& lo, const glm::vec3& hi);

// The slots for a draw whose K = 1 sample is `base` (an index into `candidates`, >= 0).
BlendChoice ChooseBlendSamples(int base, const glm::vec3& lo, const glm::vec3& hi, std::uint32_t geometry,
                               std::span<const ICubemapTexture* const> candidates, int max_samples, bool ps30);

// Whether a draw needs ps_3_0: its base is convex or concave, or ps_3_0 would give it more slots
// than ps_2_b (the cheapest profile that fits, as for single samples).
bool BlendNeedsPs30(int base, const glm::vec3& lo, const glm::vec3& hi, std::uint32_t geometry,
                    std::span<const ICubemapTexture* const> candidates, int max_samples);

}  // namespace p9
