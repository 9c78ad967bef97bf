#include "vbsp/winding.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// Half the base winding's size: larger than any map diagonal (vbsp uses MAX_TRACE_LENGTH).
constexpr double kBaseWindingSize = kMaxMapCoord * 8.0;

enum Side { kFront, kBack, kOn };

}  // namespace

bool PlaneFromPoints(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, Plane& out) {
  const glm::dvec3 normal = glm::cross(p0 - p1, p2 - p1);
  const double length = glm::length(normal);
  if (!(length > 1e-9)) return false;
  out.normal = normal / length;
  out.dist = glm::dot(out.normal, p0);
  return true;
}

Winding BaseWindingForPlane(const Plane& plane) {
  // The axis the normal is most along picks an "up" vector not parallel to it.
  const glm::dvec3 n = plane.normal;
  const glm::dvec3 a = glm::abs(n);
  glm::dvec3 up = (a.z >= a.x && a.z >= a.y) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
  up = glm::normalize(up - n * glm::dot(up, n)) * kBaseWindingSize;
  const glm::dvec3 right = glm::cross(up, n);
  const glm::dvec3 origin = n * plane.dist;
  return {origin - right + up, origin + right + up, origin + right - up, origin - right - up};
}

Winding ClipWinding(const Winding& winding, const Plane& plane, double epsilon) {
  const std::size_t count = winding.size();
  std::vector<double> dists(count);
  std::vector<Side> sides(count);
  bool any_front = false, any_back = false;
  for (std::size_t i = 0; i < count; ++i) {
    dists[i] = glm::dot(winding[i], plane.normal) - plane.dist;
    sides[i] = dists[i] > epsilon ? kFront : dists[i] < -epsilon ? kBack : kOn;
    any_front = any_front || sides[i] == kFront;
    any_back = any_back || sides[i] == kBack;
  }
  if (!any_front) return winding;  // entirely behind or on the plane
  if (!any_back) return {};        // entirely in front: clipped away
  Winding out;
  out.reserve(count + 4);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3& p = winding[i];
    if (sides[i] != kFront) out.push_back(p);
    const std::size_t next = (i + 1) % count;
    if (sides[i] == kOn || sides[next] == kOn || sides[next] == sides[i]) continue;
    // The edge crosses the plane: add the intersection, exact on axis-aligned planes (as vbsp).
    const double t = dists[i] / (dists[i] - dists[next]);
    glm::dvec3 mid = p + (winding[next] - p) * t;
    for (int k = 0; k < 3; ++k) {
      if (plane.normal[k] == 1.0) mid[k] = plane.dist;
      else if (plane.normal[k] == -1.0) mid[k] = -plane.dist;
    }
    out.push_back(mid);
  }
  return out.size() >= 3 ? out : Winding{};
}

double WindingArea(const Winding& winding) {
  glm::dvec3 total(0.0);
  for (std::size_t i = 2; i < winding.size(); ++i) total += glm::cross(winding[i - 1] - winding[0], winding[i] - winding[0]);
  return 0.5 * glm::length(total);
}

}  // namespace p9
