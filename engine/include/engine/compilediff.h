// parallax9's compile of a VMF next to the BSP VBSP made from it (`parallax9 compare`,
// docs/compile.md "parallax9's compile next to VBSP's"): per cubemap sample, the origin, the size,
// the patched materials that bind it and the OBB rows on each side, with a verdict. Pure data, so
// the comparison is tested without the command line.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/vector_int3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/bspmap.h"
#include "vbsp/mapcompile.h"

namespace p9 {

using ObbRows = std::array<glm::dvec4, 3>;

// Mapbase's VBSP writes its rows with "%f" (6 decimals, so up to 5e-7 off) and parallax9 keeps
// them as floats: rows closer than this are the same.
inline constexpr double kObbRowTolerance = 1e-6;

// One side of a sample: parallax9's compile or VBSP's BSP.
struct CompareSide {
  int index = -1;                         // into CompiledMap::samples or BspMap::cubemaps
  glm::dvec3 origin{0.0};                 // parallax9 keeps the VMF's value; VBSP's is integer
  int size = 0;                           // face pixels
  std::string mode;                       // parallax9: its mode; VBSP: "obb" with rows, else "none"
  std::vector<std::string> materials;     // patched materials that bind the sample, sorted
  std::optional<ObbRows> obb_rows;        // parallax9: aabb/obb modes; VBSP: the rows when ReadEnvmapParallaxKeys corrects
  std::string rows_problem;               // VBSP rows that could not be read (the value quoted)
};

struct SampleComparison {
  glm::ivec3 origin{0};                   // the integer origin both name the sample by
  std::optional<CompareSide> ours, theirs;
  // Materials (compared without their "maps/<map>/" prefix, so two map names still match).
  std::vector<std::string> materials_only_ours, materials_only_theirs;
  std::optional<double> row_difference;   // largest |ours - theirs| over the 12 row values
  // The same after reordering and reversing VBSP's rows to fit parallax9's (a reversed row is
  // (-a -b -c 1-d): u -> 1 - u); within kObbRowTolerance, both are one box.
  std::optional<double> reordered_row_difference;
  std::optional<double> box_difference;   // world units between the two boxes' corners
  std::vector<std::string> differences;   // empty: the sample is the same on both sides

  bool Same() const { return differences.empty(); }
};

struct CompileComparison {
  std::string our_map, their_map;            // the VMF's and the BSP's stems
  std::vector<SampleComparison> samples;     // parallax9's order, then the samples only VBSP has
  std::vector<std::string> unbound_theirs;   // VBSP patched materials whose $envmap names no sample
  int same = 0, differ = 0, only_ours = 0, only_theirs = 0;
};

// Matches samples by origin truncated towards zero (VBSP's (int) cast, CubemapName), one to one
// in each side's order, and compares them.
CompileComparison CompareCompiles(const CompiledMap& ours, const BspMap& theirs);

// The largest distance from a corner of one rows' unit box (mapped back to world space) to the
// nearest corner of the other's: 0 for the same box whatever order or direction the rows take.
// nullopt when either set of rows is singular.
[[nodiscard]] std::optional<double> ObbBoxDistance(const ObbRows& a, const ObbRows& b);

}  // namespace p9
