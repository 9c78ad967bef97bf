// The lights the standard shaders and the lightmap bake use, from light, light_spot and
// light_environment entities, read as VRAD's HDR pass reads them (docs/map-keys.md, "Lights").
#pragma once

#include <array>
#include <vector>

#include "vmf/vmf.h"
#include "shaderapi/instancecontext.h"

namespace p9 {

struct SceneLights {
  std::vector<InstanceLight> lights;  // point lights, spots and the sun
  std::array<std::array<float, 3>, 6> ambient{};  // per-pixel draws: light_environment's ambient on every face
  std::array<float, 3> sky_ambient{};  // the bake: the same, weighted by sky visibility
  bool any = false;  // no light entities: fullbright (ambient 1, no lights)
};

// light / light_spot: "_lightHDR" when valid, else "_light" ("r g b brightness", the colour from
// gamma 2.2 to linear, as LightForString), times "_lightscaleHDR"; falloff from
// "_fifty_percent_distance"/"_zero_percent_distance" when set, else the "_constant_attn",
// "_linear_attn", "_quadratic_attn" triple (the colour scaled to be right at 100 units);
// light_spot's cones "_inner_cone", "_cone", "_exponent" and axis from "angles"/"pitch"/"angle"
// (SetupLightNormalFromProps); light_environment: the sun from its direction and "_ambient"
// (or "_ambientHDR", times "_AmbientScaleHDR"; missing: half the sun). Bad values are reported,
// not fatal.
SceneLights CollectLights(const VmfMap& map, Diagnostics& diagnostics);

// The `max` lights that reach `point` strongest (colour by falloff and spot cone there; the sun
// always first); lights whose "_distance" does not reach it are left out, as Source's engine culls
// world lights by their radius for models.
std::vector<InstanceLight> StrongestLights(const std::vector<InstanceLight>& lights, const glm::dvec3& point, std::size_t max);

}  // namespace p9
