// Per-instance context: what a per-instance command buffer (CBICMD_*) reads when a model draws.
//
// Source keeps this in MeshInstanceData_t / the light cache entry and reads it when the
// per-instance command buffer plays back. Here it is a value type: the queued API copies it at
// record time, so an instance can never see data assigned to a later instance (the dissertation's
// "every object shows the most recently assigned parallax data" bug).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shaderapi/types.h"

namespace p9 {

// A light as VRAD's direct pass sees it (utils/vrad/lightmap.cpp, GatherSampleStandardLightSSE and
// GatherSampleSkyLightSSE). What it adds at a point p with unit normal n, L the unit vector to the
// light and d its distance (at least 1):
//   point: color * dot(n, L) / (c + l d + q d^2)
//   spot:  the same * a (the cosine to the axis, dot(direction, -L)) * the fringe, 0 outside the
//          outer cone; between the cones the fringe is ((a - outer_cos) / (inner_cos - outer_cos))
//          to the power exponent (exponent 0 or 1: linear), inside the inner cone 1
//   directional (light_environment's sun): color * dot(n, -direction), no falloff
// (docs/stdshaders.md, "Lights"). The pixel shader (stdshaders' common/lighting.inc) and the
// engine's bake (engine/lightmap.h) evaluate this one formula.
enum class LightKind : std::uint8_t { kPoint, kSpot, kDirectional };

struct InstanceLight {
  std::array<float, 3> position{0, 0, 0};  // world space (unused by directional lights)
  std::array<float, 3> color{0, 0, 0};     // linear: the light at falloff 1 facing it (VRAD's intensity / 255)
  LightKind kind = LightKind::kPoint;
  std::array<float, 3> direction{0, 0, -1};    // unit: a spot's axis, the sun's direction of travel
  std::array<float, 3> attenuation{1, 0, 0};   // constant, linear, quadratic
  float inner_cos = 1, outer_cos = 1;          // spot cones' cosines (VRAD's stopdot, stopdot2)
  float exponent = 0;                          // spot fringe exponent
  float range = 0;  // "_distance": lights beyond it are not chosen for an instance (0: any distance)

  friend bool operator==(const InstanceLight&, const InstanceLight&) = default;
};

struct InstanceContext {
  // Source's matrix3x4_t: rows of the model-to-world transform (x' = dot(row0, (p, 1)), ...).
  std::array<float, 12> model_to_world{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  // Cubemap chosen for this instance (Source: the light cache's m_pEnvCubemapTexture).
  ShaderAPITextureHandle_t env_cubemap = INVALID_SHADERAPI_TEXTURE_HANDLE;
  // Ambient cube: +X, -X, +Y, -Y, +Z, -Z colours (Source's LightState_t::m_AmbientCube order).
  std::array<std::array<float, 3>, 6> ambient_cube{};
  std::vector<InstanceLight> lights;
  // The lightmap page world geometry reads (Source: the page IMatRenderContext::BindLightmapPage
  // makes current, which LightmappedGeneric binds with BindStandardTexture(SHADER_SAMPLER1,
  // TEXTURE_LIGHTMAP)); invalid for models, which light per pixel from `lights`.
  ShaderAPITextureHandle_t lightmap = INVALID_SHADERAPI_TEXTURE_HANDLE;
  // Opaque bytes owned by whichever library registered per-instance commands that read them
  // (e.g. stdshaders' parallax data). Copied with the context.
  std::vector<std::byte> extension;

  friend bool operator==(const InstanceContext&, const InstanceContext&) = default;
};

}  // namespace p9
