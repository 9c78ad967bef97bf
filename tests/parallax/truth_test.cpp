// Independent ground truth for every correction mode. The device side is the shipped lookup
// (common/envmap_lookup.inc's p9EnvmapLookup, the standard shaders' MODE combo) fed from the
// shipped CPU code (MakeEnvmapParallaxData's registers c21..c30, PackGeometry's texture), run on
// OSMesa one input per pixel. The truth shares nothing with the shader or with mathlib's double
// port of it (neither mathlib's Correct* nor its IntersectLine* is used):
// * convex-type volumes (sphere, AABB, OBB, convex planes) are constructed: a ray from X0 in the
//   volume (strictly inside, or on a face, an edge or a corner) through its interior to a point X
//   on another face leaves the volume at X, so the lookup is X - origin. A point P = X0 + d v with
//   v in the normal cone at X0 has X0 as its nearest point of the volume (the shader's clamp), so
//   its lookup is X - origin too, with fade clamp(1 - d / 8, 0, 1);
// * concave rooms (unions of boxes, boundary faces only) are traced by Embree from the point the
//   room's convex hull clamps to, built by the same normal-cone construction on the hull.
// The device reads floats: every truth is recomputed for the float inputs (below, "Truth for the
// float inputs"). docs/parallax.md "Independent truth" has the figures and the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "device_harness.h"
#include "materialsystem/icubemaptexture.h"
#include "reference/reference.h"
#include "stdshaders/envmapparallax.h"
#include "texturepack/layout.h"
#include "texturepack/pack.h"

namespace p9 {
namespace {

using glm::dvec2;
using glm::dvec3;

constexpr double kFadeDistance = 8.0;  // P9_PARALLAX_FADE_DISTANCE, what envmap_lookup.inc passes
constexpr int kSide = 64;              // inputs per draw: kSide x kSide
constexpr std::size_t kInputs = kSide * kSide;
// Outside points, this far from their nearest volume point.
constexpr double kOutsideDistances[] = {0.01, 0.1, 1.0, 4.0, 7.9, 8.0, 20.0, 100.0};
// Rays leave their exit face at most acos(0.002) = 89.9 degrees from its normal: a grazing exit
// multiplies every position error by 1 / cos (the bounds' condition number, docs/parallax.md).
constexpr double kMinExitCosine = 0.002;
// Truth points lie on the volume within this (double rounding at |x| < 3e4 is ~1e-11).
constexpr double kOnPlane = 1e-7;
// A room sits this far from the world origin in the map-edge cases (Source's +-16384 limit).
const dvec3 kMapEdge(16000.25, -15999.75, 16383.5);

// The floats the device reads for `v`. Through volatile floats: GCC 12.2 at -O2 (its SLP
// vectoriser) drops the rounding of a double -> float -> double round trip of a vector's x and y
// and goes on with the unrounded doubles, so a truth computed from dvec3(glm::vec3(p)) was for a
// position the device never read (wrong by up to half a float ulp, 1e-3 units at the map edge).
glm::vec3 DeviceFloats(dvec3 v) {
  volatile float x = static_cast<float>(v.x), y = static_cast<float>(v.y), z = static_cast<float>(v.z);
  return {x, y, z};
}

// `v` as floats, which it must be exactly (sample origins, AABB bounds): device and truth then
// share it.
glm::vec3 ExactFloats(dvec3 v) {
  const glm::vec3 f = DeviceFloats(v);
  EXPECT_EQ(dvec3(f), v) << "not a float: " << v.x << ", " << v.y << ", " << v.z;
  return f;
}

double Fade(double outside) { return std::clamp(1.0 - outside / kFadeDistance, 0.0, 1.0); }
double Angle(dvec3 a, dvec3 b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }
double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// ---- Random inputs ----

class Random {
 public:
  explicit Random(std::uint32_t seed) : rng_(seed) {}
  double Uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::size_t Index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  // Every draw in its own statement: arguments and operands are unordered, and another draw
  // order would give another compiler other inputs.
  dvec3 UnitVector() {
    for (;;) {
      const double x = Uniform(-1.0, 1.0);
      const double y = Uniform(-1.0, 1.0);
      const double z = Uniform(-1.0, 1.0);
      const double length = glm::length(dvec3(x, y, z));
      if (length > 0.1 && length <= 1.0) return dvec3(x, y, z) / length;
    }
  }
  // A reflection length: the shader normalises, so any scale must give the same answer.
  double Scale() { return std::pow(10.0, Uniform(-3.0, 3.0)); }
  double Weight() { return Uniform(0.05, 1.0); }  // a normal-cone or face weight, never 0

 private:
  std::mt19937 rng_;
};

// ---- Convex volumes in double ----

struct Plane {
  dvec3 n;  // unit, out of the volume
  double d;  // dot(n, p) = d on the plane
};
Plane PlaneThrough(dvec3 normal, dvec3 point) {
  const dvec3 n = glm::normalize(normal);
  return {n, glm::dot(n, point)};
}
double Gap(const Plane& plane, dvec3 x) { return plane.d - glm::dot(plane.n, x); }  // >= 0 inside

struct Edge {
  int plane0 = 0, plane1 = 0;
  dvec3 a, b;  // its ends
};

// A convex polytope from its planes, with the vertices, edges and faces the construction samples.
struct Polytope {
  std::vector<Plane> planes;
  std::vector<dvec3> vertices;
  std::vector<std::vector<int>> vertex_planes;  // the planes through each vertex
  std::vector<Edge> edges;
  std::vector<std::vector<dvec3>> faces;  // each plane's vertices
};

bool Contains(const Polytope& v, dvec3 x, double tolerance) {
  return std::all_of(v.planes.begin(), v.planes.end(), [&](const Plane& p) { return Gap(p, x) >= -tolerance; });
}
double Depth(const Polytope& v, dvec3 x) {  // distance inside the nearest plane (< 0 outside)
  double depth = std::numeric_limits<double>::max();
  for (const Plane& p : v.planes) depth = std::min(depth, Gap(p, x));
  return depth;
}

// Vertices: every triple of planes meeting in a point of the volume. Edges: plane pairs sharing
// two vertices. Enough for the simple polytopes here (three planes at every vertex).
Polytope MakePolytope(std::vector<Plane> planes) {
  Polytope v;
  v.planes = std::move(planes);
  const std::size_t n = v.planes.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Plane &a = v.planes[i], &b = v.planes[j], &c = v.planes[k];
        const double det = glm::dot(a.n, glm::cross(b.n, c.n));
        if (std::abs(det) < 1e-9) continue;
        const dvec3 x = (a.d * glm::cross(b.n, c.n) + b.d * glm::cross(c.n, a.n) + c.d * glm::cross(a.n, b.n)) / det;
        if (!Contains(v, x, kOnPlane)) continue;
        if (std::none_of(v.vertices.begin(), v.vertices.end(), [&](dvec3 y) { return glm::length(x - y) < 1e-6; }))
          v.vertices.push_back(x);
      }
  v.faces.resize(n);
  for (const dvec3& x : v.vertices) {
    std::vector<int> through;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(Gap(v.planes[i], x)) < 1e-6) {
        through.push_back(static_cast<int>(i));
        v.faces[i].push_back(x);
      }
    v.vertex_planes.push_back(through);
  }
  for (int i = 0; i < static_cast<int>(n); ++i)
    for (int j = i + 1; j < static_cast<int>(n); ++j) {
      std::vector<dvec3> shared;
      for (std::size_t k = 0; k < v.vertices.size(); ++k) {
        const auto& through = v.vertex_planes[k];
        if (std::count(through.begin(), through.end(), i) && std::count(through.begin(), through.end(), j))
          shared.push_back(v.vertices[k]);
      }
      if (shared.size() == 2) v.edges.push_back({i, j, shared[0], shared[1]});
    }
  return v;
}

// The volume's nearest point to x, exhaustively: x itself inside, else the nearest of every
// face's projection that lands on its face and every edge's nearest point (its ends included).
// Nothing like the shader's clamp; the construction's X0 checks it (TruthForFloats).
dvec3 Nearest(const Polytope& v, dvec3 x) {
  if (Contains(v, x, 0.0)) return x;
  dvec3 best = x;
  double best_distance = std::numeric_limits<double>::max();
  auto consider = [&](dvec3 y) {
    if (glm::length(x - y) < best_distance) best_distance = glm::length(x - y), best = y;
  };
  for (const Plane& p : v.planes) {
    const dvec3 y = x + p.n * Gap(p, x);
    if (Gap(p, x) < 0.0 && Contains(v, y, kOnPlane)) consider(y);
  }
  for (const Edge& e : v.edges) {
    const dvec3 ab = e.b - e.a;
    consider(e.a + ab * std::clamp(glm::dot(x - e.a, ab) / glm::dot(ab, ab), 0.0, 1.0));
  }
  return best;
}

// A truth hit and the cosine between the ray and the normal of the face it meets (the exit's
// condition: position errors move the hit by 1 / cosine along the ray).
struct Hit {
  dvec3 point;
  double cosine;
};

// Where the ray from `start` (in the volume) along unit `dir` leaves through face `exit`: one
// ray-plane step, kept when the point lies on the volume (the volume is convex: the ray is inside
// up to it and outside after it) and the ray leaves the face at kMinExitCosine or steeper.
// `along` is a face the ray runs in (face-parallel cases), not checked: float rounding of the
// reflection tilts the ray out of it by ~1e-8, which the shader's parallel threshold ignores.
std::optional<Hit> ExitThrough(const Polytope& v, dvec3 start, dvec3 dir, int exit, int along = -1) {
  const Plane& g = v.planes[static_cast<std::size_t>(exit)];
  const double cosine = glm::dot(g.n, dir);
  if (cosine < kMinExitCosine) return std::nullopt;
  const double t = Gap(g, start) / cosine;
  if (t <= 1e-3) return std::nullopt;
  const dvec3 hit = start + dir * t;
  for (int i = 0; i < static_cast<int>(v.planes.size()); ++i)
    if (i != exit && i != along && Gap(v.planes[static_cast<std::size_t>(i)], hit) < -kOnPlane) return std::nullopt;
  return Hit{hit, cosine};
}

// ---- Volumes ----

dvec3 RotateZ(dvec3 p, double degrees) {
  const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}
dvec3 RotateX(dvec3 p, double degrees) {
  const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
  return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}
dvec3 RotateY(dvec3 p, double degrees) {
  const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
  return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}

// A rigid placement: world = centre + tilt_x(tilt_y(yaw_z(local))).
struct Placement {
  dvec3 centre{0.0};
  double yaw = 0.0, tilt_y = 0.0, tilt_x = 0.0;
  dvec3 Direction(dvec3 local) const { return RotateX(RotateY(RotateZ(local, yaw), tilt_y), tilt_x); }
  dvec3 Point(dvec3 local) const { return centre + Direction(local); }
  dvec3 LocalDirection(dvec3 world) const { return RotateZ(RotateY(RotateX(world, -tilt_x), -tilt_y), -yaw); }
  dvec3 LocalPoint(dvec3 world) const { return LocalDirection(world - centre); }
};

Polytope AxisBox(dvec3 lo, dvec3 hi) {
  return MakePolytope({{{-1, 0, 0}, -lo.x}, {{1, 0, 0}, hi.x}, {{0, -1, 0}, -lo.y},
                       {{0, 1, 0}, hi.y}, {{0, 0, -1}, -lo.z}, {{0, 0, 1}, hi.z}});
}

// The polygon (counter-clockwise in local xy) extruded over local z in [z0, z1], placed.
Polytope Prism(const std::vector<dvec2>& polygon, double z0, double z1, const Placement& at) {
  std::vector<Plane> planes = {PlaneThrough(at.Direction({0, 0, -1}), at.Point({0, 0, z0})),
                               PlaneThrough(at.Direction({0, 0, 1}), at.Point({0, 0, z1}))};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    planes.push_back(PlaneThrough(at.Direction({b.y - a.y, a.x - b.x, 0}), at.Point({a.x, a.y, 0})));  // right of a CCW edge
  }
  return MakePolytope(planes);
}

std::vector<dvec2> RegularPolygon(int sides, double radius) {
  std::vector<dvec2> polygon;
  for (int i = 0; i < sides; ++i)
    polygon.emplace_back(radius * std::cos(2 * std::numbers::pi * i / sides), radius * std::sin(2 * std::numbers::pi * i / sides));
  return polygon;
}

// A wedge: apex at local (0, 0), legs `length` long at +-apex/2 around +x, and the back face.
std::vector<dvec2> Wedge(double apex_degrees, double length) {
  const double h = Radians(apex_degrees / 2);
  return {{0, 0}, {length * std::cos(h), -length * std::sin(h)}, {length * std::cos(h), length * std::sin(h)}};
}

// The parallelepiped corner + [0,1]^3 (a, b, c): a sheared box.
Polytope Parallelepiped(dvec3 corner, dvec3 a, dvec3 b, dvec3 c) {
  std::vector<Plane> planes;
  const dvec3 e[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    dvec3 m = glm::cross(e[(i + 1) % 3], e[(i + 2) % 3]);
    if (glm::dot(m, e[i]) < 0) m = -m;
    planes.push_back(PlaneThrough(m, corner + e[i]));
    planes.push_back(PlaneThrough(-m, corner));
  }
  return MakePolytope(planes);
}

// An OBB as its rotation, centre and half sizes (the truth), and as Mapbase's rows (the device's
// input): u_i = dot(axis_i, p - centre) / (2 half_i) + 0.5, in float.
struct Obb {
  Placement at;
  dvec3 half;
  Polytope Volume() const {
    std::vector<Plane> planes;
    for (int i = 0; i < 3; ++i) {
      dvec3 axis(0.0);
      axis[i] = 1.0;
      planes.push_back(PlaneThrough(at.Direction(axis), at.centre + at.Direction(axis) * half[i]));
      planes.push_back(PlaneThrough(-at.Direction(axis), at.centre - at.Direction(axis) * half[i]));
    }
    return MakePolytope(planes);
  }
  ObbMatrix Rows() const {
    ObbMatrix rows;
    for (int i = 0; i < 3; ++i) {
      dvec3 axis(0.0);
      axis[i] = 1.0;
      const dvec3 row = at.Direction(axis) / (2.0 * half[i]);
      rows[static_cast<std::size_t>(i)] = glm::vec4(glm::vec3(row), static_cast<float>(0.5 - glm::dot(row, at.centre)));
    }
    return rows;
  }
};

// The box of the float rows the device gets (Mapbase's c22..c24), exactly: its faces as planes
// relative to the origin, in Obb::Volume's order (u_i = 1, then u_i = 0). Computed here in double,
// not with the shipped MakeObbShaderTerms: its c29/c30 are under test. What c29's rounding of
// u(origin) to float may add is the second result, 2^-24 |u(origin)| / |row| at most.
std::pair<std::vector<Plane>, double> ObbDevicePlanes(const ObbMatrix& rows, dvec3 origin) {
  std::vector<Plane> planes;
  double rounding = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const dvec3 row(rows[i]);
    const double length = glm::length(row), uo = glm::dot(row, origin) + static_cast<double>(rows[i].w);
    planes.push_back({row / length, (1.0 - uo) / length});
    planes.push_back({-row / length, uo / length});
    rounding = std::max(rounding, 0x1p-24 * std::abs(uo) / length);
  }
  return {planes, rounding};
}

// ---- Cases ----

// One input and its truth.
struct Case {
  glm::vec3 p, r;    // what the device reads
  dvec3 truth{0.0};  // lookup direction: hit - sample origin
  double fade = 1.0;
  std::string kind;          // how it was built, for messages
  double exit_cosine = 1.0;  // between the ray and the normal of the face it meets
};

// Where a constructed ray starts: its point, the planes it lies on, and for outside points the
// normal-cone direction the input is pushed out along.
struct Start {
  dvec3 x{0.0};
  std::vector<int> planes;
  dvec3 normal{0.0};
  std::string kind;
};

dvec3 InFace(const Polytope& v, int face, Random& rng) {  // away from the face's edges
  const auto& corners = v.faces[static_cast<std::size_t>(face)];
  dvec3 centroid(0.0), sum(0.0);
  double total = 0.0;
  for (const dvec3& c : corners) centroid += c / static_cast<double>(corners.size());
  for (const dvec3& c : corners) {
    const double w = rng.Weight();
    sum += w * c, total += w;
  }
  return centroid + 0.9 * (sum / total - centroid);
}

dvec3 ConeDirection(const Polytope& v, const std::vector<int>& planes, Random& rng) {
  dvec3 n(0.0);
  for (int i : planes) n += rng.Weight() * v.planes[static_cast<std::size_t>(i)].n;
  return glm::normalize(n);
}

std::optional<Start> RandomStart(const Polytope& v, int kind, Random& rng) {
  Start s;
  if (kind == 0) {  // strictly inside: a convex combination of the vertices
    dvec3 sum(0.0);
    double total = 0.0;
    for (const dvec3& x : v.vertices) {
      const double w = rng.Weight();
      sum += w * x, total += w;
    }
    s.x = sum / total;
    s.kind = "inside";
    if (Depth(v, s.x) < 0.25) return std::nullopt;
  } else if (kind == 1) {
    const int face = static_cast<int>(rng.Index(v.planes.size()));
    s.x = InFace(v, face, rng);
    s.planes = {face};
    s.kind = "face";
  } else if (kind == 2) {
    const Edge& e = v.edges[rng.Index(v.edges.size())];
    s.x = glm::mix(e.a, e.b, rng.Uniform(0.1, 0.9));
    s.planes = {e.plane0, e.plane1};
    s.kind = "edge";
  } else {
    const std::size_t k = rng.Index(v.vertices.size());
    s.x = v.vertices[k];
    s.planes = v.vertex_planes[k];
    s.kind = "corner";
  }
  if (!s.planes.empty()) s.normal = ConeDirection(v, s.planes, rng);
  return s;
}

std::string Describe(const std::string& kind, double outside) {
  std::ostringstream out;
  out << kind;
  if (outside > 0) out << ", outside by " << outside;
  return out.str();
}

// Truth for the float inputs. The construction is exact in double; the device reads p and r
// rounded to float (up to 1e-3 units at the map edge). So the truth is recomputed for the
// rounded values: the start is the float position's nearest volume point (exhaustive Nearest),
// which the projection's 1-Lipschitz property ties to the construction (|Nearest(pf) - X0| <=
// |pf - p|: a miss means a wrong construction or a wrong Nearest, and fails the test), and the
// hit is the ray's exit through the construction's face, checked to lie on the volume.
std::optional<Case> TruthForFloats(const Polytope& v, dvec3 origin, dvec3 p, dvec3 r, dvec3 x0, int exit, int along,
                                   std::string kind) {
  Case c{DeviceFloats(p), DeviceFloats(r), dvec3(0.0), 1.0, std::move(kind)};
  const dvec3 pf(c.p), rf(c.r);
  const dvec3 start = Nearest(v, pf);
  if (glm::length(start - x0) > glm::length(pf - p) + 1e-6) {
    ADD_FAILURE() << "truth: " << c.kind << ": the nearest point of the float position is " << glm::length(start - x0)
                  << " from the construction's, more than the rounding " << glm::length(pf - p);
    return std::nullopt;
  }
  const auto hit = ExitThrough(v, start, glm::normalize(rf), exit, along);
  if (!hit) return std::nullopt;
  c.truth = hit->point - origin;
  c.exit_cosine = hit->cosine;
  c.fade = Fade(glm::length(pf - start));
  return c;
}

// A ray from a start on or in the volume (or pushed `outside` along its normal cone) to a point
// on another face, through the interior.
std::optional<Case> ThroughCase(const Polytope& v, dvec3 origin, const Start& s, double outside, Random& rng) {
  std::vector<int> exits;
  for (int i = 0; i < static_cast<int>(v.planes.size()); ++i)
    if (std::abs(Gap(v.planes[static_cast<std::size_t>(i)], s.x)) > 1e-3) exits.push_back(i);
  const int exit = exits[rng.Index(exits.size())];
  const dvec3 x = InFace(v, exit, rng);
  if (Depth(v, 0.5 * (s.x + x)) < 0.1) return std::nullopt;  // the segment must cross the interior
  const dvec3 p = s.x + s.normal * outside;
  return TruthForFloats(v, origin, p, (x - s.x) * rng.Scale(), s.x, exit, -1, Describe(s.kind, outside));
}

// A ray in a face, from a point on it to one of its edges: the face is parallel to the ray and
// must not stop it; the edge's other face does.
std::optional<Case> AlongFaceCase(const Polytope& v, dvec3 origin, Random& rng) {
  const Edge& e = v.edges[rng.Index(v.edges.size())];
  const bool first = rng.Uniform() < 0.5;
  const int face = first ? e.plane0 : e.plane1, exit = first ? e.plane1 : e.plane0;
  const dvec3 x0 = InFace(v, face, rng);
  const dvec3 x = glm::mix(e.a, e.b, rng.Uniform(0.1, 0.9));
  if (Gap(v.planes[static_cast<std::size_t>(exit)], x0) < 1.0) return std::nullopt;
  return TruthForFloats(v, origin, x0, (x - x0) * rng.Scale(), x0, exit, face, "along a face");
}

// A grazing exit: from inside, a ray that leaves face `exit` at a cosine in [kMinExitCosine, 0.0095]
// to its normal (0.1 to 0.5 degrees off the face). The shader must still count the face as an exit
// plane: its parallel threshold (P9_PARALLAX_PARALLEL, 1e-6) is far below these cosines, and a
// threshold wrongly raised to 1e-2 sends the ray on to another face.
std::optional<Case> GrazingCase(const Polytope& v, dvec3 origin, Random& rng) {
  const int exit = static_cast<int>(rng.Index(v.planes.size()));
  const dvec3 n = v.planes[static_cast<std::size_t>(exit)].n;
  const dvec3 x = InFace(v, exit, rng);
  // A direction in the face's plane, then tilted out of it by the chosen cosine.
  const dvec3 any = std::abs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  const dvec3 u = glm::normalize(glm::cross(n, any)), w = glm::cross(n, u);
  const double angle = rng.Uniform(0.0, 2.0 * M_PI), cosine = rng.Uniform(kMinExitCosine * 1.01, 0.0095);
  const dvec3 dir = cosine * n + std::sqrt(1.0 - cosine * cosine) * (std::cos(angle) * u + std::sin(angle) * w);
  // Back along the ray until the start is inside, at least 1e-3 below the face.
  for (double d = 400.0; d > 0.2; d *= 0.5) {
    const dvec3 start = x - dir * d;
    if (Depth(v, start) > 1e-3) return TruthForFloats(v, origin, start, dir * rng.Scale(), start, exit, -1, "grazing exit");
  }
  return std::nullopt;
}

// kInputs cases: 20% inside, 10% each on a face, an edge, a corner; 5% along a face; 5% grazing
// exits; 40% outside (a face's, an edge's or a corner's normal cone, at every kOutsideDistances).
std::vector<Case> PolytopeCases(const Polytope& v, dvec3 origin, std::uint32_t seed) {
  Random rng(seed);
  std::vector<Case> cases;
  for (int attempt = 0; cases.size() < kInputs && attempt < 100 * static_cast<int>(kInputs); ++attempt) {
    const int slot = static_cast<int>(cases.size() % 20);
    std::optional<Case> c;
    if (slot == 10) {
      c = AlongFaceCase(v, origin, rng);
    } else if (slot == 11) {
      c = GrazingCase(v, origin, rng);
    } else if (slot < 10) {
      const auto s = RandomStart(v, slot < 4 ? 0 : 1 + (slot - 4) / 2, rng);
      if (s) c = ThroughCase(v, origin, *s, 0.0, rng);
    } else {
      const auto s = RandomStart(v, 1 + static_cast<int>(rng.Index(3)), rng);
      const double outside = kOutsideDistances[rng.Index(std::size(kOutsideDistances))];
      if (s) c = ThroughCase(v, origin, *s, outside, rng);
    }
    if (c) cases.push_back(std::move(*c));
  }
  EXPECT_EQ(cases.size(), kInputs) << "the construction rejected too many samples";
  return cases;
}

// The sphere mode's volume: radius `radius` around the sample origin.
struct Sphere {
  dvec3 centre;
  double radius;
};

// The far root of |start + t dir - centre| = radius by Newton's iteration from the construction's
// t0 (not the shader's closed form); kept when it leaves the sphere at kMinExitCosine or steeper.
std::optional<Hit> SphereExit(const Sphere& s, dvec3 start, dvec3 dir, double t0) {
  double t = t0;
  for (int i = 0; i < 50; ++i) {
    const dvec3 y = start + t * dir - s.centre;
    t -= (glm::dot(y, y) - s.radius * s.radius) / (2.0 * glm::dot(y, dir));
  }
  const dvec3 hit = start + t * dir;
  if (!std::isfinite(t) || t <= 1e-3 || std::abs(glm::length(hit - s.centre) - s.radius) > kOnPlane) return std::nullopt;
  const double cosine = glm::dot(hit - s.centre, dir) / s.radius;
  if (cosine < kMinExitCosine) return std::nullopt;
  return Hit{hit, cosine};
}

// As PolytopeCases: 30% inside, 25% on the sphere, 45% outside along the radius.
std::vector<Case> SphereCases(const Sphere& s, std::uint32_t seed) {
  Random rng(seed);
  std::vector<Case> cases;
  for (int attempt = 0; cases.size() < kInputs && attempt < 100 * static_cast<int>(kInputs); ++attempt) {
    const int slot = static_cast<int>(cases.size() % 20);
    const dvec3 radial = rng.UnitVector();
    const double depth = slot < 6 ? rng.Uniform(0.25, s.radius) : 0.0;
    const double outside = slot >= 11 ? kOutsideDistances[rng.Index(std::size(kOutsideDistances))] : 0.0;
    const dvec3 x0 = s.centre + radial * (s.radius - depth);
    const dvec3 x = s.centre + rng.UnitVector() * s.radius;
    if (glm::length(0.5 * (x0 + x) - s.centre) > s.radius - 0.1) continue;
    const dvec3 p = x0 + radial * outside;
    Case c{DeviceFloats(p), DeviceFloats((x - x0) * rng.Scale()), dvec3(0.0), 1.0,
           Describe(slot < 6 ? "inside" : "on the sphere", outside)};
    const dvec3 pf(c.p), rf(c.r);
    const double distance = glm::length(pf - s.centre);
    const dvec3 start = distance > s.radius ? s.centre + (pf - s.centre) * (s.radius / distance) : pf;
    const auto hit = SphereExit(s, start, glm::normalize(rf), glm::length(x - x0));
    if (!hit) continue;
    c.truth = hit->point - s.centre;  // the centre is the sample origin
    c.exit_cosine = hit->cosine;
    c.fade = Fade(std::max(distance - s.radius, 0.0));
    cases.push_back(std::move(c));
  }
  EXPECT_EQ(cases.size(), kInputs) << "the construction rejected too many samples";
  return cases;
}

// ---- Concave rooms ----

struct Box {
  dvec3 lo, hi;
};
// A boundary face of a room: the cell face at `at` on `axis`, outward along +-axis, spanning
// [lo, hi] on the other two axes ((axis + 1) % 3, (axis + 2) % 3).
struct Quad {
  int axis = 0;
  double at = 0.0;
  double outward = 1.0;
  dvec2 lo, hi;
};

bool InBoxes(const std::vector<Box>& boxes, dvec3 x) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) {
    return x.x >= b.lo.x && x.x <= b.hi.x && x.y >= b.lo.y && x.y <= b.hi.y && x.z >= b.lo.z && x.z <= b.hi.z;
  });
}

// The boundary of a union of boxes: cut space at every box coordinate, mark the cells inside, and
// keep each cell face between an inside and an outside cell (no internal faces).
std::vector<Quad> BoundaryQuads(const std::vector<Box>& boxes) {
  std::array<std::vector<double>, 3> cuts;
  for (const Box& b : boxes)
    for (int a = 0; a < 3; ++a) cuts[static_cast<std::size_t>(a)].insert(cuts[static_cast<std::size_t>(a)].end(), {b.lo[a], b.hi[a]});
  for (auto& c : cuts) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  const glm::ivec3 cells(static_cast<int>(cuts[0].size()) - 1, static_cast<int>(cuts[1].size()) - 1, static_cast<int>(cuts[2].size()) - 1);
  auto cut = [&](int axis, int i) { return cuts[static_cast<std::size_t>(axis)][static_cast<std::size_t>(i)]; };
  auto inside = [&](glm::ivec3 cell) {
    dvec3 centre;
    for (int a = 0; a < 3; ++a) {
      if (cell[a] < 0 || cell[a] >= cells[a]) return false;
      centre[a] = 0.5 * (cut(a, cell[a]) + cut(a, cell[a] + 1));
    }
    return InBoxes(boxes, centre);
  };
  std::vector<Quad> quads;
  glm::ivec3 cell;
  for (cell.x = 0; cell.x < cells.x; ++cell.x)
    for (cell.y = 0; cell.y < cells.y; ++cell.y)
      for (cell.z = 0; cell.z < cells.z; ++cell.z) {
        if (!inside(cell)) continue;
        for (int a = 0; a < 3; ++a)
          for (int side : {-1, 1}) {
            glm::ivec3 next = cell;
            next[a] += side;
            if (inside(next)) continue;
            const int u = (a + 1) % 3, v = (a + 2) % 3;
            quads.push_back({a, cut(a, cell[a] + (side > 0 ? 1 : 0)), static_cast<double>(side), {cut(u, cell[u]), cut(v, cell[v])},
                             {cut(u, cell[u] + 1), cut(v, cell[v] + 1)}});
          }
      }
  return quads;
}

dvec3 QuadPoint(const Quad& q, double s, double t) {
  dvec3 x;
  x[q.axis] = q.at;
  x[(q.axis + 1) % 3] = glm::mix(q.lo.x, q.hi.x, s);
  x[(q.axis + 2) % 3] = glm::mix(q.lo.y, q.hi.y, t);
  return x;
}

// A room: boxes in its own frame (a prism: one floor and ceiling height), placed in the world by
// `at` (a shift and a rotation about z, so walls stay vertical); its sample origin (world, float),
// its boundary, and its convex hull (the footprint's hull polygon, listed by hand, extruded).
struct Room {
  std::string name;
  std::vector<Box> boxes;  // local
  Placement at;
  dvec3 origin;
  std::vector<Quad> quads;                      // local
  std::vector<std::array<dvec3, 3>> triangles;  // world
  Polytope hull;                                // world

  bool Inside(dvec3 world, double margin) const {
    // The cube of half-size `margin` is inside when its corners are: cells are far larger than it,
    // so every cell it touches holds one of its corners.
    const dvec3 x = at.LocalPoint(world);
    for (int k = 0; k < 8; ++k)
      if (!InBoxes(boxes, x + margin * dvec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1))) return false;
    return true;
  }
  double DistanceOutside(dvec3 world) const {  // 0 inside
    const dvec3 x = at.LocalPoint(world);
    double best = std::numeric_limits<double>::max();
    for (const Box& b : boxes) best = std::min(best, glm::length(glm::max(glm::max(b.lo - x, x - b.hi), dvec3(0.0))));
    return best;
  }
};

Room MakeRoom(std::string name, std::vector<Box> boxes, const std::vector<dvec2>& hull_polygon, dvec3 origin, const Placement& at) {
  Room room{std::move(name), std::move(boxes), at, origin, {}, {}, {}};
  room.quads = BoundaryQuads(room.boxes);
  for (const Quad& q : room.quads) {
    const dvec3 a = at.Point(QuadPoint(q, 0, 0)), b = at.Point(QuadPoint(q, 1, 0)), c = at.Point(QuadPoint(q, 1, 1)),
                d = at.Point(QuadPoint(q, 0, 1));
    room.triangles.push_back({a, b, c});
    room.triangles.push_back({a, c, d});
  }
  room.hull = Prism(hull_polygon, room.boxes[0].lo.z, room.boxes[0].hi.z, at);
  return room;
}

// Embree over the room's triangles, relative to the sample origin (in float: exact for the rooms
// that are only shifted, whose coordinates are multiples of 1/4 within 2^14 of it).
class RoomTracer {
 public:
  explicit RoomTracer(const Room& room) : room_(room), tracer_(Relative(room)) {}

  // The first boundary hit along the ray from `start` (unit `dir`): Embree's, at t > 1e-3 (the
  // shader's tmin skips the face the ray starts on), its float distance refined on the exact
  // plane of the face it hit. `lift` moves the ray Embree traces (rays in the floor plane: Embree
  // does not define a hit on a triangle the ray lies in, and walls are vertical, so the lifted
  // ray meets them at the same distance). nullopt when the ray escapes, meets a face closer than
  // 0.05 or grazes the face it hits.
  std::optional<Hit> FirstHit(dvec3 start, dvec3 dir, dvec3 lift = dvec3(0.0)) const {
    const auto t = tracer_.Intersect(start + lift - room_.origin, dir, 1e-3);
    if (!t || *t < 0.05) return std::nullopt;
    // The exact faces are axis-aligned in the room's frame.
    const dvec3 s = room_.at.LocalPoint(start), d = room_.at.LocalDirection(dir);
    double best = std::numeric_limits<double>::max();
    const Quad* hit = nullptr;
    for (const Quad& q : room_.quads) {
      if (std::abs(d[q.axis]) < 1e-12) continue;
      const double tq = (q.at - s[q.axis]) / d[q.axis];
      const dvec3 x = s + tq * d;
      const int u = (q.axis + 1) % 3, v = (q.axis + 2) % 3;
      const bool on = x[u] >= q.lo.x - 1e-6 && x[u] <= q.hi.x + 1e-6 && x[v] >= q.lo.y - 1e-6 && x[v] <= q.hi.y + 1e-6;
      if (on && std::abs(tq - *t) < 1e-3 + 1e-5 * *t && tq < best) best = tq, hit = &q;
    }
    if (hit == nullptr || std::abs(d[hit->axis]) < kMinExitCosine) return std::nullopt;
    return Hit{start + best * dir, std::abs(d[hit->axis])};
  }

  // Whether the ray from `start` grazes a face through it: a float error e in the start decides
  // whether it crosses that face (at e / |cos| along the ray, beyond the shader's tmin once |cos| is
  // small), so the input has no stable answer; such inputs are left out as grazing exits are. A
  // ray exactly in the face's plane (along the floor) is not grazing: the shader skips the face.
  bool GrazesAtStart(dvec3 start, dvec3 dir) const {
    const dvec3 s = room_.at.LocalPoint(start), d = room_.at.LocalDirection(dir);
    for (const Quad& q : room_.quads) {
      const int u = (q.axis + 1) % 3, v = (q.axis + 2) % 3;
      const bool through = std::abs(s[q.axis] - q.at) < 1e-3 && s[u] >= q.lo.x - 1e-3 && s[u] <= q.hi.x + 1e-3 &&
                           s[v] >= q.lo.y - 1e-3 && s[v] <= q.hi.y + 1e-3;
      if (through && d[q.axis] != 0.0 && std::abs(d[q.axis]) < kMinExitCosine) return true;
    }
    return false;
  }

 private:
  static std::vector<std::array<glm::vec3, 3>> Relative(const Room& room) {
    std::vector<std::array<glm::vec3, 3>> out;
    for (const auto& t : room.triangles) out.push_back({glm::vec3(t[0] - room.origin), glm::vec3(t[1] - room.origin), glm::vec3(t[2] - room.origin)});
    return out;
  }
  const Room& room_;
  RayTracer tracer_;
};

dvec3 InRoom(const Room& room, Random& rng) {
  for (;;) {
    const Box& b = room.boxes[rng.Index(room.boxes.size())];
    const double x = rng.Uniform(b.lo.x, b.hi.x);
    const double y = rng.Uniform(b.lo.y, b.hi.y);
    const double z = rng.Uniform(b.lo.z, b.hi.z);
    if (room.Inside(room.at.Point({x, y, z}), 0.5)) return room.at.Point({x, y, z});
  }
}

// The truth for the float inputs (as TruthForFloats): the start is the float position clamped
// onto the hull (not clamped inside it), the hit Embree's first from there.
std::optional<Case> RoomTruth(const Room& room, const RoomTracer& tracer, dvec3 p, dvec3 r, dvec3 x0, std::string kind,
                              dvec3 lift = dvec3(0.0)) {
  Case c{DeviceFloats(p), DeviceFloats(r), dvec3(0.0), 1.0, std::move(kind)};
  const dvec3 pf(c.p), rf(c.r);
  const dvec3 start = Nearest(room.hull, pf);
  if (glm::length(start - x0) > glm::length(pf - p) + 1e-6) {
    ADD_FAILURE() << "truth: " << room.name << " " << c.kind << ": the hull's nearest point of the float position is "
                  << glm::length(start - x0) << " from the construction's, more than the rounding " << glm::length(pf - p);
    return std::nullopt;
  }
  if (tracer.GrazesAtStart(start, glm::normalize(rf))) return std::nullopt;
  const auto hit = tracer.FirstHit(start, glm::normalize(rf), lift);
  if (!hit) return std::nullopt;
  c.truth = hit->point - room.origin;
  c.exit_cosine = hit->cosine;
  c.fade = Fade(glm::length(pf - start));
  return c;
}

std::optional<Case> RoomCase(const Room& room, const RoomTracer& tracer, int slot, Random& rng) {
  if (slot < 6) {  // strictly inside; half the rays aimed into another part of the room, across it
    const dvec3 p = InRoom(room, rng);
    const dvec3 r = slot < 3 ? rng.UnitVector() : InRoom(room, rng) - p;
    const double scale = rng.Scale();
    return RoomTruth(room, tracer, p, r * scale, p, "inside");
  }
  if (slot < 9) {  // on a face, into the room
    const Quad& q = room.quads[rng.Index(room.quads.size())];
    const double s = rng.Uniform(0.02, 0.98);
    const double t = rng.Uniform(0.02, 0.98);
    const dvec3 x0 = room.at.Point(QuadPoint(q, s, t));
    dvec3 r = rng.UnitVector();
    if (r[q.axis] * q.outward > -0.05) r[q.axis] = -q.outward * std::max(0.05, std::abs(r[q.axis]));
    return RoomTruth(room, tracer, x0, room.at.Direction(r) * rng.Scale(), x0, "on a face");
  }
  if (slot == 9) {  // along the floor towards a wall
    std::vector<const Quad*> floors;
    for (const Quad& q : room.quads)
      if (q.axis == 2 && q.outward < 0) floors.push_back(&q);
    const Quad& q = *floors[rng.Index(floors.size())];
    const double s = rng.Uniform(0.02, 0.98);
    const double t = rng.Uniform(0.02, 0.98);
    const double a = rng.Uniform(0.0, 2 * std::numbers::pi);
    const dvec3 x0 = room.at.Point(QuadPoint(q, s, t));
    return RoomTruth(room, tracer, x0, dvec3(std::cos(a), std::sin(a), 0.0) * rng.Scale(), x0, "along the floor", {0, 0, 1});
  }
  if (slot < 12) {  // outside the room, inside its hull (the notch): not clamped, fade 1
    const dvec3 near = InRoom(room, rng);
    const dvec3 away = rng.UnitVector();
    const dvec3 p = near + away * rng.Uniform(0.0, 300.0);
    if (room.DistanceOutside(p) < 0.5 || Depth(room.hull, p) < 0.5) return std::nullopt;
    const dvec3 r = rng.UnitVector();
    return RoomTruth(room, tracer, p, r * rng.Scale(), p, "in the hull, outside the room");
  }
  // Outside the hull: the normal-cone construction on the hull, the ray aimed into the room.
  const auto s = RandomStart(room.hull, 1 + static_cast<int>(rng.Index(3)), rng);
  if (!s) return std::nullopt;
  const double outside = kOutsideDistances[rng.Index(std::size(kOutsideDistances))];
  const dvec3 p = s->x + s->normal * outside;
  const dvec3 target = InRoom(room, rng);
  return RoomTruth(room, tracer, p, (target - s->x) * rng.Scale(), s->x, Describe("hull " + s->kind, outside));
}

// 30% inside, 15% on faces, 5% along the floor, 10% in the notch, 40% outside the hull.
std::vector<Case> RoomCases(const Room& room, std::uint32_t seed) {
  const RoomTracer tracer(room);
  Random rng(seed);
  std::vector<Case> cases;
  for (int attempt = 0; cases.size() < kInputs && attempt < 100 * static_cast<int>(kInputs); ++attempt) {
    auto c = RoomCase(room, tracer, static_cast<int>(cases.size() % 20), rng);
    if (c) cases.push_back(std::move(*c));
  }
  EXPECT_EQ(cases.size(), kInputs) << room.name << ": the construction rejected too many samples";
  return cases;
}

// ---- Device ----

// The shipped lookup, one input per pixel. MODE, P9_MAX_PLANES and P9_MAX_TRIANGLES are defines.
constexpr const char* kLookupPs = R"(#version 450
#include "common/ps_constants.inc"
#define P9_PARALLAX_GEOMETRY
#include "common/parallax_correct.inc"
layout(binding = 5) uniform sampler2D GeometrySampler;
#include "common/envmap_lookup.inc"
layout(binding = 0) uniform sampler2D Positions;
layout(binding = 1) uniform sampler2D Reflections;
layout(location = 0) out vec4 o_lookup;
void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  o_lookup = p9EnvmapLookup(texelFetch(Positions, texel, 0).xyz, texelFetch(Reflections, texel, 0).xyz);
}
)";

// What the device gets for one volume: the cubemap's parallax parameters and geometry texture.
struct DeviceVolume {
  std::string name;
  CubemapParallaxParams params;
  std::optional<GeometryTexture> geometry;
  // How far the volume the device gets (float rows, planes, vertices) is from the truth's, in
  // world units at the truth's vertices: part of every input's bound (Bound).
  double storage_error = 0.0;
};

[[nodiscard]] std::optional<GeometryTexture> Pack(const std::vector<GeometryRowInput>& rows) {
  GeometryPackResult packed = PackGeometry(rows);
  for (const std::string& e : packed.errors) ADD_FAILURE() << "PackGeometry: " << e;
  return packed.texture;
}

GeometryRowInput PlaneRow(const Polytope& v, dvec3 origin) {
  GeometryRowInput row;
  row.origin = origin;
  row.kind = GeometryKind::kConvexPlanes;
  for (const Plane& p : v.planes) row.planes.emplace_back(p.n, p.d);
  return row;
}

// How far the device's volume is from the truth's: the largest displacement of a vertex, each
// intersected from the device's versions of the planes through it (relative to the origin, in
// the truth's order). Faces move by at most this; a vertex where planes meet at an acute angle
// moves by the planes' offsets over the sine of that angle.
double VertexStorageError(const Polytope& truth, const std::vector<Plane>& device, dvec3 origin) {
  double error = 0.0;
  for (std::size_t k = 0; k < truth.vertices.size(); ++k) {
    const auto& through = truth.vertex_planes[k];
    const Plane &a = device[static_cast<std::size_t>(through[0])], &b = device[static_cast<std::size_t>(through[1])],
                &c = device[static_cast<std::size_t>(through[2])];
    const dvec3 x = (a.d * glm::cross(b.n, c.n) + b.d * glm::cross(c.n, a.n) + c.d * glm::cross(a.n, b.n)) / glm::dot(a.n, glm::cross(b.n, c.n));
    error = std::max(error, glm::length(x - (truth.vertices[k] - origin)));
  }
  EXPECT_LT(error, 1e-2) << "the device's planes are not the volume's, in its order";
  return error;
}

// The planes a packed convex row stores (float unit normal, distance from the origin).
std::vector<Plane> PackedPlanes(const GeometryTexture& texture, int row, std::size_t count) {
  std::vector<Plane> planes;
  for (std::size_t i = 0; i < count; ++i) {
    const float* t = texture.Texel(row, P9_GEOMETRY_PLANE_TEXEL(static_cast<int>(i)));
    planes.push_back({dvec3(t[0], t[1], t[2]), t[3]});
  }
  return planes;
}

DeviceVolume ConvexDevice(const std::string& name, const Polytope& v, dvec3 origin) {
  DeviceVolume d{name, {}, Pack({PlaneRow(v, origin)})};
  if (d.geometry) d.storage_error = VertexStorageError(v, PackedPlanes(*d.geometry, 0, v.planes.size()), origin);
  d.params.origin = ExactFloats(origin);
  d.params.mode = ParallaxMode::kConvex;
  d.params.geometry_row = 0;
  d.params.geometry_count = static_cast<int>(v.planes.size());
  return d;
}

DeviceVolume ConcaveDevice(const Room& room) {
  GeometryRowInput triangles;
  triangles.origin = room.origin;
  triangles.kind = GeometryKind::kConcaveTriangles;
  triangles.triangles = room.triangles;
  DeviceVolume d{room.name, {}, Pack({triangles, PlaneRow(room.hull, room.origin)})};
  if (d.geometry) {
    // The vertices' rounding (none for the shifted rooms, exact floats relative to the origin) and
    // the hull's (the clamp).
    for (std::size_t i = 0; i < room.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const float* t = d.geometry->Texel(0, P9_GEOMETRY_TRIANGLE_TEXEL(static_cast<int>(i), k));
        const dvec3 exact = room.triangles[i][static_cast<std::size_t>(k)] - room.origin;
        d.storage_error = std::max(d.storage_error, glm::length(dvec3(t[0], t[1], t[2]) - exact));
      }
    d.storage_error = std::max(d.storage_error, VertexStorageError(room.hull, PackedPlanes(*d.geometry, 1, room.hull.planes.size()), room.origin));
  }
  d.params.origin = ExactFloats(room.origin);
  d.params.mode = ParallaxMode::kConcave;
  d.params.geometry_row = 0;
  d.params.geometry_count = static_cast<int>(room.triangles.size());
  d.params.hull_row = 1;
  d.params.hull_count = static_cast<int>(room.hull.planes.size());
  return d;
}

// c21..c30 from the shipped CPU code, with c26.zw the geometry texture's size (MakeEnvmapParallaxData
// reads it from the ITexture, which this test does not make).
test::PixelConstants Registers(const DeviceVolume& v) {
  EnvmapParallaxData data = MakeEnvmapParallaxData(v.params, nullptr);
  if (v.geometry) {
    const std::size_t c26 = 4 * (26 - kEnvmapParallaxFirstRegister);
    data.registers[c26 + 2] = static_cast<float>(v.geometry->width);
    data.registers[c26 + 3] = static_cast<float>(v.geometry->rows);
  }
  return {kEnvmapParallaxFirstRegister, std::vector<float>(data.registers.begin(), data.registers.end())};
}

// ---- Comparison ----

// Bounds, per input. The shader computes in float (unit roundoff u = 2^-24) relative to the sample
// origin, on coordinates up to L = max(|p - origin|, |hit - origin|). Each position it derives (the
// clamped point, a plane gap, t = gap / dot(n, r), the hit q + r t) is a chain of at most
// kRoundings dependent roundings, each off by u L at most, and the device's volume differs from
// the truth's by its storage error e (DeviceVolume::storage_error: float OBB rows, planes). A
// position error moves the hit by up to 1 / cos(exit angle) = kappa along the ray, so
//   |hit error| <= (kRoundings u L + e) (1 + kappa),
//   angle       <= kOutputRoundings u + |hit error| / |hit - origin|,
//   fade error  <= kOutputRoundings u + (kRoundings u L + e) / 8   (fade = 1 - distance / 8),
// where kOutputRoundings covers the rounding of the normalised reflection and of the output.
// kappa <= 500 (kMinExitCosine) and |hit - origin| >= 20 (every origin is 20 units inside).
constexpr double kUnitRoundoff = 0x1p-24;
constexpr double kRoundings = 8.0;
constexpr double kOutputRoundings = 4.0;

struct Bound {
  double angle;  // radians, between the device's and the truth's direction
  double fade;   // |device - truth|
};

Bound BoundFor(const Case& c, dvec3 origin, double storage_error) {
  const double extent = std::max(glm::length(dvec3(c.p) - origin), glm::length(c.truth));
  const double position = kRoundings * kUnitRoundoff * extent + storage_error;
  const double hit = position * (1.0 + 1.0 / c.exit_cosine);
  return {kOutputRoundings * kUnitRoundoff + hit / glm::length(c.truth), kOutputRoundings * kUnitRoundoff + position / kFadeDistance};
}

// Per-input errors and bounds, over one volume or a mode's volumes together.
struct Errors {
  std::vector<double> angles, fades, angle_bounds, fade_bounds;
  void Add(const Errors& e) {
    auto append = [](std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(angles, e.angles);
    append(fades, e.fades);
    append(angle_bounds, e.angle_bounds);
    append(fade_bounds, e.fade_bounds);
  }
  // The largest error over its bound (> 1: out of bounds; NaN counts as out).
  double WorstRatio(std::size_t i) const {
    const double r = std::max(angles[i] / angle_bounds[i], fades[i] / fade_bounds[i]);
    return std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
  }
};

double Max(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double Percentile(std::vector<double> v, int percent) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() * static_cast<std::size_t>(percent) / 100];
}

void PrintFigures(const std::string& name, const Errors& e) {
  double worst = 0.0;
  for (std::size_t i = 0; i < e.angles.size(); ++i) worst = std::max(worst, e.WorstRatio(i));
  std::cout << std::setprecision(2) << name << ": " << e.angles.size() << " inputs; angle max " << Max(e.angles) << " p99 "
            << Percentile(e.angles, 99) << " rad (bounds " << Percentile(e.angle_bounds, 0) << " .. " << Max(e.angle_bounds)
            << ", median " << Percentile(e.angle_bounds, 50) << "); fade error max " << Max(e.fades) << " p99 "
            << Percentile(e.fades, 99) << " (bounds " << Percentile(e.fade_bounds, 0) << " .. " << Max(e.fade_bounds)
            << "); worst error / bound " << worst << "\n";
}

std::string Vec(dvec3 v) {
  std::ostringstream out;
  out << std::setprecision(9) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

// The inputs out of bounds, worst first.
void ReportWorst(const std::string& name, const std::vector<Case>& cases, const std::vector<glm::vec4>& device, const Errors& e) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (e.WorstRatio(i) > 1.0) order.push_back(i);
  if (order.empty()) return;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return e.WorstRatio(a) > e.WorstRatio(b); });
  std::ostringstream out;
  out << name << ": " << order.size() << " of " << cases.size() << " inputs out of bounds; the worst:\n";
  for (std::size_t k = 0; k < std::min<std::size_t>(8, order.size()); ++k) {
    const std::size_t i = order[k];
    out << "  [" << cases[i].kind << "] p " << Vec(cases[i].p) << " r " << Vec(cases[i].r) << "\n    truth " << Vec(cases[i].truth)
        << " fade " << cases[i].fade << "\n    device " << Vec(dvec3(device[i])) << " fade " << device[i].w << "\n    angle "
        << e.angles[i] << " rad (bound " << e.angle_bounds[i] << "), fade error " << e.fades[i] << " (bound " << e.fade_bounds[i]
        << ")\n";
  }
  ADD_FAILURE() << out.str();
}

// Compares one volume's inputs, prints its figures and, out of bounds, its worst inputs.
Errors Compare(const std::string& name, const DeviceVolume& v, const std::vector<Case>& cases, const std::vector<glm::vec4>& device) {
  Errors e;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    e.angles.push_back(Angle(dvec3(device[i]), cases[i].truth));
    e.fades.push_back(std::abs(static_cast<double>(device[i].w) - cases[i].fade));
    const Bound b = BoundFor(cases[i], dvec3(v.params.origin), v.storage_error);
    e.angle_bounds.push_back(b.angle);
    e.fade_bounds.push_back(b.fade);
  }
  PrintFigures(name, e);
  ReportWorst(name, cases, device, e);
  return e;
}

class ParallaxTruth : public test::DeviceTest {
 protected:
  // The lookup for `mode`, compiled once per test.
  ShaderHandle Lookup(ParallaxMode mode) {
    return PixelShader(std::string("truth_") + std::string(ParallaxModeName(mode)), kLookupPs,
                       {{"MODE", std::to_string(static_cast<int>(mode))}, {"P9_MAX_PLANES", "16"}, {"P9_MAX_TRIANGLES", "64"}});
  }

  std::vector<glm::vec4> Run(ShaderHandle ps, const DeviceVolume& v, const std::vector<Case>& cases) {
    std::vector<glm::vec3> positions, reflections;
    for (const Case& c : cases) positions.push_back(c.p), reflections.push_back(c.r);
    std::vector<test::FloatTextureInput> textures = {{SHADER_SAMPLER0, kSide, kSide, test::Texels(positions)},
                                                     {SHADER_SAMPLER1, kSide, kSide, test::Texels(reflections)}};
    if (v.geometry) textures.push_back({SHADER_SAMPLER5, v.geometry->width, v.geometry->rows, v.geometry->texels});
    return Draw(ps, kSide, kSide, textures, Registers(v));
  }

  // One volume's inputs against their bounds; the errors also go into the mode's figures.
  void Check(ShaderHandle ps, const DeviceVolume& v, const std::vector<Case>& cases) {
    ASSERT_EQ(cases.size(), kInputs);
    const std::string name = std::string(ParallaxModeName(v.params.mode)) + ", " + v.name;
    all_.Add(Compare(name, v, cases, Run(ps, v, cases)));
  }
  void Summary(const std::string& mode) const { PrintFigures(mode + ", every volume", all_); }

 private:
  Errors all_;
};

TEST_F(ParallaxTruth, Sphere) {
  const ShaderHandle ps = Lookup(ParallaxMode::kSphere);
  for (const dvec3 shift : {dvec3(0.0), kMapEdge}) {
    const Sphere s{dvec3(30, -20, 64) + shift, 150.0};
    DeviceVolume v{shift == dvec3(0.0) ? "radius 150" : "radius 150 at the map edge", {}, std::nullopt};
    v.params.origin = ExactFloats(s.centre);
    v.params.mode = ParallaxMode::kSphere;
    v.params.sphere_radius = static_cast<float>(s.radius);
    Check(ps, v, SphereCases(s, 11));
  }
  Summary("sphere");
}

TEST_F(ParallaxTruth, Aabb) {
  const ShaderHandle ps = Lookup(ParallaxMode::kAabb);
  for (const dvec3 shift : {dvec3(0.0), kMapEdge}) {
    const dvec3 lo = dvec3(-200, -100, 0) + shift, hi = dvec3(200, 100, 128) + shift, origin = dvec3(30, -20, 64) + shift;
    DeviceVolume v{shift == dvec3(0.0) ? "400 x 200 x 128" : "400 x 200 x 128 at the map edge", {}, std::nullopt};
    v.params.origin = ExactFloats(origin);
    v.params.mode = ParallaxMode::kAabb;
    v.params.aabb_min = ExactFloats(lo);
    v.params.aabb_max = ExactFloats(hi);
    Check(ps, v, PolytopeCases(AxisBox(lo, hi), origin, 12));
  }
  Summary("aabb");
}

TEST_F(ParallaxTruth, Obb) {
  const ShaderHandle ps = Lookup(ParallaxMode::kObb);
  for (const dvec3 shift : {dvec3(0.0), kMapEdge}) {
    Obb obb;
    obb.at = {dvec3(20, -10, 50) + shift, 35.0, 25.0, 0.0};
    obb.half = dvec3(180, 110, 70);
    const dvec3 origin = glm::round(obb.at.Point({30, -20, 10}) - shift) + shift;  // float-exact
    DeviceVolume v{shift == dvec3(0.0) ? "rotated about z and y, 360 x 220 x 140" : "rotated, at the map edge", {}, std::nullopt};
    v.params.origin = ExactFloats(origin);
    v.params.mode = ParallaxMode::kObb;
    v.params.obb = obb.Rows();
    const auto [planes, rounding] = ObbDevicePlanes(v.params.obb, origin);
    v.storage_error = VertexStorageError(obb.Volume(), planes, origin) + rounding;
    Check(ps, v, PolytopeCases(obb.Volume(), origin, 13));
  }
  Summary("obb");
}

TEST_F(ParallaxTruth, Convex) {
  const ShaderHandle ps = Lookup(ParallaxMode::kConvex);
  struct Named {
    std::string name;
    Polytope volume;
    dvec3 origin;
  };
  auto wedge20 = [](dvec3 shift) {
    Placement at{shift, 15.0, 0.0, 0.0};
    return Named{"20 degree wedge", Prism(Wedge(20, 600), 0, 128, at), glm::round(at.Point({500, 0, 64}) - shift) + shift};
  };
  Placement wedge60{{0, 0, 0}, -30.0, 12.0, 0.0}, pentagon{{40, -30, 20}, 20.0, 25.0, 30.0};
  const std::vector<Named> volumes = {
      wedge20(dvec3(0.0)),
      {"60 degree wedge, tilted", Prism(Wedge(60, 600), -60, 90, wedge60), glm::round(wedge60.Point({300, 0, 10}))},
      {"hexagonal prism", Prism(RegularPolygon(6, 220), -50, 110, {}), dvec3(-30, 25, 40)},
      {"pentagonal prism, rotated about three axes", Prism(RegularPolygon(5, 200), -60, 90, pentagon),
       glm::round(pentagon.Point({20, -15, 10}))},
      {"sheared box (20 and 8 degrees)",
       Parallelepiped({-250, -140, -20}, {420, 0, 0}, 300.0 * dvec3(std::sin(Radians(20)), std::cos(Radians(20)), 0),
                      150.0 * dvec3(std::sin(Radians(8)), 0, std::cos(Radians(8)))),
       dvec3(-20, 10, 55)},
  };
  Named edge = wedge20(kMapEdge);
  edge.name += " at the map edge";
  std::uint32_t seed = 20;
  for (const Named& n : volumes) Check(ps, ConvexDevice(n.name, n.volume, n.origin), PolytopeCases(n.volume, n.origin, seed++));
  Check(ps, ConvexDevice(edge.name, edge.volume, edge.origin), PolytopeCases(edge.volume, edge.origin, seed));
  Summary("convex");
}

TEST_F(ParallaxTruth, Concave) {
  const ShaderHandle ps = Lookup(ParallaxMode::kConcave);
  // L: two 160-wide arms, 400 long; U: three boxes; T: a bar on a stem. Hull polygons by hand.
  const std::vector<Box> l = {{{0, 0, 0}, {400, 160, 128}}, {{0, 0, 0}, {160, 400, 128}}};
  const std::vector<dvec2> l_hull = {{0, 0}, {400, 0}, {400, 160}, {160, 400}, {0, 400}};
  const std::vector<Box> u = {{{0, 0, 0}, {400, 120, 144}}, {{0, 0, 0}, {120, 360, 144}}, {{280, 0, 0}, {400, 360, 144}}};
  const std::vector<dvec2> u_hull = {{0, 0}, {400, 0}, {400, 360}, {0, 360}};
  const Placement turned{{-150, 40, -30}, 33.0, 0.0, 0.0};
  const std::vector<Room> rooms = {
      MakeRoom("L room", l, l_hull, {80, 80, 60}, {}),
      MakeRoom("U room", u, u_hull, {200, 60, 70}, {}),
      MakeRoom("T room", {{{0, 240, 0}, {480, 360, 128}}, {{180, 0, 0}, {300, 240, 128}}},
               {{180, 0}, {300, 0}, {480, 240}, {480, 360}, {0, 360}, {0, 240}}, {240, 300, 64}, {}),
      MakeRoom("U room turned 33 degrees about z", u, u_hull, glm::round(turned.Point({200, 60, 70})), turned),
      MakeRoom("L room at the map edge", l, l_hull, dvec3(80, 80, 60) + kMapEdge, {kMapEdge}),
  };
  std::uint32_t seed = 30;
  for (const Room& room : rooms) {
    EXPECT_EQ(room.hull.vertices.size(), 2 * (room.hull.planes.size() - 2)) << room.name << ": the hull is not a prism";
    Check(ps, ConcaveDevice(room), RoomCases(room, seed++));
  }
  Summary("concave");
}

}  // namespace
}  // namespace p9
