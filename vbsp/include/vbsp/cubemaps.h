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

#include "vbsp/brush.h"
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
  // How far inside its influence boundary the sample fades in when blended (--blend K >= 2).
  double blend_distance = kDefaultBlendDistance;
  bool require_inside = false;
};

// How far (world units) a brush's vertices may be from the right-angled box that stands in for it
// in aabb and obb mode: the walls the reflection is corrected against are off by at most this.
// The compile does not snap vertices; a brush vertex is where three side planes meet, and Hammer
// writes each side's three points with "%g" (six significant digits: two decimals from 1000 to
// 9999 units, so up to 0.005 off per coordinate). Over 20 000 random rotated boxes 16 to 4096
// units across, so rounded or with every side point jittered by up to 0.005 per coordinate, the
// largest distance to the fitted box was 0.0134; vbsp's ON_EPSILON (0.01, kClipEpsilon) would
// have sent 1-3% of them to convex. Past 10 000 units "%g" keeps one decimal (0.05 off) and such
// rotated boxes may be convex: exact, only costlier. Walls off parallel, in a 1000 x 1000 x 256
// room whose wall turns about one end: 0.8 degrees (far end 14 units in) and 0.05 degrees
// (0.87 units) were obb with the old 1e-4-of-cos test, the reflection off by those 14 and 0.87
// units; now convex (the best box is 5.5 and 0.34 units off). Such a wall is a box again below
// 0.0029 degrees (0.05 units at the far end).
inline constexpr double kBoxTolerance = 0.02;

// The right-angled box fitted to a brush whose six sides are three pairs of opposite faces (each
// pair within ~0.8 degrees of parallel), independent of side order: its axes are the right-angled
// frame nearest to the pairs' directions, each face's level the middle of its vertices. The rows
// map world to the unit box [0,1]^3 (unit_i = dot(rows[i].xyz, p) + rows[i].w) and are orthogonal.
// `vertex_distance` is the largest distance from a brush vertex to the box corner it belongs to.
// nullopt when the sides do not pair up or the box would be under 2 kBoxTolerance thick.
struct BoxFit {
  std::array<glm::dvec4, 3> rows{};
  double vertex_distance = 0;
};
[[nodiscard]] std::optional<BoxFit> FitBox(const CompiledBrush& brush);
// The rows of FitBox when the brush is that box within kBoxTolerance, else nullopt: sheared
// boxes (parallelepipeds) and boxes with a wall off parallel are convex brushes, not boxes. The
// OBB shader maps its clamp back with the transpose of the rows (right angles only) and corrects
// against the box's walls, so it is exact only for a brush that is that box.
[[nodiscard]] std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrix(const CompiledBrush& brush);
// The dissertation's and Mapbase's construction, kept to compare against: the corner and two edges
// from the first side's winding, the third edge from the third side's. It depends on Hammer's side
// order (nullopt when the first and third sides do not meet at the first winding's first vertex),
// and its unit axes may be a permutation or mirror of UnitBoxMatrix's.
[[nodiscard]] std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrixFromWindings(const CompiledBrush& brush);
// True when the brush is a box (UnitBoxMatrix) whose faces are all axis-aligned.
[[nodiscard]] bool IsAxisAlignedBox(const CompiledBrush& brush);

// Every env_cubemap with its volume, mode and keys. Bad keys, unknown volumes and modes that do
// not fit the volume (e.g. obb on a non-box) are reported naming the entity id and the value; the
// sample then falls back to the exact mode for its volume.
std::vector<CubemapSample> CollectCubemapSamples(const VmfMap& map, const std::vector<CompiledBrush>& brushes,
                                                 Diagnostics& diagnostics);

}  // namespace p9
