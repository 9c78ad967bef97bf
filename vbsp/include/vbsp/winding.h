// Convex polygons on a plane, clipped the way vbsp builds brush faces (mathlib's polylib:
// BaseWindingForPlane + ClipWindingEpsilon), in double precision.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace p9 {

// Source's map limit (MAX_COORD_INTEGER): coordinates must stay within ±16384.
inline constexpr double kMaxMapCoord = 16384.0;
// vbsp's clipping epsilon (ON_EPSILON).
inline constexpr double kClipEpsilon = 0.01;

struct Plane {
  glm::dvec3 normal{0.0};
  double dist = 0;  // dot(normal, p) == dist on the plane; the brush is where dot(n, p) <= dist
};

using Winding = std::vector<glm::dvec3>;

// vbsp's plane from three side points: normal = normalize((p0 - p1) x (p2 - p1)). Returns false
// (and leaves `out` alone) for collinear or coincident points.
[[nodiscard]] bool PlaneFromPoints(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, Plane& out);

// A square on `plane`, far larger than the map (vbsp's BaseWindingForPlane), clockwise seen from
// the front (the side the normal points to).
Winding BaseWindingForPlane(const Plane& plane);

// Keeps the part of `winding` behind `plane` (dot(n, p) - dist <= epsilon); points within epsilon
// count as on the plane. An empty result means nothing was left.
Winding ClipWinding(const Winding& winding, const Plane& plane, double epsilon = kClipEpsilon);

double WindingArea(const Winding& winding);

}  // namespace p9
