// The double-precision reference on cases with known answers: a box room (centre, off-centre,
// corners, faces, rays parallel to faces) in every box-capable mode, a sphere, far from the world
// origin, the edge fade, a turned box (IntersectLineObb) and an L room (IntersectRayTriangles),
// and the dissertation prototype's plane choice against the fixed one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "mathlib/parallax.h"

namespace p9 {
namespace {

using glm::dvec3;

// A 400 x 200 x 128 room, the cubemap at head height off-centre.
const dvec3 kLo(-200, -100, 0), kHi(200, 100, 128), kOrigin(30, -20, 64);

std::vector<RelativePlane> RoomPlanes(dvec3 lo, dvec3 hi, dvec3 origin) {
  std::vector<RelativePlane> planes;
  for (const glm::dvec4& p : BoxPlanes(lo, hi)) planes.push_back(ToRelativePlane(p, origin));
  return planes;
}

std::vector<RelativeTriangle> RoomTriangles(dvec3 lo, dvec3 hi, dvec3 origin) {
  auto corner = [&](int i) { return dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z) - origin; };
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  std::vector<RelativeTriangle> triangles;
  for (const auto& f : faces) {
    triangles.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
    triangles.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
  }
  return triangles;
}

// The exact answer for a point inside the room: exit point of the ray - origin.
dvec3 Exact(dvec3 p, dvec3 r, dvec3 lo = kLo, dvec3 hi = kHi, dvec3 origin = kOrigin) {
  const auto planes = BoxPlanes(lo, hi);
  const auto hit = IntersectLineConvex(p, glm::normalize(r), planes);
  EXPECT_TRUE(hit.has_value());
  return p + glm::normalize(r) * hit->exit - origin;
}

// Every box-capable mode for the room, as (name, result).
std::vector<std::pair<const char*, ParallaxResult>> AllBoxModes(dvec3 p, dvec3 r, dvec3 lo = kLo, dvec3 hi = kHi,
                                                                dvec3 origin = kOrigin) {
  const auto planes = RoomPlanes(lo, hi, origin);
  const auto triangles = RoomTriangles(lo, hi, origin);
  return {{"aabb", CorrectAabb(p, r, origin, lo, hi)},
          {"obb", CorrectObb(p, r, origin, BoxRows(lo, hi))},
          {"convex", CorrectConvex(p, r, origin, planes, ConvexEdges(planes))},
          {"concave", CorrectConcave(p, r, origin, triangles, planes, ConvexEdges(planes))}};
}

void ExpectNear(dvec3 actual, dvec3 expected, double tolerance, const char* what) {
  EXPECT_NEAR(glm::length(actual - expected), 0.0, tolerance)
      << what << ": (" << actual.x << ", " << actual.y << ", " << actual.z << ") vs (" << expected.x << ", " << expected.y
      << ", " << expected.z << ")";
}

TEST(ParallaxReference, NoneIsTheReflection) {
  EXPECT_EQ(CorrectNone(dvec3(1, 2, 3)).direction, dvec3(1, 2, 3));
  EXPECT_EQ(CorrectNone(dvec3(1, 2, 3)).fade, 1.0);
}

TEST(ParallaxReference, BoxRoomFromTheSampleOriginLooksAtTheWalls) {
  // From the origin itself the corrected direction is the wall point straight along the ray.
  const std::array<std::pair<dvec3, dvec3>, 6> cases = {{{{1, 0, 0}, {170, 0, 0}}, {{-1, 0, 0}, {-230, 0, 0}},
                                                         {{0, 1, 0}, {0, 120, 0}}, {{0, -1, 0}, {0, -80, 0}},
                                                         {{0, 0, 1}, {0, 0, 64}}, {{0, 0, -1}, {0, 0, -64}}}};
  for (const auto& [ray, wall] : cases)
    for (const auto& [mode, result] : AllBoxModes(kOrigin, ray)) {
      ExpectNear(result.direction, wall, 1e-9, mode);
      EXPECT_EQ(result.fade, 1.0) << mode;
    }
}

TEST(ParallaxReference, OffCentrePointsMatchTheExactExit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), dir(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const dvec3 p = kLo + (kHi - kLo) * dvec3(unit(rng), unit(rng), unit(rng));
    dvec3 r(dir(rng), dir(rng), dir(rng));
    if (glm::length(r) < 1e-3) continue;
    const dvec3 exact = Exact(p, r);
    for (const auto& [mode, result] : AllBoxModes(p, r)) {
      ExpectNear(result.direction, exact, 1e-8, mode);
      if (HasFailure()) return;
    }
  }
}

// A box turned about two axes and scaled unevenly, as world -> unit rows and as relative planes.
struct TurnedBox {
  dvec3 centre{40, -25, 70}, half{180, 60, 35};
  dvec3 axis[3];
  TurnedBox() {
    const double a = 0.6, b = 0.35;  // about z, then about the turned x
    const dvec3 x(std::cos(a), std::sin(a), 0), y0(-std::sin(a), std::cos(a), 0), z0(0, 0, 1);
    axis[0] = x;
    axis[1] = y0 * std::cos(b) + z0 * std::sin(b);
    axis[2] = -y0 * std::sin(b) + z0 * std::cos(b);
  }
  ObbRows Rows() const {
    ObbRows rows;
    for (int i = 0; i < 3; ++i) {
      const dvec3 r = axis[i] / (2.0 * half[i]);
      rows[static_cast<std::size_t>(i)] = glm::dvec4(r, 0.5 - glm::dot(r, centre));
    }
    return rows;
  }
  std::vector<RelativePlane> Planes(dvec3 origin) const {
    std::vector<RelativePlane> planes;
    for (int i = 0; i < 3; ++i)
      for (double side : {1.0, -1.0}) planes.push_back(ToRelativePlane(glm::dvec4(side * axis[i], side * glm::dot(axis[i], centre) + half[i]), origin));
    return planes;
  }
  dvec3 Inside(std::mt19937& rng) const {
    std::uniform_real_distribution<double> d(-0.999, 0.999);
    return centre + axis[0] * half.x * d(rng) + axis[1] * half.y * d(rng) + axis[2] * half.z * d(rng);
  }
};

TEST(ParallaxReference, TurnedBoxMatchesTheExactObbExit) {
  // IntersectLineObb on rows that are not diagonal (turned about two axes, uneven scale), against
  // CorrectObb and CorrectConvex from points inside: the two exits agree with the exact one.
  const TurnedBox box;
  const dvec3 origin = box.centre + dvec3(10, 5, -3);
  const auto planes = box.Planes(origin);
  const auto edges = ConvexEdges(planes);
  EXPECT_EQ(edges.size(), 12u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const dvec3 p = box.Inside(rng), r(d(rng), d(rng), d(rng));
    if (glm::length(r) < 1e-3) continue;
    const auto hit = IntersectLineObb(p, glm::normalize(r), box.Rows());
    ASSERT_TRUE(hit.has_value());
    const dvec3 exact = p + glm::normalize(r) * hit->exit - origin;
    ExpectNear(CorrectObb(p, r, origin, box.Rows()).direction, exact, 1e-8, "obb");
    ExpectNear(CorrectConvex(p, r, origin, planes, edges).direction, exact, 1e-8, "convex");
    if (HasFailure()) return;
  }
}

TEST(ParallaxReference, LRoomMatchesTheExactTriangleHit) {
  // An L room (the box minus its +x +y quarter): a ray from one arm can cross the notch's walls,
  // so the nearest of several hits matters. IntersectRayTriangles (plane, then exact barycentrics)
  // against CorrectConcave from points inside either arm.
  const dvec3 origin(-100, -40, 60);
  std::vector<RelativeTriangle> tris;
  auto quad = [&](dvec3 a, dvec3 b, dvec3 c, dvec3 e) {
    tris.push_back({a - origin, b - origin, c - origin});
    tris.push_back({a - origin, c - origin, e - origin});
  };
  const double xs[3] = {-200, 0, 200}, ys[3] = {-100, 0, 100};
  for (double z : {0.0, 128.0}) {
    quad({xs[0], ys[0], z}, {xs[2], ys[0], z}, {xs[2], ys[1], z}, {xs[0], ys[1], z});
    quad({xs[0], ys[1], z}, {xs[1], ys[1], z}, {xs[1], ys[2], z}, {xs[0], ys[2], z});
  }
  const double outline[6][2] = {{xs[0], ys[0]}, {xs[2], ys[0]}, {xs[2], ys[1]}, {xs[1], ys[1]}, {xs[1], ys[2]}, {xs[0], ys[2]}};
  for (int i = 0; i < 6; ++i) {
    const auto& a = outline[i];
    const auto& b = outline[(i + 1) % 6];
    quad({a[0], a[1], 0}, {b[0], b[1], 0}, {b[0], b[1], 128}, {a[0], a[1], 128});
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-199, 199), y(-99, 99), z(1, 127), d(-1.0, 1.0);
  int several = 0;
  for (int i = 0; i < 2000; ++i) {
    const dvec3 p(x(rng), y(rng), z(rng));
    if (p.x > 0 && p.y > 0) continue;  // the notch is outside the room
    const dvec3 r = dvec3(d(rng), d(rng), d(rng));
    if (glm::length(r) < 1e-3) continue;
    const dvec3 q = p - origin, u = glm::normalize(r);
    const auto t = IntersectRayTriangles(q, u, tris, 1e-3 + 1e-5 * (std::abs(q.x) + std::abs(q.y) + std::abs(q.z)));
    ASSERT_TRUE(t.has_value());
    // A ray whose line crosses the notch's walls has hits beyond the first.
    if (IntersectRayTriangles(q, u, tris, *t + 1e-6)) ++several;
    ExpectNear(CorrectConcave(p, r, origin, tris).direction, q + u * *t, 1e-7, "concave");
    if (HasFailure()) return;
  }
  EXPECT_GT(several, 20);  // the case the nearest-hit choice decides (37 of ~1500 here)
}

TEST(ParallaxReference, CornersEdgesAndFaces) {
  // A point in a corner looking out: the exit is the corner itself (t = 0).
  for (const auto& [mode, result] : AllBoxModes(kHi, dvec3(1, 1, 1))) {
    if (std::string(mode) == "concave") continue;  // concave skips hits at t <= tmin: no hit
    ExpectNear(result.direction, kHi - kOrigin, 1e-9, mode);
  }
  // From a corner into the room along the diagonal: the opposite corner.
  for (const auto& [mode, result] : AllBoxModes(kHi, kLo - kHi)) ExpectNear(result.direction, kLo - kOrigin, 1e-8, mode);
  // From the middle of an edge, along the edge: the corner it runs into.
  const dvec3 edge(0, kHi.y, kHi.z);
  for (const auto& [mode, result] : AllBoxModes(edge, dvec3(1, 0, 0))) ExpectNear(result.direction, kHi - kOrigin, 1e-8, mode);
  // A floor point reflecting up and sideways (a mirror floor).
  const dvec3 floor(-50, 40, 0);
  for (const auto& [mode, result] : AllBoxModes(floor, dvec3(0.3, -0.2, 1))) ExpectNear(result.direction, Exact(floor, dvec3(0.3, -0.2, 1)), 1e-8, mode);
}

TEST(ParallaxReference, RaysParallelToFacesStayFinite) {
  // Exactly parallel to the floor, walls and ceiling from points on them; also nearly parallel.
  const std::array<dvec3, 4> points = {dvec3(10, 10, 0), dvec3(10, kHi.y, 50), kLo, dvec3(kHi.x, 0, kHi.z)};
  const std::array<dvec3, 6> rays = {dvec3(1, 0, 0), dvec3(0, -1, 0), dvec3(1, 1e-12, 0), dvec3(1, 0, -1e-30),
                                     dvec3(0, 0, 1), dvec3(1e-20, 1e-20, 1)};
  for (const dvec3& p : points)
    for (const dvec3& r : rays)
      for (const auto& [mode, result] : AllBoxModes(p, r)) {
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(result.direction[c])) << mode;
        // Inside or on the room: the hit lies on the room's boundary (within rounding), or is the
        // far point of a concave miss.
        const dvec3 hit = result.direction + kOrigin;
        if (glm::length(result.direction) < kParallaxFar / 2) {
          EXPECT_TRUE(glm::all(glm::greaterThanEqual(hit, kLo - 1e-6)) && glm::all(glm::lessThanEqual(hit, kHi + 1e-6))) << mode;
        }
      }
  // Along the floor from a floor point: the wall straight ahead.
  for (const auto& [mode, result] : AllBoxModes(dvec3(10, 10, 0), dvec3(1, 0, 0))) {
    if (std::string(mode) == "concave") continue;  // grazing the floor's own triangles: tested on the device grid
    ExpectNear(result.direction, dvec3(kHi.x, 10, 0) - kOrigin, 1e-8, mode);
  }
}

TEST(ParallaxReference, SphereRadiusAroundTheOrigin) {
  const dvec3 origin(1000, -2000, 300);
  // From the centre: radius along the ray.
  ExpectNear(CorrectSphere(origin, dvec3(0, 3, 4), origin, 100).direction, dvec3(0, 60, 80), 1e-9, "centre");
  // Off-centre: the exact far root.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const dvec3 p = origin + 57.0 * dvec3(d(rng), d(rng), d(rng));
    const dvec3 r = glm::normalize(dvec3(d(rng), d(rng), d(rng)));
    const auto hit = IntersectLineSphere(p, r, origin, 100);
    ASSERT_TRUE(hit);
    ExpectNear(CorrectSphere(p, r, origin, 100).direction, p + r * hit->exit - origin, 1e-9, "sphere");
    EXPECT_NEAR(glm::length(CorrectSphere(p, r, origin, 100).direction), 100.0, 1e-9);
  }
  // Outside: clamped onto the sphere, faded over the fade distance.
  const ParallaxResult outside = CorrectSphere(origin + dvec3(104, 0, 0), dvec3(-1, 0, 0), origin, 100, 8);
  ExpectNear(outside.direction, dvec3(-100, 0, 0), 1e-9, "outside");
  EXPECT_NEAR(outside.fade, 0.5, 1e-12);
}

TEST(ParallaxReference, FarFromTheWorldOriginGivesTheSameDirections) {
  const dvec3 shift(16000.25, -15999.75, 16383.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), d(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const dvec3 p = kLo + (kHi - kLo) * dvec3(unit(rng), unit(rng), unit(rng));
    const dvec3 r(d(rng), d(rng), d(rng));
    const auto here = AllBoxModes(p, r), there = AllBoxModes(p + shift, r, kLo + shift, kHi + shift, kOrigin + shift);
    for (std::size_t m = 0; m < here.size(); ++m) ExpectNear(there[m].second.direction, here[m].second.direction, 1e-7, here[m].first);
  }
}

TEST(ParallaxReference, PositionsOutsideAreClampedAndFaded) {
  // 2 units outside the +x wall, 6 outside the floor: fade over 8 units from the distance sqrt(40).
  const dvec3 p(kHi.x + 2, 0, -6);
  for (const auto& [mode, result] : AllBoxModes(p, dvec3(-1, 0.5, 1))) {
    if (std::string(mode) == "concave") continue;  // no clamp
    EXPECT_NEAR(result.fade, 1.0 - std::sqrt(40.0) / 8.0, 1e-12) << mode;
    ExpectNear(result.direction, Exact(dvec3(kHi.x, 0, 0), dvec3(-1, 0.5, 1)), 1e-8, mode);
  }
  EXPECT_EQ(CorrectAabb(kHi + 100.0, dvec3(1, 0, 0), kOrigin, kLo, kHi).fade, 0.0);
}

// ---- The dissertation's prototype plane choice against the fixed one ----

TEST(ParallaxPrototype, AgreesInsideWhenNormalsPointOut) {
  // Honest baseline: inside the volume with outward normals every plane the prototype keeps lies
  // ahead (s > 0), so its nearest hit is the exit.
  const auto planes = RoomPlanes(kLo, kHi, kOrigin);
  const std::vector<glm::dvec4> relative(planes.begin(), planes.end());
  const dvec3 p(-50, 40, 10), r(0.3, -0.2, 1);
  const ParallaxResult proto = CorrectConvexPrototype(p - kOrigin, r, dvec3(0.0), relative);
  ExpectNear(proto.direction, Exact(p, r), 1e-8, "prototype");
}

TEST(ParallaxPrototype, PicksAPlaneBehindThePoint) {
  // A prop 1 unit outside the +x wall, its reflection heading out and along the wall. The
  // prototype's s for the +x wall is -1 / 0.05 = -20: that hit lies behind the point, 20 units
  // away, and beats the +y wall 100 units ahead. The fixed function clamps onto the wall and
  // leaves through it there (t = 0).
  const auto planes = RoomPlanes(kLo, kHi, kOrigin);
  const std::vector<glm::dvec4> relative(planes.begin(), planes.end());
  const dvec3 p(kHi.x + 1, 0, 64), r = glm::normalize(dvec3(0.05, 1, 0));
  const dvec3 truth = dvec3(kHi.x, 0, 64) - kOrigin;  // the clamped point's exit
  const ParallaxResult proto = CorrectConvexPrototype(p - kOrigin, r, dvec3(0.0), relative);
  const ParallaxResult fixed = CorrectConvex(p, r, kOrigin, planes, ConvexEdges(planes));
  ExpectNear(fixed.direction, truth, 1e-9, "fixed");
  EXPECT_GT(glm::length(proto.direction - truth), 19.0);
  EXPECT_GT(AngleBetween(proto.direction, truth), 0.1);  // ~0.12 rad from the sample at (30, -20, 64)
}

TEST(ParallaxPrototype, InwardNormalsMakeItPickEntryPlanes) {
  // The same room with the planes' orientation reversed (normals into the room, which the
  // dissertation's compile step does not specify): the facing test keeps exactly the planes the
  // ray ENTERS through, all behind the point, and the nearest of those wins. The fixed function
  // is written for texturepack's outward planes; the exit is unchanged by who stores them.
  std::vector<glm::dvec4> inward;
  for (const RelativePlane& plane : RoomPlanes(kLo, kHi, kOrigin)) inward.push_back(-plane);
  const dvec3 p(-50, 40, 10), r(0.3, -0.2, 1);
  const ParallaxResult proto = CorrectConvexPrototype(p - kOrigin, r, dvec3(0.0), inward);
  const dvec3 truth = Exact(p, r);
  // The floor (z = 0) is 10 units behind along the ray; the ceiling 118 ahead is the exit.
  ExpectNear(proto.direction, p - r * (10.0 / r.z) - kOrigin, 1e-9, "prototype");
  EXPECT_GT(AngleBetween(proto.direction, truth), 1.0);
  const auto room = RoomPlanes(kLo, kHi, kOrigin);
  ExpectNear(CorrectConvex(p, r, kOrigin, room, ConvexEdges(room)).direction, truth, 1e-8, "fixed");
}

TEST(ParallaxReference, AngleBetween) {
  EXPECT_NEAR(AngleBetween(dvec3(1, 0, 0), dvec3(0, 1, 0)), M_PI / 2, 1e-15);
  EXPECT_NEAR(AngleBetween(dvec3(1, 0, 0), dvec3(1, 1e-9, 0)), 1e-9, 1e-20);
  EXPECT_EQ(AngleBetween(dvec3(0.0), dvec3(1, 0, 0)), 0.0);
}

}  // namespace
}  // namespace p9
