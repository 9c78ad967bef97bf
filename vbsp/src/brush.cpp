#include "vbsp/brush.h"

#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// A winding vertex beyond this was never clipped by another side: the brush is open.
constexpr double kOpenBrushCoord = kMaxMapCoord * 4.0;

std::string Where(const BrushOwner& owner, int solid_id, int side_id = 0) {
  std::string where = "entity " + std::to_string(owner.id) + " (" + owner.classname +
                      (owner.targetname.empty() ? "" : " '" + owner.targetname + "'") + ") solid " + std::to_string(solid_id);
  if (side_id) where += " side " + std::to_string(side_id);
  return where;
}

std::string Format(const glm::dvec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << '(' << v.x << ' ' << v.y << ' ' << v.z << ')';
  return out.str();
}

bool SamePlane(const Plane& a, const Plane& b) {
  return glm::length(a.normal - b.normal) < 1e-6 && std::fabs(a.dist - b.dist) < kClipEpsilon;
}

bool MakePlanes(const VmfSolid& solid, const BrushOwner& owner, const std::string& file, Diagnostics& diagnostics,
                CompiledBrush& out) {
  for (const VmfSide& side : solid.sides) {
    BrushSide compiled{side.id, side.material, {}, {}, side.uaxis, side.vaxis, side.has_dispinfo, side.dispinfo};
    if (!PlaneFromPoints(side.points[0], side.points[1], side.points[2], compiled.plane)) {
      diagnostics.Error({file, 0, 0}, Where(owner, solid.id, side.id) + ": degenerate plane, the points " + Format(side.points[0]) +
                                          " " + Format(side.points[1]) + " " + Format(side.points[2]) + " are collinear");
      return false;
    }
    for (const BrushSide& earlier : out.sides) {
      if (SamePlane(earlier.plane, compiled.plane)) {
        diagnostics.Error({file, 0, 0}, Where(owner, solid.id, side.id) + ": duplicate plane (same as side " +
                                            std::to_string(earlier.id) + ")");
        return false;
      }
    }
    out.sides.push_back(std::move(compiled));
  }
  return true;
}

// The error for a vertex, or empty when it is fine.
std::string CheckVertex(const glm::dvec3& v) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(v[k])) return "a vertex is not finite";
    if (std::fabs(v[k]) > kOpenBrushCoord) return "open brush: its sides do not enclose a volume";
    if (std::fabs(v[k]) > kMaxMapCoord + kClipEpsilon) return "vertex " + Format(v) + " is outside the map limit ±16384";
  }
  return {};
}

}  // namespace

bool BuildBrush(const VmfSolid& solid, const BrushOwner& owner, const std::string& file, Diagnostics& diagnostics,
                CompiledBrush& out) {
  out = {};
  out.solid_id = solid.id;
  out.owner = owner;
  if (solid.sides.size() < 4) {
    diagnostics.Error({file, 0, 0}, Where(owner, solid.id) + ": open brush: " + std::to_string(solid.sides.size()) +
                                        " sides cannot enclose a volume");
    return false;
  }
  if (!MakePlanes(solid, owner, file, diagnostics, out)) return false;
  std::size_t faces = 0;
  for (std::size_t i = 0; i < out.sides.size(); ++i) {
    Winding w = BaseWindingForPlane(out.sides[i].plane);
    for (std::size_t j = 0; j < out.sides.size() && !w.empty(); ++j)
      if (j != i) w = ClipWinding(w, out.sides[j].plane);
    for (const glm::dvec3& v : w) {
      if (const std::string error = CheckVertex(v); !error.empty()) {
        diagnostics.Error({file, 0, 0}, Where(owner, solid.id, out.sides[i].id) + ": " + error);
        return false;
      }
    }
    if (!w.empty()) ++faces;
    if (out.sides[i].dispinfo && w.size() != 4) {
      diagnostics.Error({file, 0, 0}, Where(owner, solid.id, out.sides[i].id) + ": a displacement needs a 4-sided face, this one has " +
                                          std::to_string(w.size()) + " corners; the displacement is left out");
      out.sides[i].dispinfo.reset();
    }
    out.sides[i].winding = std::move(w);
  }
  if (faces < 4) {
    diagnostics.Error({file, 0, 0}, Where(owner, solid.id) + ": the brush has no volume (" + std::to_string(faces) +
                                        " faces survive clipping)");
    return false;
  }
  return true;
}

std::vector<CompiledBrush> BuildMapBrushes(const VmfMap& map, Diagnostics& diagnostics) {
  std::vector<CompiledBrush> brushes;
  auto add = [&](const VmfEntity& entity) {
    const BrushOwner owner{entity.id, entity.classname, std::string(entity.GetOr("targetname", ""))};
    for (const VmfSolid& solid : entity.solids) {
      CompiledBrush brush;
      if (BuildBrush(solid, owner, map.file, diagnostics, brush)) brushes.push_back(std::move(brush));
    }
  };
  add(map.world);
  for (const VmfEntity& entity : map.entities) add(entity);
  return brushes;
}

}  // namespace p9
