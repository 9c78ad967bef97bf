// Cubemap samples (env_cubemap) and their parallax volumes (cubemap_obb / parallax_obb brush
// entities), with the correction mode each sample needs: the cheapest mode that is exact for its
// volume ("model only what the scene requires"). Key names: docs/map-keys.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/brush.h"
#include "materialsystem/icubemaptexture.h"  // ParallaxMode

namespace p9 {


// Apply-to flags (the dissertation's "types of entity to apply to").
inline constexpr int kApplyToBrushes = 1;
inline constexpr int kApplyToStaticProps = 2;
inline constexpr int kApplyToDynamicProps = 4;

enum class InfluenceKind { kNone, kSphere, kVolume };

struct ParallaxVolume {
  std::string targetname;
  std::vector<const CompiledBrush*> brushes;  // the volume's solids (pointers into the brush list)
};

struct CubemapSample {
  int entity_id = 0;
  glm::dvec3 origin{0.0};
  int size = 32;                 // face size in texels: 0 -> 32, n -> 2^(n-1) (Source's cubemapsize)
  std::vector<int> sides;        // face ids forced to this sample
  std::string volume_name;       // targetname of the linked volume, empty when none
  bool auto_mode = true;         // mode chosen from the volume's shape, not forced by a key
  ParallaxMode mode = ParallaxMode::kNone;
  double sphere_radius = 0;
  glm::dvec3 aabb_min{0.0}, aabb_max{0.0};
  // World -> unit box [0,1]^3: unit = (dot(rows[i].xyz, p) + rows[i].w). Mapbase's c22..c24.
  std::array<glm::dvec4, 3> obb_rows{};
  // Convex proxy (outward normals): the brush's planes for one brush, else the volume's hull.
  std::vector<Plane> planes;
  std::vector<Winding> triangles;   // concave: every face of every volume brush, triangulated
  int apply_to = kApplyToBrushes | kApplyToStaticProps | kApplyToDynamicProps;
  int priority = 0;
  InfluenceKind influence = InfluenceKind::kNone;
  double influence_radius = 0;
  bool require_inside = false;
};

// The unit-box matrix of a brush whose six sides are three pairs of opposite planes (a box or any
// parallelepiped), independent of side order: the corner where the three "low" planes meet maps to
// 0 and its three neighbouring corners to the unit axes, so row i maps pair i's planes to 0 and 1.
// Pairs may be off parallel by up to ~0.8 degrees (Hammer snaps vertices; real boxes are off by a
// few thousandths), in which case the other four corners land on the unit cube within that error.
// nullopt for other shapes.
[[nodiscard]] std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrix(const CompiledBrush& brush);
// The dissertation's and Mapbase's construction, kept to compare against: the corner and two edges
// from the first side's winding, the third edge from the third side's. It depends on Hammer's side
// order (nullopt when the first and third sides do not meet at the first winding's first vertex),
// and its unit axes may be a permutation or mirror of UnitBoxMatrix's.
[[nodiscard]] std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrixFromWindings(const CompiledBrush& brush);
// True when the brush is a box whose faces are all axis-aligned.
bool IsAxisAlignedBox(const CompiledBrush& brush);

// Every env_cubemap with its volume, mode and keys. Bad keys, unknown volumes and modes that do
// not fit the volume (e.g. obb on a non-box) are reported naming the entity id and the value; the
// sample then falls back to the exact mode for its volume.
std::vector<CubemapSample> CollectCubemapSamples(const VmfMap& map, const std::vector<CompiledBrush>& brushes,
                                                 Diagnostics& diagnostics);

}  // namespace p9
