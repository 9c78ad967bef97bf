// VPD files: one KeyValues2 (DMX text) file per cubemap sample, written by the compile step and
// read at map load to fill CCubemapTexture (the dissertation's "extra 'VPD' data files").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "vbsp/cubemaps.h"
#include "tier1/diagnostic.h"

namespace p9 {

// Source's cubemap texture name for a sample origin: "c<x>_<y>_<z>" with the origin truncated to
// integers (buildcubemaps' naming).
std::string CubemapName(const glm::dvec3& origin);

// What a VPD holds: the sample's data without the volume geometry (that goes in the geometry
// texture; `geometry_row` names its row, -1 when the mode needs none).
struct VpdData {
  std::string name;  // CubemapName(origin)
  glm::dvec3 origin{0.0};
  int size = 32;
  ParallaxMode mode = ParallaxMode::kNone;
  bool auto_mode = true;
  std::array<glm::dvec4, 3> obb_rows{};
  glm::dvec3 aabb_min{0.0}, aabb_max{0.0};
  double sphere_radius = 0;
  int geometry_row = -1;
  int apply_to = 7;
  int priority = 0;
  InfluenceKind influence = InfluenceKind::kNone;
  double influence_radius = 0;
  double blend_distance = kDefaultBlendDistance;
  bool require_inside = false;
  std::string volume_name;
  // Concave samples: the row of the volume's convex hull planes, so the sample can also be
  // corrected in convex mode (for comparisons); -1 when none was packed.
  int hull_row = -1;
  // Planes or triangles in geometry_row, and planes in hull_row (0 when there is no row).
  int geometry_count = 0;
  int hull_count = 0;

  bool operator==(const VpdData&) const = default;
};

VpdData MakeVpd(const CubemapSample& sample, int geometry_row = -1);

// The file's text (KeyValues2, element type DmeCubemapParallaxData; docs/compile.md).
std::string VpdText(const VpdData& data);
// `data` with every value rounded as the file stores it (floats), so that what the compiler keeps
// in memory equals what map load reads back.
VpdData RoundedAsStored(VpdData data);
// Writes atomically (tier1's WriteFileAtomically). Returns an empty string or the error.
[[nodiscard]] std::string WriteVpd(const std::filesystem::path& path, const VpdData& data);
// Reads a VPD; malformed files and missing or mistyped attributes are reported naming the file.
[[nodiscard]] std::optional<VpdData> ReadVpd(const std::filesystem::path& path, Diagnostics& diagnostics);

}  // namespace p9
