// Brushes compiled the vbsp way: a plane per side, and per side a winding clipped by every other
// side (CreateBrushWindings). Bad brushes are reported with their ids and skipped, never fatal.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vmf/vmf.h"
#include "vbsp/winding.h"

namespace p9 {

struct BrushSide {
  int id = 0;
  std::string material;
  Plane plane;
  Winding winding;  // clockwise seen from outside; empty when other sides clip it away
  VmfTextureAxis uaxis, vaxis;  // carried from the map side, for texture coordinates
  bool has_dispinfo = false;
  std::optional<VmfDispInfo> dispinfo{};  // left out (reported) when the winding is not a quad
};

struct BrushOwner {
  int id = 0;
  std::string classname;
  std::string targetname;
};

struct CompiledBrush {
  int solid_id = 0;
  BrushOwner owner;
  std::vector<BrushSide> sides;
};

// Builds one brush. Reported (naming file, entity, solid and side ids) and returned as false:
// a side whose three points are collinear; two sides on the same plane; a brush that its sides do
// not close (a winding reaches the huge base winding) or that has no volume; a vertex outside
// ±16384 (Source's map limit) or not finite. A displacement side whose winding is not a quad
// (vbsp's displacements need exactly 4 corners) is reported and loses its displacement only.
[[nodiscard]] bool BuildBrush(const VmfSolid& solid, const BrushOwner& owner, const std::string& file, Diagnostics& diagnostics,
                              CompiledBrush& out);

// Every solid of the world and of brush entities, in file order; bad ones left out (reported).
std::vector<CompiledBrush> BuildMapBrushes(const VmfMap& map, Diagnostics& diagnostics);

}  // namespace p9
