#include "vbsp/cubemaps.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "vbsp/convexhull.h"

namespace p9 {
namespace {

bool IsVolumeClass(std::string_view classname) {
  return EqualsIgnoreCase(classname, "parallax_obb") || EqualsIgnoreCase(classname, "cubemap_obb");
}

struct Reporter {
  const std::string& file;
  Diagnostics& diagnostics;
  int entity_id;
  void Error(const std::string& message) const {
    diagnostics.Error({file, 0, 0}, "env_cubemap entity " + std::to_string(entity_id) + ": " + message);
  }
  void Warning(const std::string& message) const {
    diagnostics.Warning({file, 0, 0}, "env_cubemap entity " + std::to_string(entity_id) + ": " + message);
  }
};

// Reads key `name` as a number; reports and returns `fallback` when it is not one.
double NumberKey(const VmfEntity& e, std::string_view name, double fallback, const Reporter& r) {
  const auto text = e.Get(name);
  if (!text || text->empty()) return fallback;
  if (const auto v = ParseFiniteNumber(*text)) return *v;
  r.Error("key \"" + std::string(name) + "\" " + QuoteForMessage(*text) + " is not a number");
  return fallback;
}

std::optional<glm::dvec3> Origin(const VmfEntity& e, const Reporter& r) {
  const auto text = e.Get("origin");
  if (!text) {
    r.Error("has no \"origin\"");
    return std::nullopt;
  }
  std::istringstream in{std::string(*text)};
  std::string x, y, z, extra;
  in >> x >> y >> z;
  const auto vx = ParseFiniteNumber(x), vy = ParseFiniteNumber(y), vz = ParseFiniteNumber(z);
  if (!vx || !vy || !vz || (in >> extra)) {
    r.Error("\"origin\" " + QuoteForMessage(*text) + " is not three numbers");
    return std::nullopt;
  }
  if (std::max({std::fabs(*vx), std::fabs(*vy), std::fabs(*vz)}) > kMaxMapCoord) {
    r.Error("\"origin\" " + QuoteForMessage(*text) + " is outside the map limit of +-" + std::to_string(static_cast<int>(kMaxMapCoord)));
    return std::nullopt;
  }
  return glm::dvec3(*vx, *vy, *vz);
}

// Source: cubemapsize 0 = default (32), n = 2^(n-1).
int CubemapSize(const VmfEntity& e, const Reporter& r) {
  const double n = NumberKey(e, "cubemapsize", 0, r);
  if (n != std::floor(n) || n < 0 || n > 13) {
    r.Error("\"cubemapsize\" " + QuoteForMessage(e.GetOr("cubemapsize", "")) + " is outside 0..13");
    return 32;
  }
  return n == 0 ? 32 : 1 << (static_cast<int>(n) - 1);
}

std::vector<int> Sides(const VmfEntity& e, const Reporter& r) {
  std::vector<int> out;
  std::istringstream in{std::string(e.GetOr("sides", ""))};
  std::string token;
  while (in >> token) {
    const auto v = ParseFiniteNumber(token);
    if (v && *v == std::floor(*v) && *v > 0 && *v < 2147483647.0) out.push_back(static_cast<int>(*v));
    else r.Error("\"sides\" entry " + QuoteForMessage(token) + " is not a face id");
  }
  return out;
}

// Faces marked tools/toolsskip are internal (shared between the volume's brushes) and are culled,
// as the dissertation marks them for its concave volumes.
bool IsSkipFace(std::string_view material) {
  std::string m(material);
  std::replace(m.begin(), m.end(), '\\', '/');
  return EqualsIgnoreCase(m, "tools/toolsskip");
}

std::vector<Winding> Triangles(const std::vector<const CompiledBrush*>& brushes) {
  std::vector<Winding> out;
  for (const CompiledBrush* brush : brushes)
    for (const BrushSide& side : brush->sides) {
      if (IsSkipFace(side.material)) continue;
      for (std::size_t i = 2; i < side.winding.size(); ++i) out.push_back({side.winding[0], side.winding[i - 1], side.winding[i]});
    }
  return out;
}

// The convex proxy of a several-brush volume: the hull of every brush vertex. Empty when qhull
// finds no 3-d hull (the brushes are flat), which the brush builder already rejects.
std::vector<Plane> HullPlanes(const std::vector<const CompiledBrush*>& brushes) {
  std::vector<glm::dvec3> points;
  for (const CompiledBrush* brush : brushes)
    for (const BrushSide& side : brush->sides) points.insert(points.end(), side.winding.begin(), side.winding.end());
  return ConvexHullPlanes(points).planes;
}

// The exact mode for a volume: one axis-aligned box -> aabb, one box -> obb, one other convex
// brush -> convex, several brushes -> concave.
ParallaxMode ExactMode(const std::vector<const CompiledBrush*>& brushes) {
  if (brushes.empty()) return ParallaxMode::kNone;
  if (brushes.size() > 1) return ParallaxMode::kConcave;
  if (IsAxisAlignedBox(*brushes[0])) return ParallaxMode::kAabb;
  if (UnitBoxMatrix(*brushes[0])) return ParallaxMode::kObb;
  return ParallaxMode::kConvex;
}

// Whether a forced `mode` can be computed for the volume (a bigger proxy is allowed: an obb
// volume may be corrected as convex or concave, never the other way round).
bool Fits(ParallaxMode mode, const std::vector<const CompiledBrush*>& brushes) {
  switch (mode) {
    case ParallaxMode::kNone:
    case ParallaxMode::kSphere: return true;
    case ParallaxMode::kAabb:
    case ParallaxMode::kObb: return brushes.size() == 1 && UnitBoxMatrix(*brushes[0]).has_value();
    case ParallaxMode::kConvex: return !brushes.empty();  // several brushes: their convex hull
    case ParallaxMode::kConcave: return !brushes.empty();
  }
  return false;
}

void FillVolumeData(CubemapSample& s, const std::vector<const CompiledBrush*>& brushes) {
  if (brushes.empty()) return;
  s.aabb_min = glm::dvec3(1e300);
  s.aabb_max = glm::dvec3(-1e300);
  for (const CompiledBrush* b : brushes)
    for (const BrushSide& side : b->sides)
      for (const auto& v : side.winding) {
        s.aabb_min = glm::min(s.aabb_min, v);
        s.aabb_max = glm::max(s.aabb_max, v);
      }
  if (brushes.size() == 1) {
    if (auto rows = UnitBoxMatrix(*brushes[0])) s.obb_rows = *rows;
    for (const BrushSide& side : brushes[0]->sides) s.planes.push_back(side.plane);
  } else {
    s.planes = HullPlanes(brushes);
  }
  s.triangles = Triangles(brushes);
}

void ReadPriorityKeys(CubemapSample& s, const VmfEntity& e, const Reporter& r) {
  const double apply = NumberKey(e, "applyto", s.apply_to, r);
  if (apply != std::floor(apply) || apply < 0 || apply > 7) r.Error("\"applyto\" " + QuoteForMessage(e.GetOr("applyto", "")) + " is outside 0..7");
  else s.apply_to = static_cast<int>(apply);
  s.priority = static_cast<int>(std::clamp(NumberKey(e, "priority", 0, r), -1e6, 1e6));
  s.sphere_radius = NumberKey(e, "parallaxradius", 0, r);
  s.require_inside = NumberKey(e, "requireinside", 0, r) != 0;
  s.influence_radius = NumberKey(e, "influenceradius", 0, r);
  s.blend_distance = NumberKey(e, "blenddistance", kDefaultBlendDistance, r);
  if (!(s.blend_distance > 0)) {
    r.Error("\"blenddistance\" " + QuoteForMessage(e.GetOr("blenddistance", "")) + " is not a positive distance; using " +
            std::to_string(static_cast<int>(kDefaultBlendDistance)));
    s.blend_distance = kDefaultBlendDistance;
  }
  const std::string_view influence = e.GetOr("influence", "none");
  if (EqualsIgnoreCase(influence, "none")) s.influence = InfluenceKind::kNone;
  else if (EqualsIgnoreCase(influence, "sphere")) s.influence = InfluenceKind::kSphere;
  else if (EqualsIgnoreCase(influence, "volume")) s.influence = InfluenceKind::kVolume;
  else r.Error("\"influence\" " + QuoteForMessage(influence) + " is not none, sphere or volume");
}

std::vector<const CompiledBrush*> VolumeBrushes(const std::vector<CompiledBrush>& brushes, std::string_view name) {
  std::vector<const CompiledBrush*> out;
  for (const CompiledBrush& b : brushes)
    if (IsVolumeClass(b.owner.classname) && EqualsIgnoreCase(b.owner.targetname, name)) out.push_back(&b);
  return out;
}

void ChooseMode(CubemapSample& s, const VmfEntity& e, const std::vector<const CompiledBrush*>& volume, const Reporter& r) {
  const ParallaxMode exact = s.sphere_radius > 0 && volume.empty() ? ParallaxMode::kSphere : ExactMode(volume);
  s.mode = exact;
  const std::string_view requested = e.GetOr("parallaxmode", "auto");
  if (EqualsIgnoreCase(requested, "auto")) return;
  const auto forced = ParseParallaxMode(requested);
  if (!forced) {
    r.Error("\"parallaxmode\" " + QuoteForMessage(requested) + " is not auto, none, sphere, aabb, obb, convex or concave");
    return;
  }
  if (*forced == ParallaxMode::kSphere && s.sphere_radius <= 0) {
    r.Error("\"parallaxmode\" \"sphere\" needs a positive \"parallaxradius\"");
    return;
  }
  if (!Fits(*forced, volume)) {
    r.Error("\"parallaxmode\" " + QuoteForMessage(requested) + " does not fit the volume '" + s.volume_name + "'; using " +
            std::string(ParallaxModeName(exact)));
    return;
  }
  s.mode = *forced;
  s.auto_mode = false;
}

}  // namespace

namespace {

// Only pairs each face with its opposite one; whether the pairs make a box is decided in world
// units (kBoxTolerance), since an angle says nothing about how far a wall moves: 0.8 degrees is
// 14 units at the end of a 1000-unit wall. 1e-4 of cos(angle) is about 0.8 degrees, loose enough
// for any box whose points Hammer rounded; a pair further off parallel than that is off its box by
// more than kBoxTolerance once the brush is 4 units across.
constexpr double kPairTolerance = 1e-4;

// Rows of the affine map taking `corner` to 0 and corner + edges[i] to the unit axis i.
std::optional<std::array<glm::dvec4, 3>> RowsFromCorner(const glm::dvec3& corner, const std::array<glm::dvec3, 3>& edges) {
  const glm::dmat3 basis(edges[0], edges[1], edges[2]);  // columns
  if (std::fabs(glm::determinant(basis)) < 1e-9) return std::nullopt;
  const glm::dmat3 inverse = glm::inverse(basis);
  std::array<glm::dvec4, 3> rows{};
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 r(inverse[0][i], inverse[1][i], inverse[2][i]);  // row i of the inverse
    rows[static_cast<std::size_t>(i)] = glm::dvec4(r, -glm::dot(r, corner)) + 0.0;  // + 0.0: no "-0" in files
  }
  return rows;
}

// The orthogonal matrix nearest to `m` (the polar factor; Newton's iteration Q <- (Q + Q^-T) / 2,
// quadratic from the start for the near-orthogonal axes of a box). It treats the three axes alike,
// so the box does not depend on which pair comes first; an orthogonal `m` is returned as it is.
std::optional<glm::dmat3> NearestOrthogonal(glm::dmat3 m) {
  for (int iteration = 0; iteration < 64; ++iteration) {
    if (!(std::fabs(glm::determinant(m)) > 1e-12)) return std::nullopt;
    const glm::dmat3 next = 0.5 * (m + glm::transpose(glm::inverse(m)));
    double change = 0;
    for (int c = 0; c < 3; ++c) change = std::max(change, glm::length(next[c] - m[c]));
    m = next;
    if (change < 1e-15) return m;
  }
  return m;
}

}  // namespace

std::optional<BoxFit> FitBox(const CompiledBrush& brush) {
  if (brush.sides.size() != 6) return std::nullopt;
  for (const BrushSide& side : brush.sides)
    if (side.winding.empty()) return std::nullopt;
  // Three pairs of opposite faces; in each, `lo` is the face whose normal points down its main axis.
  std::array<const BrushSide*, 3> lo{}, hi{};
  std::vector<bool> used(6, false);
  int found = 0;
  for (std::size_t i = 0; i < 6 && found < 3; ++i) {
    if (used[i]) continue;
    for (std::size_t j = i + 1; j < 6; ++j) {
      const BrushSide* a = &brush.sides[i];
      const BrushSide* b = &brush.sides[j];
      if (used[j] || glm::dot(a->plane.normal, b->plane.normal) > -1.0 + kPairTolerance) continue;
      const glm::dvec3 n = a->plane.normal, m = glm::abs(n);
      const double main = m.x >= m.y && m.x >= m.z ? n.x : (m.y >= m.z ? n.y : n.z);
      if (main > 0) std::swap(a, b);
      lo[static_cast<std::size_t>(found)] = a;
      hi[static_cast<std::size_t>(found++)] = b;
      used[i] = used[j] = true;
      break;
    }
  }
  if (found != 3) return std::nullopt;
  // Order the pairs by the axis their normals are most along, so an axis-aligned box maps x to x.
  std::array<std::size_t, 3> order{0, 1, 2};
  auto axis = [&](std::size_t k) {
    const glm::dvec3 a = glm::abs(lo[k]->plane.normal);
    return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  };
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return axis(p) < axis(q); });
  // The box's axes: each pair's mean direction (from its low face to its high face), then the
  // nearest right-angled frame to the three, so that the rows are orthogonal and the shader's
  // transpose is their inverse.
  glm::dmat3 directions;
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::dvec3 d = hi[order[i]]->plane.normal - lo[order[i]]->plane.normal;
    directions[static_cast<glm::length_t>(i)] = d / glm::length(d);
  }
  const auto frame = NearestOrthogonal(directions);
  if (!frame) return std::nullopt;
  // Each face's level along its axis: the middle of its vertices' range, which halves the largest
  // distance to them.
  std::array<double, 3> low{}, high{};
  auto level = [&](const BrushSide& side, const glm::dvec3& q) {
    double a = 1e300, b = -1e300;
    for (const glm::dvec3& v : side.winding) {
      a = std::min(a, glm::dot(q, v));
      b = std::max(b, glm::dot(q, v));
    }
    return 0.5 * (a + b);
  };
  BoxFit fit;
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::dvec3 q = (*frame)[static_cast<glm::length_t>(i)];
    low[i] = level(*lo[order[i]], q);
    high[i] = level(*hi[order[i]], q);
    const double size = high[i] - low[i];
    if (!(size > 2 * kBoxTolerance)) return std::nullopt;  // flat, or its faces cross
    fit.rows[i] = glm::dvec4(q / size, -low[i] / size) + 0.0;  // + 0.0: no "-0" in files
  }
  // Every vertex against the box corner it belongs to. A vertex's face gives its level along that
  // face's axis; along the other two it belongs to the nearer level (the box is thicker than twice
  // the tolerance, so a vertex within it has no other choice).
  for (std::size_t i = 0; i < 3; ++i)
    for (const BrushSide* side : {lo[order[i]], hi[order[i]]})
      for (const glm::dvec3& v : side->winding) {
        glm::dvec3 offset;
        for (std::size_t k = 0; k < 3; ++k) {
          const double s = glm::dot((*frame)[static_cast<glm::length_t>(k)], v);
          const bool on_high = k == i ? side == hi[order[i]] : std::fabs(s - high[k]) < std::fabs(s - low[k]);
          offset[static_cast<glm::length_t>(k)] = s - (on_high ? high[k] : low[k]);
        }
        fit.vertex_distance = std::max(fit.vertex_distance, glm::length(offset));
      }
  return fit;
}

std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrix(const CompiledBrush& brush) {
  const auto fit = FitBox(brush);
  if (!fit || fit->vertex_distance > kBoxTolerance) return std::nullopt;
  return fit->rows;
}

std::optional<std::array<glm::dvec4, 3>> UnitBoxMatrixFromWindings(const CompiledBrush& brush) {
  if (brush.sides.size() != 6) return std::nullopt;
  const Winding& first = brush.sides[0].winding;
  const Winding& third = brush.sides[2].winding;
  if (first.size() != 4 || third.size() != 4) return std::nullopt;
  const glm::dvec3 corner = first[0];
  // The third face must meet the first at the corner; its other neighbour of the corner is the
  // third edge. With Hammer's side order (top, bottom, -x, ...) it does; otherwise this fails.
  for (std::size_t k = 0; k < 4; ++k) {
    if (glm::distance(third[k], corner) > 1e-6) continue;
    for (const glm::dvec3& candidate : {third[(k + 1) % 4], third[(k + 3) % 4]}) {
      const bool on_first = glm::distance(candidate, first[1]) < 1e-6 || glm::distance(candidate, first[3]) < 1e-6;
      if (!on_first) return RowsFromCorner(corner, {first[1] - corner, first[3] - corner, candidate - corner});
    }
  }
  return std::nullopt;
}

bool IsAxisAlignedBox(const CompiledBrush& brush) {
  if (!UnitBoxMatrix(brush)) return false;
  for (const BrushSide& side : brush.sides) {
    const glm::dvec3 a = glm::abs(side.plane.normal);
    if (std::fabs(std::max({a.x, a.y, a.z}) - 1.0) > 1e-12) return false;
  }
  return true;
}

namespace {

bool VolumeEntityExists(const VmfMap& map, std::string_view name) {
  for (const VmfEntity& e : map.entities)
    if (IsVolumeClass(e.classname) && EqualsIgnoreCase(e.GetOr("targetname", ""), name)) return true;
  return false;
}

// Inside (or on) at least one of the brushes, with vbsp's epsilon.
bool InsideAny(const std::vector<const CompiledBrush*>& brushes, const glm::dvec3& p) {
  for (const CompiledBrush* b : brushes) {
    bool inside = true;
    for (const BrushSide& side : b->sides) inside = inside && glm::dot(side.plane.normal, p) <= side.plane.dist + kClipEpsilon;
    if (inside) return true;
  }
  return false;
}

std::string FormatPoint(const glm::dvec3& p) {
  std::ostringstream out;
  out << p.x << " " << p.y << " " << p.z;
  return out.str();
}

}  // namespace

std::vector<CubemapSample> CollectCubemapSamples(const VmfMap& map, const std::vector<CompiledBrush>& brushes,
                                                 Diagnostics& diagnostics) {
  std::vector<CubemapSample> samples;
  for (const VmfEntity& e : map.entities) {
    if (!EqualsIgnoreCase(e.classname, "env_cubemap")) continue;
    const Reporter r{map.file, diagnostics, e.id};
    const auto origin = Origin(e, r);
    if (!origin) continue;
    CubemapSample s;
    s.entity_id = e.id;
    s.origin = *origin;
    s.size = CubemapSize(e, r);
    s.sides = Sides(e, r);
    ReadPriorityKeys(s, e, r);
    // Mapbase links with "parallaxobb", the dissertation with "target"; the first one set wins.
    const std::string_view link = !e.GetOr("parallaxobb", "").empty() ? e.GetOr("parallaxobb", "") : e.GetOr("target", "");
    s.volume_name = std::string(link);
    const auto volume = link.empty() ? std::vector<const CompiledBrush*>{} : VolumeBrushes(brushes, link);
    if (!link.empty() && volume.empty())
      r.Error(VolumeEntityExists(map, link) ? "parallax volume " + QuoteForMessage(link) + " has no valid brush (see the errors for its solids)"
                                            : "parallax volume " + QuoteForMessage(link) + " not found (no parallax_obb or cubemap_obb with that targetname)");
    if (!volume.empty() && !InsideAny(volume, s.origin))
      r.Warning("origin (" + FormatPoint(s.origin) + ") is outside its parallax volume " + QuoteForMessage(link) +
                "; reflections are corrected as if seen from the nearest point inside");
    FillVolumeData(s, volume);
    ChooseMode(s, e, volume, r);
    samples.push_back(std::move(s));
  }
  if (samples.size() > 2048)
    diagnostics.Error({map.file, 0, 0}, std::to_string(samples.size()) + " cubemap samples; Source allows at most 2048");
  return samples;
}

}  // namespace p9
