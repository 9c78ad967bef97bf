// The stability cases: volumes, input grids, the device run and the comparison with the reference.
#include "stability/stability.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "mathlib/parallax.h"
#include "shaderapi/fullscreenquad.h"
#include "shaderapi/ishaderapi.h"
#include "shadercompile/glsl.h"
#include "shadercompile/shaderloader.h"
#include "stdshaders/envmapparallax.h"
#include "shader.h"
#include "texturepack/fetch.h"
#include "texturepack/pack.h"

namespace p9::stability {
namespace {

using glm::dvec3;
using glm::dvec4;

enum Mode : int {
  kNone = 0,
  kSphere = 1,
  kAabb = 2,
  kObb = 3,
  kConvex = 4,
  kConcave = 5,
  kConvexAbsolute = 6,
  kConvexEdge = 7,
  kConvexPrototype = 8,
};
constexpr int kModeCount = 9;
const char* const kFunctionNames[kModeCount] = {"p9ParallaxNone",   "p9ParallaxSphere",        "p9ParallaxAabb",
                                                "p9ParallaxObbPrepared", "p9ParallaxConvex",        "p9ParallaxConcave",
                                                "contrast: convex, absolute plane distances",
                                                "contrast: convex, texel-edge addressing (i / width)",
                                                "contrast: the dissertation's convex prototype"};

// The shape every volume is built from: a box of half extents `half` in a frame rotated by `rot`
// around `center`. Sphere: radius = half.x. Concave: an L-shaped room inside the box.
enum class Shape { kSphere, kBox, kConvex, kL };

struct Input {
  glm::vec3 p{0.0f}, r{0.0f}, o{0.0f};
  int row = 0;
  bool compare = true;
};

struct Case {
  std::string name, description;
  int mode = kAabb;
  bool contrast = false;
  std::string contrast_of;
  bool exact_reference = false;
  double max_bound = 0.0, p99_bound = 0.0, p999_bound = 0.0;
  std::string spec_statistic = "max";
  double spec_bound = 0.0;
  // The case's geometry for its spec bound (SpecBound): the largest |q| compared (the volume's
  // farthest corner from the sample origin plus the fade distance), the smallest distance from the
  // sample origin to a face the ray can leave through, and the geometry's storage precision.
  double range = 0.0, distance = 0.0;
  bool half_geometry = false;
  // Volume as the device reads it.
  glm::vec3 box_lo{0.0f}, box_hi{0.0f};
  std::array<glm::vec4, 3> rows{};
  float radius = 0.0f;
  float fade_distance = 8.0f;
  GeometryTexture geometry;
  // Per-row reference geometry (relative to each row's origin, double): stored or exact values.
  std::vector<std::vector<RelativePlane>> planes;
  std::vector<std::vector<RelativeEdge>> edges;  // of `planes`
  std::vector<std::vector<RelativeTriangle>> triangles;
  // Concave: the hull's planes and edges, and its row in `geometry` (-1: none).
  std::vector<std::vector<RelativePlane>> hull_planes;
  std::vector<std::vector<RelativeEdge>> hull_edges;
  int hull_row = -1;
  std::vector<Input> inputs;
};

// ---- volumes ----

glm::dmat3 Rotation(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll),
               sr = std::sin(roll);
  const glm::dmat3 z(cy, sy, 0, -sy, cy, 0, 0, 0, 1), y(cp, 0, -sp, 0, 1, 0, sp, 0, cp), x(1, 0, 0, 0, cr, sr, 0, -sr, cr);
  return z * y * x;
}

struct Volume {
  Shape shape = Shape::kBox;
  dvec3 center{0.0}, half{200.0, 100.0, 64.0};
  glm::dmat3 rot{1.0};
  dvec3 origin{0.0};  // float-exact
  // World planes (n, d), dot(n, p) = d on the plane, normals out (box and convex shapes).
  std::vector<dvec4> WorldPlanes() const {
    std::vector<dvec4> planes;
    for (int i = 0; i < 3; ++i) {
      const dvec3 axis = rot[i];
      const double c = glm::dot(axis, center);
      planes.emplace_back(axis, c + half[i]);
      planes.emplace_back(-axis, -c + half[i]);
    }
    if (shape == Shape::kConvex) {
      // A bevel cutting the (+,+,+) corner, and one cutting the (-,+,-) edge region.
      const dvec3 n1 = glm::normalize(rot * dvec3(1, 1, 1));
      const double k1 = 0.8 * glm::dot(glm::normalize(dvec3(1, 1, 1)), half);
      planes.emplace_back(n1, glm::dot(n1, center) + k1);
      const dvec3 n2 = glm::normalize(rot * dvec3(-half.y, half.x, 0));
      const double k2 = 0.85 * glm::dot(glm::normalize(dvec3(-half.y, half.x, 0)), dvec3(-half.x, half.y, 0));
      planes.emplace_back(n2, glm::dot(n2, center) + k2);
    }
    return planes;
  }
  dvec3 World(dvec3 local) const { return center + rot * local; }
  // The L room's convex hull: the box, cut by the plane through the notch's two outer corners
  // (x / half.x + y / half.y <= 1 in the volume's frame).
  std::vector<dvec4> WorldHullPlanes() const {
    Volume box = *this;
    box.shape = Shape::kBox;
    std::vector<dvec4> planes = box.WorldPlanes();
    const dvec3 n = glm::normalize(rot * dvec3(1.0 / half.x, 1.0 / half.y, 0.0));
    planes.emplace_back(n, glm::dot(n, World(dvec3(half.x, 0.0, 0.0))));
    return planes;
  }
  // L-shaped room: the box minus its (+x, +y) quarter; 20 triangles, world space.
  std::vector<std::array<dvec3, 3>> WorldTriangles() const {
    const dvec3 h = half;
    const double xs[3] = {-h.x, 0.0, h.x}, ys[3] = {-h.y, 0.0, h.y};
    auto v = [&](double x, double y, double z) { return World(dvec3(x, y, z)); };
    std::vector<std::array<dvec3, 3>> t;
    auto quad = [&](dvec3 a, dvec3 b, dvec3 c, dvec3 d) {
      t.push_back({a, b, c});
      t.push_back({a, c, d});
    };
    for (double z : {-h.z, h.z}) {
      quad(v(xs[0], ys[0], z), v(xs[2], ys[0], z), v(xs[2], ys[1], z), v(xs[0], ys[1], z));
      quad(v(xs[0], ys[1], z), v(xs[1], ys[1], z), v(xs[1], ys[2], z), v(xs[0], ys[2], z));
    }
    const double outline[6][2] = {{xs[0], ys[0]}, {xs[2], ys[0]}, {xs[2], ys[1]}, {xs[1], ys[1]}, {xs[1], ys[2]}, {xs[0], ys[2]}};
    for (int i = 0; i < 6; ++i) {
      const auto& a = outline[i];
      const auto& b = outline[(i + 1) % 6];
      quad(v(a[0], a[1], -h.z), v(b[0], b[1], -h.z), v(b[0], b[1], h.z), v(a[0], a[1], h.z));
    }
    return t;
  }
};

glm::vec3 F(dvec3 v) { return glm::vec3(v); }
dvec3 FloatExact(dvec3 v) { return dvec3(glm::vec3(v)); }

Volume MakeVolume(Shape shape, dvec3 center, dvec3 half, bool rotated) {
  Volume v;
  v.shape = shape;
  v.center = center;
  v.half = half;
  if (rotated) v.rot = Rotation(0.52, 0.31, 0.17);
  v.origin = FloatExact(v.World(dvec3(0.15 * half.x, -0.2 * half.y, 0.1 * half.z)));
  if (shape == Shape::kL) v.origin = FloatExact(v.World(dvec3(-0.5 * half.x, -0.4 * half.y, 0.1 * half.z)));
  return v;
}

// ---- inputs ----

enum class Grid {
  kParallel,  // inside points, reflections parallel to faces/planes (components exactly 0 in the volume's frame)
  kSurface,   // points exactly on faces, edges and corners; random reflections
  kOutside,   // points outside, from just outside to 10^4 units away
  kMixed,     // all of the above and random inside points
  kExtreme,   // coordinates and reflection components from a set of extreme values
};

struct Generator {
  const Volume& v;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> unit{0.0, 1.0}, sym{-1.0, 1.0};
  std::uniform_int_distribution<int> axis_distribution{0, 2};
  int Axis() { return axis_distribution(rng); }
  // Every draw is its own statement: the order of function arguments and operands is unspecified
  // in C++ (GCC takes them right to left, clang left to right), so `dvec3(sym(rng), sym(rng), ...)`
  // gave each compiler other inputs. The draws keep the order GCC took, so the figures in
  // docs/accuracy.md and the bounds below hold for the inputs they were measured on.
  dvec3 Sym3() {
    const double z = sym(rng), y = sym(rng), x = sym(rng);
    return {x, y, z};
  }

  dvec3 RandomDir() {
    dvec3 d;
    do d = Sym3();
    while (glm::dot(d, d) < 1e-6 || glm::dot(d, d) > 1.0);
    return glm::normalize(d);
  }
  dvec3 Inside() { return Sym3() * v.half; }
  double Sign() { return unit(rng) < 0.5 ? -1.0 : 1.0; }

  // Local-frame ray parallel to at least one face: 1 or 2 components zero, or tiny.
  dvec3 ParallelRay(const dvec3& local_point) {
    dvec3 r = RandomDir();
    const int kind = static_cast<int>(unit(rng) * 6.0);
    const int a = Axis();
    const int b = (a + 1 + static_cast<int>(unit(rng) * 2.0)) % 3;
    if (v.shape == Shape::kSphere) {
      // Tangent to the sphere through the point's radius (perpendicular to q).
      const dvec3 q = local_point;
      if (glm::dot(q, q) > 0.0) r = r - q * (glm::dot(r, q) / glm::dot(q, q));
      if (glm::dot(r, r) < 1e-12) r = dvec3(0, 0, 1);
      return r;
    }
    switch (kind) {
      case 0: r[a] = 0.0; break;
      case 1: r[a] = 0.0, r[b] = 0.0; break;
      case 2: r[a] = Sign() * 1e-30; break;
      case 3: r[a] = Sign() * 1e-9, r[b] = Sign() * 1e-7; break;
      case 4:
        if (v.shape == Shape::kConvex) {  // along the bevel plane
          const dvec3 n = glm::normalize(dvec3(1, 1, 1));
          r = r - n * glm::dot(r, n);
        } else {
          r[a] = 0.0;
        }
        break;
      default: r = dvec3(0.0), r[a] = Sign(); break;
    }
    return r;
  }

  dvec3 InsideSphere() {
    const double t = unit(rng);
    return RandomDir() * v.half.x * t;
  }

  dvec3 SurfaceLocal() {
    if (v.shape == Shape::kSphere) return RandomDir() * v.half.x;
    dvec3 p = Inside();
    const int snaps = 1 + static_cast<int>(unit(rng) * 3.0);  // face, edge, corner
    const int first = Axis();
    for (int k = 0; k < snaps; ++k) {
      const int c = (first + k) % 3;
      p[c] = Sign() * v.half[c];
    }
    if (v.shape == Shape::kL && p.x > 0.0 && p.y > 0.0) {  // onto the inner walls of the L
      if (unit(rng) < 0.5) p.x = 0.0;
      else p.y = 0.0;
    }
    return p;
  }

  dvec3 OutsideLocal() {
    // Half within the fade distance (0.001 .. ~8 units out: the fade and the clamp are visible),
    // half 1 .. 10^4 units out (black, but the arithmetic must stay finite).
    const double scale = unit(rng) < 0.5 ? std::pow(10.0, -3.0 + 3.9 * unit(rng)) : std::pow(10.0, 4.0 * unit(rng));
    if (v.shape == Shape::kSphere) {
      const double t = unit(rng);
      return RandomDir() * (v.half.x + scale * t + 1e-3);
    }
    dvec3 p = Inside();
    const int c = Axis();
    const double sign = Sign();
    p[c] = sign * (v.half[c] + scale * (0.001 + unit(rng)));
    if (unit(rng) < 0.3) {
      const double second_sign = Sign();
      p[(c + 1) % 3] = second_sign * (v.half[(c + 1) % 3] + scale * unit(rng));
    }
    return p;
  }

  Input Make(dvec3 local, dvec3 local_ray) {
    Input in;
    in.p = F(v.World(local));
    in.r = F(v.rot * local_ray);  // exact zeros stay exact in an unrotated frame
    in.o = F(v.origin);
    return in;
  }

  Input Next(Grid grid, std::size_t i) {
    Grid g = grid;
    if (grid == Grid::kMixed) {
      const int k = static_cast<int>(i % 4);
      if (k == 3) {
        const dvec3 p = v.shape == Shape::kSphere ? InsideSphere() : Inside();
        return Make(p, RandomDir());
      }
      // Parallel rays have their own cases: they are ill-conditioned on non-axis planes (docs/accuracy.md).
      g = k == 1 ? Grid::kSurface : k == 2 ? Grid::kOutside : Grid::kMixed;
      if (g == Grid::kMixed) {
        const dvec3 r = RandomDir();
        return Make(Inside(), r);
      }
    }
    switch (g) {
      case Grid::kParallel: {
        const dvec3 p = v.shape == Shape::kSphere ? (i % 2 ? SurfaceLocal() : InsideSphere())
                                                  : (i % 3 == 0 ? SurfaceLocal() : Inside());
        return Make(p, ParallelRay(p));
      }
      case Grid::kSurface: {
        const dvec3 r = RandomDir();
        return Make(SurfaceLocal(), r);
      }
      case Grid::kOutside: {
        const dvec3 r = RandomDir();
        return Make(OutsideLocal(), r);
      }
      default: break;
    }
    // Extreme values: world coordinates and reflection components from fixed sets.
    static const float coords[] = {0.0f,     16384.0f, -16384.0f, 32768.0f, -32768.0f, 1.0e5f, -1.0e6f,
                                   1.0e-30f, -1.0e-30f, 1.0e-38f, 0.5f,     -0.25f,    65504.0f};
    static const float dirs[] = {0.0f, 1.0f, -1.0f, 1.0e-30f, -1.0e-30f, 1.0e-7f, 1.0e-9f, 1.0e6f, -1.0e6f, 0.5f, 1.0e-38f, 3.0e17f};
    std::uniform_int_distribution<std::size_t> pc(0, std::size(coords) - 1), pd(0, std::size(dirs) - 1);
    Input in;
    const dvec3 local = i % 2 ? Inside() : SurfaceLocal();
    in.p = F(v.World(local));
    for (int c = 0; c < 3; ++c)
      if (unit(rng) < 0.6) in.p[c] = coords[pc(rng)];
    const float rz = dirs[pd(rng)], ry = dirs[pd(rng)], rx = dirs[pd(rng)];
    in.r = glm::vec3(rx, ry, rz);
    in.o = F(v.origin);
    const double len = glm::length(dvec3(in.r));
    in.compare = len >= 1e-6 && len <= 1e18;
    return in;
  }
};

std::uint64_t Seed(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

void Fill(Case& c, const Volume& v, Grid grid, int count) {
  // Only the first two members: `{}` for the distributions would replace their ranges with the
  // defaults ([0, 1) and [0, INT_MAX]), which an assert build caught as an axis index of millions.
  Generator g{v, std::mt19937_64(Seed(c.name))};
  c.inputs.reserve(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) c.inputs.push_back(g.Next(grid, i));
}

// ---- geometry rows ----

std::vector<RelativePlane> StoredPlanes(const GeometryTexture& t, int row) {
  std::vector<RelativePlane> planes;
  for (int i = 0; i < FetchGeometryHeader(t, row).count; ++i) planes.push_back(dvec4(FetchGeometryPlane(t, row, i)));
  return planes;
}

std::vector<RelativeEdge> StoredEdges(const GeometryTexture& t, int row) {
  std::vector<RelativeEdge> edges;
  for (int e = 0; e < FetchGeometryHeader(t, row).edges; ++e) {
    const auto ends = FetchGeometryEdge(t, row, e);
    edges.push_back({dvec3(ends[0]), dvec3(ends[1])});
  }
  return edges;
}

GeometryTexture Pack(const std::vector<GeometryRowInput>& rows, GeometryPrecision precision, int min_width = 1) {
  GeometryPackOptions options;
  options.precision = precision;
  options.min_width = min_width;
  auto packed = PackGeometry(rows, options);
  if (!packed.ok()) throw std::runtime_error("stability: cannot pack geometry: " + packed.errors.front());
  return std::move(*packed.texture);
}

// One row of ABSOLUTE planes (n, d) with dot(n, p) = d in world space, each value rounded once to
// `precision`: what a packer that did not re-base on the sample origin would store.
GeometryTexture PackAbsolute(const std::vector<dvec4>& world_planes, GeometryPrecision precision) {
  GeometryTexture t;
  t.width = 1 + static_cast<int>(world_planes.size());
  t.rows = 1;
  t.precision = precision;
  t.texels.assign(static_cast<std::size_t>(t.width) * 4, 0.0f);
  float* header = t.Texel(0, 0);
  header[0] = static_cast<float>(world_planes.size());
  header[1] = static_cast<float>(P9_GEOMETRY_MODE_CONVEX);
  for (std::size_t i = 0; i < world_planes.size(); ++i) {
    const dvec3 n(world_planes[i]);
    const double len = glm::length(n);
    float* texel = t.Texel(0, 1 + static_cast<int>(i));
    for (int k = 0; k < 3; ++k) texel[k] = RoundToPrecision(n[k] / len, precision);
    texel[3] = RoundToPrecision(world_planes[i].w / len, precision);
  }
  return t;
}

GeometryRowInput ConvexRow(const Volume& v) {
  GeometryRowInput row;
  row.origin = v.origin;
  row.kind = GeometryKind::kConvexPlanes;
  row.planes = v.WorldPlanes();
  return row;
}

// The geometry of a case's spec bound (SpecBound, docs/accuracy.md "Spec bounds"): R, the largest
// coordinate magnitude relative to the sample origin that the arithmetic meets (the volume's
// farthest corner plus the fade distance: points farther out are faded out and not compared), and
// D, the smallest distance from the sample origin to a face a ray can leave through. A position
// error e at the hit turns into an angle of at most e / |hit| <= e / D. Unrotated volumes (aabb,
// concave, an unrotated box) round per axis: the error on axis a is at most u R_a, and
// the hit on a face of axis a is at least D_a away, so rho = max_a R_a / D_a (R_a without the fade
// distance: clamping onto an axis plane is exact); rotated planes and bevels mix
// the components (dot(n, q)), so rho = R / D. Returned as (range, distance) with range / distance
// = rho (per axis: the worst axis's R_a and D_a).
std::pair<double, double> RangeAndDistance(const Volume& v, double fade_distance) {
  if (v.shape == Shape::kSphere) return {v.half.x, v.half.x};  // |q| <= radius after the clamp; |hit| = radius
  std::vector<std::pair<dvec3, double>> faces;  // (unit normal, distance from the sample origin)
  if (v.shape == Shape::kL) {
    for (const auto& t : v.WorldTriangles()) {
      const dvec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
      faces.emplace_back(n, std::abs(glm::dot(n, t[0] - v.origin)));
    }
  } else {
    for (const dvec4& plane : v.WorldPlanes()) faces.emplace_back(dvec3(plane), plane.w - glm::dot(dvec3(plane), v.origin));
  }
  dvec3 extent(0.0);  // per axis, the largest |corner - origin|
  double range = 0.0;
  for (int k = 0; k < 8; ++k) {
    const dvec3 corner(k & 1 ? v.half.x : -v.half.x, k & 2 ? v.half.y : -v.half.y, k & 4 ? v.half.z : -v.half.z);
    const dvec3 q = v.World(corner) - v.origin;
    extent = glm::max(extent, glm::abs(q));
    range = std::max(range, glm::length(q));
  }
  const bool axis_aligned = v.rot == glm::dmat3(1.0) && v.shape != Shape::kConvex;  // bevels are not axis planes
  if (!axis_aligned) {
    double distance = std::numeric_limits<double>::infinity();
    for (const auto& f : faces) distance = std::min(distance, f.second);
    return {range + fade_distance, distance};
  }
  std::pair<double, double> worst{0.0, 1.0};
  for (int a = 0; a < 3; ++a) {
    double distance = std::numeric_limits<double>::infinity();
    for (const auto& f : faces)
      if (std::abs(f.first[a]) > 0.5) distance = std::min(distance, f.second);
    const double r = extent[a];  // the per-axis clamp is exact (min/max, or an axis plane's projection): no fade term
    if (r / distance > worst.first / worst.second) worst = {r, distance};
  }
  return worst;
}

// Sets the case's volume data (as the device reads it) and the reference geometry.
void SetVolume(Case& c, const Volume& v, GeometryPrecision precision = GeometryPrecision::kRGBA32F) {
  std::tie(c.range, c.distance) = RangeAndDistance(v, c.fade_distance);
  c.half_geometry = precision == GeometryPrecision::kRGBA16F;
  const dvec3 lo = v.center - v.half, hi = v.center + v.half;
  c.box_lo = F(lo);
  c.box_hi = F(hi);
  c.radius = static_cast<float>(v.half.x);
  // World -> unit-box rows of the (rotated) box: u_i = dot(axis_i, p - corner) / (2 half_i).
  const dvec3 corner = v.World(-v.half);
  for (int i = 0; i < 3; ++i) {
    const dvec3 a = v.rot[i] / (2.0 * v.half[i]);
    c.rows[static_cast<std::size_t>(i)] = glm::vec4(dvec4(a, -glm::dot(a, corner)));
  }
  if (c.mode == kConcave) {
    GeometryRowInput row;
    row.origin = v.origin;
    row.kind = GeometryKind::kConcaveTriangles;
    row.triangles = v.WorldTriangles();
    GeometryRowInput hull;
    hull.origin = v.origin;
    hull.kind = GeometryKind::kConvexPlanes;
    hull.planes = v.WorldHullPlanes();
    c.geometry = Pack({row, hull}, precision);
    c.hull_row = 1;
    c.hull_planes = {c.exact_reference ? RelativePlanes(hull) : StoredPlanes(c.geometry, 1)};
    c.hull_edges = {c.exact_reference ? RelativeEdges(hull) : StoredEdges(c.geometry, 1)};
    std::vector<RelativeTriangle> tris;
    for (int i = 0; i < FetchGeometryHeader(c.geometry, 0).count; ++i) {
      const auto t = FetchGeometryTriangle(c.geometry, 0, i);
      tris.push_back({dvec3(t[0]), dvec3(t[1]), dvec3(t[2])});
    }
    c.triangles = {tris};
  } else if (c.mode >= kConvex) {
    const GeometryRowInput row = ConvexRow(v);
    if (c.mode == kConvexAbsolute) c.geometry = PackAbsolute(row.planes, precision);
    else c.geometry = Pack({row}, precision);
    const bool exact = c.exact_reference || c.mode == kConvexAbsolute;
    c.planes = {exact ? RelativePlanes(row) : StoredPlanes(c.geometry, 0)};
    c.edges = {exact ? RelativeEdges(row) : StoredEdges(c.geometry, 0)};
  } else {
    c.geometry = Pack({GeometryRowInput{}}, GeometryPrecision::kRGBA32F);  // unused, bound for completeness
  }
}

// ---- the reference ----

ParallaxResult Reference(const Case& c, const Input& in) {
  const dvec3 p(in.p), r(in.r), o(in.o);
  const std::size_t row = static_cast<std::size_t>(in.row);
  switch (c.mode) {
    case kNone: return CorrectNone(r);
    case kSphere: return CorrectSphere(p, r, o, c.radius, c.fade_distance);
    case kAabb: return CorrectAabb(p, r, o, dvec3(c.box_lo), dvec3(c.box_hi), c.fade_distance);
    case kObb:
      return CorrectObb(p, r, o, {dvec4(c.rows[0]), dvec4(c.rows[1]), dvec4(c.rows[2])}, c.fade_distance);
    case kConcave: return CorrectConcave(p, r, o, c.triangles[row], c.hull_planes[row], c.hull_edges[row], c.fade_distance);
    default: return CorrectConvex(p, r, o, c.planes[row], c.edges[row], c.fade_distance);  // the right answer for every convex variant
  }
}

// ---- the cases ----

struct CaseMaker {
  std::string name;
  std::function<Case(int count)> make;
};

const char* ModeName(int mode) {
  static const char* const names[] = {"none", "sphere", "aabb", "obb", "convex", "concave"};
  return names[mode];
}

Shape ShapeOf(int mode) {
  return mode == kSphere ? Shape::kSphere : mode == kConcave ? Shape::kL : mode >= kConvex ? Shape::kConvex : Shape::kBox;
}

std::string Fmt(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

// Documented bounds (docs/accuracy.md): {max, p99} per shipped case family, radians.
struct Bound {
  double max, p99, p999 = 0.0;
};

// No regression bound on the max: the case's grid holds inputs where the true answer jumps (a ray
// along a face from a point on it, along a concave triangle's edge, a point on a half-precision
// plane's wrong side), so its max measures those inputs; p99.9 is asserted instead.
constexpr double kMaxNotAsserted = 3.141592653589793;

// Regression bounds (docs/accuracy.md) of the shipped cases, radians, {max, p99, p99.9}: about
// twice the figure measured over the full 16384-input grids on llvmpipe (GCC build), rounded up to
// 1-2-5; tests/stability runs the same grids. kMaxNotAsserted: the max is dominated by inputs where
// the true answer jumps (rays along a face from a point on it, along a concave triangle's edge, a
// point on the wrong side of a half-precision plane), so the p99.9 is the asserted statistic
// (docs/accuracy.md, "What the numbers mean"). The a-priori bound each case must also meet is
// SpecBound's, computed from the case's parameters.
Bound ShippedBound(const std::string& name) {
  static const std::vector<std::pair<std::string, Bound>> bounds = {
      {"sphere_parallel_rays", {1e-03, 5e-06, 2e-05}},
      {"sphere_faces_edges_corners", {5e-04, 2e-06, 2e-05}},
      {"sphere_outside", {2e-04, 2e-06, 2e-05}},
      {"aabb_parallel_rays", {5e-06, 5e-07, 1e-06}},
      {"aabb_faces_edges_corners", {2e-06, 5e-07, 1e-06}},
      {"aabb_outside", {5e-06, 5e-07, 1e-06}},
      {"obb_parallel_rays", {kMaxNotAsserted, 5e-07, 2e-06}},
      {"obb_faces_edges_corners", {1e-02, 2e-06, 2e-05}},
      {"obb_outside", {1e-05, 1e-06, 2e-06}},
      {"convex_parallel_rays", {kMaxNotAsserted, 5e-07, 5e-06}},
      {"convex_faces_edges_corners", {2e-04, 1e-06, 1e-05}},
      {"convex_outside", {5e-05, 2e-06, 1e-05}},
      {"concave_parallel_rays", {5e-06, 5e-07, 1e-06}},
      {"concave_faces_edges_corners", {5e-06, 5e-07, 1e-06}},
      {"concave_outside", {2e-05, 5e-07, 1e-06}},
      {"sphere_at_16384", {5e-05, 1e-06, 1e-05}},
      {"sphere_at_32768", {1e-04, 1e-06, 5e-06}},
      {"sphere_at_100000", {5e-04, 1e-06, 1e-05}},
      {"aabb_at_16384", {1e-06, 2e-07, 5e-07}},
      {"aabb_at_32768", {5e-07, 2e-07, 5e-07}},
      {"aabb_at_100000", {1e-06, 2e-07, 5e-07}},
      {"obb_at_16384", {5e-05, 1e-06, 5e-06}},
      {"obb_at_32768", {5e-05, 1e-06, 5e-06}},
      {"obb_at_100000", {2e-03, 1e-06, 1e-05}},
      {"convex_at_16384", {2e-04, 1e-06, 1e-05}},
      {"convex_at_32768", {5e-03, 1e-06, 1e-05}},  // max: clang's grid has a grazing exit just past an edge (1.4e-3)
      {"convex_at_100000", {1e-04, 2e-06, 1e-05}},
      {"concave_at_16384", {1e-06, 5e-07, 5e-07}},
      {"concave_at_32768", {1e-06, 5e-07, 5e-07}},
      {"concave_at_100000", {1e-06, 5e-07, 5e-07}},
      {"none_extreme", {1e-10, 1e-10, 1e-10}},
      {"sphere_extreme", {2e-04, 5e-07, 1e-05}},
      {"aabb_extreme", {5e-07, 2e-07, 5e-07}},
      {"obb_extreme", {5e-05, 5e-07, 2e-05}},
      {"convex_extreme", {1e-04, 5e-07, 1e-04}},
      {"concave_extreme", {kMaxNotAsserted, 2e-07, 5e-07}},
      {"sphere_under_1_unit", {5e-04, 5e-06, 5e-05}},
      {"sphere_over_10000", {2e-06, 5e-07, 1e-06}},
      {"aabb_under_1_unit", {5e-07, 2e-07, 5e-07}},
      {"aabb_over_10000", {2e-05, 5e-07, 2e-06}},
      {"obb_under_1_unit", {5e-03, 2e-06, 1e-05}},
      {"obb_over_10000", {5e-04, 1e-06, 5e-06}},
      {"convex_under_1_unit", {5e-04, 2e-06, 2e-05}},
      {"convex_over_10000", {2e-03, 1e-06, 5e-06}},
      {"concave_under_1_unit", {1e-02, 5e-07, 2e-06}},
      {"concave_over_10000", {2e-06, 5e-07, 1e-06}},
      {"aabb_flat", {2e-07, 1e-07, 2e-07}},
      {"aabb_needle", {2e-08, 5e-11, 5e-10}},
      {"obb_flat", {2e-04, 2e-06, 2e-05}},
      {"convex_flat", {1e-04, 2e-06, 2e-05}},
      {"convex_rgba32f_relative_at_origin", {5e-04, 1e-06, 1e-05}},
      {"convex_rgba16f_relative_at_origin", {kMaxNotAsserted, 5e-03, 2e-02}},
      {"convex_rgba32f_relative_at_16384", {5e-04, 1e-06, 5e-06}},
      {"convex_rgba16f_relative_at_16384", {kMaxNotAsserted, 5e-03, 2e-02}},
      {"convex_rgba32f_relative_at_32768", {2e-04, 1e-06, 1e-05}},
      {"convex_rgba16f_relative_at_32768", {kMaxNotAsserted, 5e-03, 2e-02}},
      {"convex_rgba32f_relative_size_100", {5e-05, 1e-06, 5e-06}},
      {"convex_rgba16f_relative_size_100", {kMaxNotAsserted, 5e-03, 2e-02}},
      {"convex_rgba32f_relative_size_10000", {1e-04, 1e-06, 5e-06}},
      {"convex_rgba16f_relative_size_10000", {kMaxNotAsserted, 5e-03, 5e-02}},
      {"convex_2048_rows_texel_centres", {2e-04, 1e-06, 5e-06}},
  };
  for (const auto& [n, b] : bounds)
    if (n == name) return b;
  return {0.0, 0.0};
}

// Contrast cases that must be worse: a lower bound on their p99 (0: shown for comparison only).
double ContrastP99Floor(const std::string& name) {
  if (name == "convex_rgba16f_absolute_at_16384" || name == "convex_rgba16f_absolute_at_32768") return 0.02;
  if (name == "convex_2048_rows_edge_sampling" || name == "convex_prototype") return 0.1;
  return 0.0;
}

// The spec bound of a shipped case (docs/accuracy.md, "Spec bounds"): an a-priori bound on the
// angle error derived from float precision, computed from the case's parameters (mode, R and D of
// RangeAndDistance, storage precision, reference), not measured.
//   sphere (max):             sqrt(K u) + K u,            K = 8
//   aabb, obb, convex, concave (p99.9):
//                             (K u + S u_g) (R / D) / c,  K = 2 / 4 / 6 / 8, S = 3, c = sqrt(0.001)
// u = 2^-24 (float arithmetic), u_g = the storage roundoff of the geometry when the reference reads
// the exact (unrounded) planes: 2^-24 in RGBA32F, 2^-11 in RGBA16F (0 with the stored reference),
// c = the exit incidence |dot(n, r)| above which 99.9% of exits lie (cosine-distributed: a fraction
// c^2 is below).
struct Spec {
  const char* statistic;  // "max" or "p99.9"
  double bound;
};
Spec SpecBound(const Case& c) {
  constexpr double u = 0x1p-24, half = 0x1p-11;
  const double incidence = std::sqrt(1.0e-3);
  const double rho = c.distance > 0.0 ? c.range / c.distance : 0.0;
  const double ug = c.half_geometry ? half : c.exact_reference ? u : 0.0;
  auto planes = [&](double k) { return Spec{"p99.9", (k * u + 3.0 * ug) * rho / incidence}; };
  switch (c.mode) {
    case kNone: return {"max", 0.0};  // the reflection itself, unchanged
    case kSphere: return {"max", std::sqrt(8.0 * u) + 8.0 * u};
    case kAabb: return planes(2.0);
    case kObb: return planes(4.0);
    case kConcave: return planes(8.0);
    default: return planes(6.0);
  }
}

std::vector<CaseMaker> Makers() {
  std::vector<CaseMaker> makers;
  const int shipped[] = {kSphere, kAabb, kObb, kConvex, kConcave};
  auto add = [&](std::string name, std::string description, int mode, Volume v, Grid grid, Bound bound,
                 GeometryPrecision precision = GeometryPrecision::kRGBA32F, bool exact = false) {
    makers.push_back({name, [=](int count) {
                        Case c;
                        c.name = name;
                        c.description = description;
                        c.mode = mode;
                        c.exact_reference = exact;
                        c.max_bound = bound.max;
                        c.p99_bound = bound.p99;
                        SetVolume(c, v, precision);
                        Fill(c, v, grid, count);
                        return c;
                      }});
  };
  const dvec3 room(200.0, 100.0, 64.0);
  // Grids at the world origin, per mode.
  const std::pair<Grid, const char*> grids[] = {{Grid::kParallel, "parallel_rays"},
                                                {Grid::kSurface, "faces_edges_corners"},
                                                {Grid::kOutside, "outside"}};
  const char* grid_text[] = {"reflections parallel to faces/planes (components exactly 0, 1e-30, 1e-9; tangent for the sphere)",
                             "points exactly on faces, edges and corners", "points outside: half up to 8 units out (inside the fade), half 1 to 10^4 units out"};
  for (int mode : shipped)
    for (int g = 0; g < 3; ++g) {
      const bool rotated = mode == kObb || mode == kConvex;
      add(std::string(ModeName(mode)) + "_" + grids[g].second,
          std::string(rotated ? "rotated " : "") + "400 x 200 x 128 volume at the world origin; " + grid_text[g], mode,
          MakeVolume(ShapeOf(mode), dvec3(0.0), room, rotated), grids[g].first, {1e-3, 1e-5});
    }
  // Far from the world origin.
  const std::pair<dvec3, const char*> shifts[] = {{dvec3(16000.25, -16183.5, 16319.75), "16384"},
                                                  {dvec3(32500.5, -32567.25, 32703.75), "32768"},
                                                  {dvec3(100000.5, -99000.25, 80000.75), "100000"}};
  for (int mode : shipped)
    for (const auto& [shift, label] : shifts) {
      const bool rotated = mode == kObb || mode == kConvex;
      add(std::string(ModeName(mode)) + "_at_" + label,
          "the same volume with corners at |x| up to " + std::string(label) + "; mixed grid", mode,
          MakeVolume(ShapeOf(mode), shift, room, rotated), Grid::kMixed, {1e-3, 1e-5});
    }
  // None and extreme values.
  add("none_extreme", "p9ParallaxNone over extreme reflection components", kNone, MakeVolume(Shape::kBox, dvec3(0.0), room, false),
      Grid::kExtreme, {1e-3, 1e-5});
  for (int mode : shipped)
    add(std::string(ModeName(mode)) + "_extreme",
        "coordinates in {0, +-16384, +-32768, 1e5, -1e6, 1e-30, 1e-38 (denormal), 65504}, reflection components in {0, +-1, "
        "+-1e-30, 1e-7, 1e-9, +-1e6, 3e17, 1e-38}; angles over |r| in [1e-6, 1e18]",
        mode, MakeVolume(ShapeOf(mode), dvec3(0.0), room, mode == kObb || mode == kConvex), Grid::kExtreme, {1e-3, 1e-5});
  // Sizes and nearly degenerate boxes.
  for (int mode : shipped) {
    const bool rotated = mode == kObb || mode == kConvex;
    add(std::string(ModeName(mode)) + "_under_1_unit", "volume 0.8 x 0.4 x 0.26 units; mixed grid", mode,
        MakeVolume(ShapeOf(mode), dvec3(3.25, -7.5, 1.125), dvec3(0.4, 0.2, 0.13), rotated), Grid::kMixed, {1e-3, 1e-5});
    add(std::string(ModeName(mode)) + "_over_10000", "volume 16000 x 12000 x 10000 units; mixed grid", mode,
        MakeVolume(ShapeOf(mode), dvec3(0.0), dvec3(8000.0, 6000.0, 5000.0), rotated), Grid::kMixed, {1e-3, 1e-5});
  }
  add("aabb_flat", "box 400 x 200 x 0.002; mixed grid", kAabb, MakeVolume(Shape::kBox, dvec3(0.0), dvec3(200, 100, 1e-3), false),
      Grid::kMixed, {1e-3, 1e-5});
  add("aabb_needle", "box 0.002 x 0.002 x 400; mixed grid", kAabb,
      MakeVolume(Shape::kBox, dvec3(0.0), dvec3(1e-3, 1e-3, 200), false), Grid::kMixed, {1e-3, 1e-5});
  add("obb_flat", "rotated box 400 x 200 x 0.002 (rows scaled by 500); mixed grid", kObb,
      MakeVolume(Shape::kBox, dvec3(0.0), dvec3(200, 100, 1e-3), true), Grid::kMixed, {1e-3, 1e-5});
  add("convex_flat", "rotated convex 400 x 200 x 0.002 with bevels; mixed grid", kConvex,
      MakeVolume(Shape::kConvex, dvec3(0.0), dvec3(200, 100, 1e-3), true), Grid::kMixed, {1e-3, 1e-5});
  // Storage precision and absolute vs relative plane distances (reference: the exact planes).
  const dvec3 prec_half(500.0, 300.0, 200.0);
  const std::pair<dvec3, const char*> prec_shifts[] = {
      {dvec3(0.0), "origin"}, {dvec3(15500.25, -15800.5, 15900.75), "16384"}, {dvec3(32000.5, -32100.25, 32200.75), "32768"}};
  for (const auto& [shift, label] : prec_shifts) {
    const Volume v = MakeVolume(Shape::kConvex, shift, prec_half, true);
    const std::string where = std::string(" at ") + label + "; mixed grid; reference: exact planes";
    add(std::string("convex_rgba32f_relative_at_") + label, "rotated convex 1000 x 600 x 400, RGBA32F, relative distances" + where,
        kConvex, v, Grid::kMixed, {1e-3, 1e-5}, GeometryPrecision::kRGBA32F, true);
    add(std::string("convex_rgba16f_relative_at_") + label, "the same planes in RGBA16F, relative distances" + where, kConvex, v,
        Grid::kMixed, {1e-3, 1e-5}, GeometryPrecision::kRGBA16F, true);
    add(std::string("convex_rgba32f_absolute_at_") + label, "contrast: RGBA32F, ABSOLUTE distances" + where, kConvexAbsolute, v,
        Grid::kMixed, {0.0, 0.0}, GeometryPrecision::kRGBA32F, true);
    add(std::string("convex_rgba16f_absolute_at_") + label, "contrast: RGBA16F, ABSOLUTE distances" + where, kConvexAbsolute, v,
        Grid::kMixed, {0.0, 0.0}, GeometryPrecision::kRGBA16F, true);
  }
  // Distance from the sample: the same volume shape scaled, RGBA32F and RGBA16F, at the origin.
  for (double s : {0.1, 10.0}) {
    const Volume v = MakeVolume(Shape::kConvex, dvec3(0.0), prec_half * s, true);
    const std::string size = s < 1.0 ? "100" : "10000";
    add("convex_rgba32f_relative_size_" + size, "rotated convex " + size + " units long, RGBA32F; reference: exact planes", kConvex,
        v, Grid::kMixed, {1e-3, 1e-5}, GeometryPrecision::kRGBA32F, true);
    add("convex_rgba16f_relative_size_" + size, "rotated convex " + size + " units long, RGBA16F; reference: exact planes", kConvex,
        v, Grid::kMixed, {1e-3, 1e-5}, GeometryPrecision::kRGBA16F, true);
  }
  // 2048 rows: texel centres (shipped) vs the dissertation's edge addressing (contrast).
  for (int mode : {kConvex, kConvexEdge}) {
    const std::string name = mode == kConvex ? "convex_2048_rows_texel_centres" : "convex_2048_rows_edge_sampling";
    makers.push_back({name, [=](int count) {
                        Case c;
                        c.name = name;
                        c.mode = mode;
                        std::mt19937_64 rng(Seed("rows"));
                        std::uniform_real_distribution<double> u(0.0, 1.0);
                        std::vector<GeometryRowInput> rows;
                        std::vector<Volume> volumes;
                        for (int r = 0; r < 2048; ++r) {
                          // One draw per statement, in the order GCC took them (see Generator::Sym3).
                          auto u3 = [&] {
                            const double z = u(rng), y = u(rng), x = u(rng);
                            return dvec3(x, y, z);
                          };
                          const dvec3 center = FloatExact((u3() - 0.5) * 32000.0);
                          const dvec3 half = dvec3(50.0, 50.0, 50.0) + dvec3(950.0, 950.0, 450.0) * u3();
                          Volume v = MakeVolume(Shape::kConvex, center, half, false);
                          const dvec3 angles = u3();
                          v.rot = Rotation(6.28 * angles.x, 1.0 * angles.y, 0.5 * angles.z);
                          v.origin = FloatExact(v.World(0.3 * (u3() - 0.5) * half));
                          volumes.push_back(v);
                          rows.push_back(ConvexRow(v));
                          // The spec bound takes the row with the largest R / D.
                          const auto [range, distance] = RangeAndDistance(v, c.fade_distance);
                          if (c.distance == 0.0 || range / distance > c.range / c.distance) c.range = range, c.distance = distance;
                        }
                        // The width (>= 9) at which edge addressing misreads the most plane texels.
                        int best_width = 9, best_wrong = -1;
                        for (int w = 9; w <= 512; ++w) {
                          int wrong = 0;
                          for (int i = 1; i <= 8; ++i) {
                            const float uu = static_cast<float>(i) / static_cast<float>(w);
                            if (static_cast<int>(std::floor(uu * static_cast<float>(w))) != i) ++wrong;
                          }
                          if (wrong > best_wrong) best_wrong = wrong, best_width = w;
                        }
                        c.geometry = Pack(rows, GeometryPrecision::kRGBA32F, best_width);
                        c.description = "2048 rows x " + std::to_string(best_width) +
                                        " texels (the width at which i / width misselects the most plane texels: " +
                                        std::to_string(best_wrong) + " of 8), each row a rotated convex with its own origin within 16000 of the world origin; " +
                                        (mode == kConvex ? "texel-centre addressing (shipped)" : "contrast: u = i / width, v = row / rows, point sampled");
                        if (mode == kConvexEdge) c.contrast_of = "convex_2048_rows_texel_centres";
                        for (int r = 0; r < 2048; ++r) c.planes.push_back(StoredPlanes(c.geometry, r)), c.edges.push_back(StoredEdges(c.geometry, r));
                        c.max_bound = mode == kConvex ? 1e-3 : 0.0;
                        c.p99_bound = mode == kConvex ? 1e-5 : 0.0;
                        std::mt19937_64 pick(Seed(name));
                        for (int i = 0; i < count; ++i) {
                          const int r = static_cast<int>(pick() % 2048);
                          Generator g{volumes[static_cast<std::size_t>(r)], std::mt19937_64(pick())};
                          Input in = g.Next(Grid::kMixed, static_cast<std::size_t>(i));
                          in.row = r;
                          c.inputs.push_back(in);
                        }
                        return c;
                      }});
  }
  // The prototype on the mixed grid of the convex room (points outside included).
  add("convex_prototype", "contrast: the dissertation's convex prototype on the mixed grid of the rotated 400 x 200 x 128 convex",
      kConvexPrototype, MakeVolume(Shape::kConvex, dvec3(0.0), room, true), Grid::kMixed, {0.0, 0.0});
  return makers;
}

// Contrast cases and the shipped case each is compared with.
void MarkContrast(Case& c) {
  const Bound b = ShippedBound(c.name);
  c.max_bound = b.max, c.p99_bound = b.p99, c.p999_bound = b.p999;
  const Spec spec = SpecBound(c);
  c.spec_statistic = spec.statistic, c.spec_bound = spec.bound;
  if (c.mode == kConvexAbsolute) {
    c.contrast = true;
    std::string shipped = c.name;
    shipped.replace(shipped.find("absolute"), 8, "relative");
    c.contrast_of = shipped;
  } else if (c.mode == kConvexEdge) {
    c.contrast = true;
  } else if (c.mode == kConvexPrototype) {
    c.contrast = true;
    c.contrast_of = "convex_faces_edges_corners";
  }
  if (c.contrast) c.max_bound = 0.0, c.p99_bound = ContrastP99Floor(c.name), c.p999_bound = 0.0, c.spec_bound = 0.0;
}

// ---- the device ----

class Device {
 public:
  Device() {
    api_ = CreateShaderAPIOSMesa();
    api_->SetErrorHandler([this](std::string_view message) { errors_.emplace_back(message); });
    vs_ = CreateShaderFromGlsl(*api_, "stability_vs", ShaderStage::kVertex, kFullscreenQuadVs);
    quad_ = CreateFullscreenQuad(*api_);
    for (int mode = 0; mode < kModeCount; ++mode) {
      GlslCompileOptions options;
      options.file_name = "stability_mode" + std::to_string(mode) + ".frag";
      options.include_dirs = {P9_STABILITY_STDSHADERS_GLSL_DIR, P9_STABILITY_TEXTUREPACK_GLSL_DIR};
      options.defines = {{"MODE", std::to_string(mode)}, {"P9_MAX_PLANES", "16"}, {"P9_MAX_TRIANGLES", "32"}};
      GlslCompileResult result = CompileGlslToSpirv(kStabilityPs, ShaderStage::kPixel, options);
      if (!result.ok) throw std::runtime_error("stability: " + options.file_name + " does not compile:\n" + result.diagnostics);
      ShaderDesc desc;
      desc.name = options.file_name;
      desc.stage = ShaderStage::kPixel;
      desc.dynamic_combos.push_back(std::move(result.spirv));
      ps_[mode] = api_->CreateShader(desc);
    }
    Check();
  }

  // (direction, fade) per input.
  std::vector<glm::vec4> Run(const Case& c) {
    constexpr int kWidth = 1024;
    const int n = static_cast<int>(c.inputs.size());
    const int width = std::min(n, kWidth);
    const int height = (n + width - 1) / width;
    Image pos(width, height), refl(width, height), orig(width, height), obb_orig(width, height);
    for (int i = 0; i < width * height; ++i) {
      const Input& in = c.inputs[static_cast<std::size_t>(std::min(i, n - 1))];
      const std::size_t k = static_cast<std::size_t>(i) * 4;
      pos.pixels[k] = in.p.x, pos.pixels[k + 1] = in.p.y, pos.pixels[k + 2] = in.p.z, pos.pixels[k + 3] = static_cast<float>(in.row);
      refl.pixels[k] = in.r.x, refl.pixels[k + 1] = in.r.y, refl.pixels[k + 2] = in.r.z;
      orig.pixels[k] = in.o.x, orig.pixels[k + 1] = in.o.y, orig.pixels[k + 2] = in.o.z;
      const glm::vec3 u = MakeObbShaderTerms(c.rows, in.o).unit_origin;
      obb_orig.pixels[k] = u.x, obb_orig.pixels[k + 1] = u.y, obb_orig.pixels[k + 2] = u.z;
    }
    const glm::vec3 inverse_row_length2 = MakeObbShaderTerms(c.rows, glm::vec3(0.0f)).inverse_row_length2;
    const auto positions = Texture("positions", ImageFormat::kRGBA32F, pos);
    const auto reflections = Texture("reflections", ImageFormat::kRGBA32F, refl);
    const auto origins = Texture("origins", ImageFormat::kRGBA32F, orig);
    const auto obb_origins = Texture("obb_origins", ImageFormat::kRGBA32F, obb_orig);
    Image geo(c.geometry.width, c.geometry.rows);
    geo.pixels = c.geometry.texels;
    const auto geometry = Texture(
        "geometry", c.geometry.precision == GeometryPrecision::kRGBA16F ? ImageFormat::kRGBA16F : ImageFormat::kRGBA32F, geo);
    const auto target = api_->CreateTexture({"stability_rt", TextureType::k2D, ImageFormat::kRGBA32F, width, height, 1, true});
    BeginFullscreenPass(*api_, target);
    api_->SetViewport(0, 0, width, height);
    SamplerState point;
    point.min_filter = point.mag_filter = TextureFilter::kPoint;
    point.mip_filter = TextureFilter::kNone;
    point.address_u = point.address_v = TextureAddress::kClamp;
    for (Sampler_t s : {SHADER_SAMPLER0, SHADER_SAMPLER1, SHADER_SAMPLER2, SHADER_SAMPLER3, SHADER_SAMPLER4}) api_->SetSamplerState(s, point);
    api_->BindTexture(SHADER_SAMPLER0, positions);
    api_->BindTexture(SHADER_SAMPLER1, reflections);
    api_->BindTexture(SHADER_SAMPLER2, origins);
    api_->BindTexture(SHADER_SAMPLER3, geometry);
    api_->BindTexture(SHADER_SAMPLER4, obb_origins);
    const float constants[8][4] = {{c.rows[0].x, c.rows[0].y, c.rows[0].z, c.rows[0].w},
                                   {c.rows[1].x, c.rows[1].y, c.rows[1].z, c.rows[1].w},
                                   {c.rows[2].x, c.rows[2].y, c.rows[2].z, c.rows[2].w},
                                   {c.box_lo.x, c.box_lo.y, c.box_lo.z, 0.0f},
                                   {c.box_hi.x, c.box_hi.y, c.box_hi.z, 0.0f},
                                   {c.radius, c.fade_distance, static_cast<float>(c.hull_row), 0.0f},
                                   {static_cast<float>(c.geometry.width), static_cast<float>(c.geometry.rows),
                                    static_cast<float>(width), static_cast<float>(height)},
                                   {inverse_row_length2.x, inverse_row_length2.y, inverse_row_length2.z, 0.0f}};
    api_->SetPixelShaderConstant(0, &constants[0][0], 8);
    api_->SetVertexShader(vs_);
    api_->SetPixelShader(ps_[c.mode]);
    api_->Draw(quad_);
    const Image image = api_->ReadRenderTarget(target, 0);
    api_->SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
    for (auto t : {positions, reflections, origins, obb_origins, geometry, target}) api_->DeleteTexture(t);
    Check();
    std::vector<glm::vec4> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const float* px = image.At(i % width, i / width);
      out[static_cast<std::size_t>(i)] = glm::vec4(px[0], px[1], px[2], px[3]);
    }
    return out;
  }

 private:
  ShaderAPITextureHandle_t Texture(const std::string& name, ImageFormat format, const Image& image) {
    const auto texture = api_->CreateTexture({name, TextureType::k2D, format, image.width, image.height, 1, false});
    api_->UploadTexture(texture, 0, 0, image);
    return texture;
  }
  void Check() {
    if (!errors_.empty()) throw std::runtime_error("stability: device error: " + errors_.front());
  }

  std::unique_ptr<IShaderAPI> api_;
  std::vector<std::string> errors_;
  ShaderHandle vs_{}, ps_[kModeCount]{};
  MeshHandle quad_{};
};

bool Finite(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

CaseResult Measure(const Case& c, const std::vector<glm::vec4>& device) {
  CaseResult result;
  result.name = c.name;
  result.description = c.description;
  result.function = kFunctionNames[c.mode];
  result.reference = c.exact_reference ? "exact" : "stored";
  result.contrast = c.contrast;
  result.contrast_of = c.contrast_of;
  result.max_angle_bound = c.max_bound;
  result.p99_angle_bound = c.p99_bound;
  result.p999_angle_bound = c.p999_bound;
  result.spec_statistic = c.spec_statistic;
  result.spec_angle_bound = c.spec_bound;
  result.spec_range = c.range;
  result.spec_distance = c.distance;
  result.inputs = static_cast<std::int64_t>(c.inputs.size());
  std::vector<double> angles;
  angles.reserve(c.inputs.size());
  for (std::size_t i = 0; i < c.inputs.size(); ++i) {
    const Input& in = c.inputs[i];
    const glm::vec4 gpu = device[i];
    const ParallaxResult ref = Reference(c, in);
    const bool ref_finite = std::isfinite(ref.direction.x) && std::isfinite(ref.direction.y) && std::isfinite(ref.direction.z) &&
                            std::isfinite(ref.fade);
    if (!Finite(gpu)) ++result.nan_or_inf;
    if (!ref_finite) ++result.reference_nan_or_inf;
    if (!in.compare || !Finite(gpu) || !ref_finite) continue;
    // Faded out on both sides (beyond the fade distance outside the volume): the pixel is black
    // whatever the direction, so the direction is not compared; the fade itself is.
    result.max_fade_error = std::max(result.max_fade_error, std::abs(static_cast<double>(gpu.w) - ref.fade));
    if (ref.fade == 0.0 && gpu.w == 0.0f) {
      ++result.faded_out;
      continue;
    }
    const dvec3 g(gpu);
    angles.push_back(AngleBetween(g, ref.direction));
    if (angles.back() > result.max_angle_error_rad) {
      result.max_angle_error_rad = angles.back();
      result.worst_position = {in.p.x, in.p.y, in.p.z};
      result.worst_reflection = {in.r.x, in.r.y, in.r.z};
      result.worst_origin = {in.o.x, in.o.y, in.o.z};
      result.worst_device = {gpu.x, gpu.y, gpu.z, gpu.w};
      result.worst_reference = {ref.direction.x, ref.direction.y, ref.direction.z, ref.fade};
    }
    const glm::vec3 rf(ref.direction);
    const float largest = std::max({std::abs(rf.x), std::abs(rf.y), std::abs(rf.z)});
    if (largest > 0.0f && std::isfinite(largest)) {
      const double ulp = static_cast<double>(std::nextafter(largest, std::numeric_limits<float>::infinity()) - largest);
      for (int k = 0; k < 3; ++k)
        result.max_ulp = std::max(result.max_ulp, std::abs(static_cast<double>(gpu[k]) - static_cast<double>(rf[k])) / ulp);
    }
  }
  result.compared = static_cast<std::int64_t>(angles.size());
  if (!angles.empty()) {
    std::sort(angles.begin(), angles.end());
    result.max_angle_error_rad = angles.back();
    result.p99_angle_error_rad = angles[std::min(angles.size() - 1, angles.size() * 99 / 100)];
    result.p999_angle_error_rad = angles[std::min(angles.size() - 1, angles.size() * 999 / 1000)];
  }
  return result;
}

}  // namespace

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const auto& m : Makers()) names.push_back(m.name);
  return names;
}

Report RunStability(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  if (options.inputs_per_case < 1) throw std::runtime_error("stability: inputs_per_case must be at least 1");
  std::vector<CaseMaker> makers;
  for (auto& m : Makers())
    if (options.filter.empty() || m.name.find(options.filter) != std::string::npos) makers.push_back(std::move(m));
  say("stability: " + std::to_string(makers.size()) + " cases x " + std::to_string(options.inputs_per_case) +
      " inputs on OSMesa");
  Device device;
  Report report;
  report.inputs_per_case = options.inputs_per_case;
  int index = 0;
  for (const CaseMaker& maker : makers) {
    Case c = maker.make(options.inputs_per_case);
    MarkContrast(c);
    const std::vector<glm::vec4> out = device.Run(c);
    CaseResult result = Measure(c, out);
    report.total_inputs += result.inputs;
    report.total_nan_or_inf += result.nan_or_inf;
    std::string line = "[" + std::to_string(++index) + "/" + std::to_string(makers.size()) + "] " + result.name + ": " +
                       std::to_string(result.inputs) + " inputs, " + std::to_string(result.nan_or_inf) + " NaN/Inf, max " +
                       Fmt(result.max_angle_error_rad) + " rad, p99 " + Fmt(result.p99_angle_error_rad) + " rad, p99.9 " +
                       Fmt(result.p999_angle_error_rad) + " rad, " + Fmt(result.max_ulp) + " ulp";
    if (result.contrast) {
      line += "; contrast";
    } else {
      line += "; regression bound max " + (result.max_angle_bound >= kMaxNotAsserted ? std::string("-") : Fmt(result.max_angle_bound)) +
              " / p99 " + Fmt(result.p99_angle_bound) + " / p99.9 " + Fmt(result.p999_angle_bound) + "; spec bound " +
              result.spec_statistic + " " + Fmt(result.spec_angle_bound);
    }
    say(line);
    report.cases.push_back(std::move(result));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace p9::stability
