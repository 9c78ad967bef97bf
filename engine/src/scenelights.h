// The lights the standard shaders use, from light and light_environment entities.
#pragma once

#include <array>
#include <vector>

#include "vmf/vmf.h"
#include "shaderapi/instancecontext.h"

namespace p9 {

struct SceneLights {
  std::vector<InstanceLight> lights;  // point lights and the sun (as a far point light)
  std::array<std::array<float, 3>, 6> ambient{};
  bool any = false;  // no light entities: fullbright (ambient 1, no lights)
};

// light: "_light" "r g b brightness" (0-255 colour, brightness 200 = 1) with a falloff to 0 at
// "_distance" (default 1024); light_environment: "_light" from the direction its "angles" (and
// "pitch") point, "_ambient" the ambient cube's every face. Bad values are reported, not fatal.
SceneLights CollectLights(const VmfMap& map, Diagnostics& diagnostics);

// The `max` lights that reach `point` strongest (colour over squared distance; the sun always).
std::vector<InstanceLight> StrongestLights(const std::vector<InstanceLight>& lights, const glm::dvec3& point, std::size_t max);

}  // namespace p9
