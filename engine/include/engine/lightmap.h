// The world's lightmap: the map's lights as VRAD's direct pass bakes them (every light per luxel,
// Source's falloff, spot cones, the sun and sky ambient, each shadowed by the world's triangles;
// no bounces), once per map into one RGBA16F page, so the pixel shader reads it with one bilinear
// fetch (Source: VRAD bakes lightmaps, the engine binds the page and LightmappedGeneric samples it
// at SHADER_SAMPLER1). The light formula is the one the pixel shader evaluates for models
// (LightContribution; docs/stdshaders.md, "Lighting").
//
// Each face gets a chart: a grid of luxels in its plane, one luxel of margin around its bounds. A
// face is the triangles given one `face` number when they share a plane and a vertex normal; any
// other triangle (a displacement's, a smoothed one's) gets a chart of its own. A luxel holds the
// lighting at the position and (normalised) normal the rasterizer would interpolate there,
// extrapolated past the edges, so bilinear filtering anywhere inside reads only the face's own
// chart and, where nothing shadows it, reproduces the per-pixel result to second order in the
// luxel size (docs/performance.md, "What changed").
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "shaderapi/instancecontext.h"

namespace p9 {

struct LightmapTriangle {
  std::array<glm::vec3, 3> position{};  // world space
  std::array<glm::vec3, 3> normal{};    // per vertex, as the mesh carries them
  int face = -1;                         // triangles of one face share a number; -1: a chart of its own
};

struct LightmapOptions {
  float luxel_size = 2.0f;               // world units per luxel, before the budget coarsens it
  std::size_t max_luxels = 1u << 22;     // the page's budget (4 Mi luxels: 32 MiB as RGBA16F)
  int max_dimension = 8192;              // widest page side (llvmpipe allows 16384)
};

struct Lightmap {
  int width = 0, height = 0;
  float luxel_size = 0;                       // what the budget allowed
  std::vector<float> texels;                  // RGBA, row-major, row 0 at v = 0
  std::vector<std::array<glm::vec2, 3>> uvs;  // per triangle, per vertex, in 0..1 of the page; a face's
                                              // vertices at one position get one uv
};

// What one light adds at `position` with unit normal `normal`, unshadowed: InstanceLight's formula
// (shaderapi/instancecontext.h, VRAD's direct pass), in double. The pixel shader evaluates the
// same in float (stdshaders/shaders/common/lighting.inc, p9LightContribution).
glm::dvec3 LightContribution(const InstanceLight& light, const glm::dvec3& position, const glm::dvec3& normal);

// The lighting the pixel shader computes at `position` with unit normal `normal` from an
// instance's lights (the first kMaxInstanceLights) and ambient cube: lighting.inc's p9DiffuseLight,
// in double, without shadows. A map without light entities has a white ambient cube and no lights,
// so this is 1.
glm::dvec3 DiffuseLighting(const InstanceContext& lighting, const glm::dvec3& position, const glm::dvec3& normal);

// What the bake lights with: every light of the map, and an ambient colour. With `sky_ambient` the
// ambient is VRAD's sky ambient (emit_skyambient): weighted at each luxel by the cosine-weighted
// share of its hemisphere from which a ray escapes the world (kSkyAmbientRays directions); without,
// it lights every luxel as it is (a map without light entities: 1, fullbright).
struct BakeLighting {
  std::vector<InstanceLight> lights;
  std::array<float, 3> ambient{0, 0, 0};
  bool sky_ambient = true;
};

// Shadow rays start this far off the surface along its normal (world units), so a face does not
// shadow itself; a margin luxel (past its face's edge) starts from its face, and a start inside
// solid (a face running on under another brush) is pulled back towards the face's centre.
inline constexpr double kShadowBias = 0.25;
// How far a sun or sky ray goes before it reaches the sky: Source's MAX_TRACE_LENGTH
// (public/worldsize.h: sqrt(3) * COORD_EXTENT, 32768 units).
inline constexpr double kSkyDistance = 1.732050807569 * 32768.0;
// Directions the sky ambient is sampled in, over the whole sphere (those below a luxel's horizon
// are skipped), and every how many luxels of a chart (in each direction) it is traced, bilinear
// between: VRAD traces NUMVERTEXNORMALS (162) directions at every luxel, which would make the bake
// about 50 times slower (docs/performance.md, "Lightmaps").
inline constexpr int kSkyAmbientRays = 64;
inline constexpr int kSkyAmbientStep = 4;

// Bakes `triangles` lit by `lighting`: each luxel gets every light (shadowed by the triangles
// themselves, traced with Embree: one rtcOccluded1 per luxel and light that reaches it) and the
// ambient. Direct light only: no bounces (docs/stdshaders.md, "Lights"). Fails (with the reason)
// only when even the coarsest luxels the budget allows do not fit one page; degenerate triangles
// get a one-luxel chart.
struct LightmapResult {
  std::optional<Lightmap> lightmap;
  std::string error;
};
[[nodiscard]] LightmapResult BakeLightmap(const std::vector<LightmapTriangle>& triangles, const BakeLighting& lighting,
                                          const LightmapOptions& options = {});

// The charting and packing alone, for any way of filling luxels. A chart is `width` x `height`
// luxels; PackCharts places them on one page (shelves, tallest first) and returns each one's
// corner, or the page size it would need when it does not fit `max_dimension`.
struct ChartSize {
  int width = 1, height = 1;
};
struct PackedCharts {
  int width = 0, height = 0;             // the page
  std::vector<std::array<int, 2>> corner;  // per chart, in luxels
  bool fits = false;
};
PackedCharts PackCharts(const std::vector<ChartSize>& charts, int max_dimension);

}  // namespace p9
