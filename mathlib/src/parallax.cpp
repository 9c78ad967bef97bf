#include "mathlib/parallax.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// parallax_correct.inc's p9ParallaxDirection.
glm::dvec3 Direction(glm::dvec3 v) { return v / std::sqrt(std::max(glm::dot(v, v), 1.0e-18)); }

// Per axis: distance to the face the ray leaves through / |ray component| (guarded), the nearest.
double NearestSlabExit(glm::dvec3 gap_neg, glm::dvec3 gap_pos, glm::dvec3 ray) {
  double t = kParallaxFar;
  for (glm::length_t i = 0; i < 3; ++i) {
    const double gap = ray[i] >= 0.0 ? gap_pos[i] : gap_neg[i];
    if (std::abs(ray[i]) > kParallaxEpsilon) t = std::min(t, std::max(gap, 0.0) / std::abs(ray[i]));
  }
  return t;
}

// Cyrus–Beck over slabs lo_i <= dot(a_i, p) + b_i <= hi_i expressed as planes.
std::optional<RayInterval> Clip(glm::dvec3 start, glm::dvec3 dir, std::span<const glm::dvec4> planes) {
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  for (const glm::dvec4& plane : planes) {
    const glm::dvec3 n(plane);
    const double along = glm::dot(n, dir);
    const double gap = plane.w - glm::dot(n, start);  // >= 0: start is inside this plane
    if (along == 0.0) {
      if (gap < 0.0) return std::nullopt;  // parallel and outside: never inside
      continue;
    }
    const double t = gap / along;
    if (along > 0.0) exit = std::min(exit, t);
    else enter = std::max(enter, t);
  }
  if (enter > exit) return std::nullopt;
  return RayInterval{enter, exit};
}

}  // namespace

double ParallaxFade(double outside, double fade_distance) {
  return std::clamp(1.0 - outside / std::max(fade_distance, 1.0e-4), 0.0, 1.0);
}

ParallaxResult CorrectNone(glm::dvec3 reflection) { return {reflection, 1.0}; }

ParallaxResult CorrectSphere(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, double radius,
                             double fade_distance) {
  const glm::dvec3 r = Direction(reflection);
  glm::dvec3 q = position - origin;
  const double qq = glm::dot(q, q);
  const double outside = std::max(std::sqrt(qq) - radius, 0.0);
  q *= std::min(1.0, radius / std::sqrt(std::max(qq, 1.0e-18)));
  const double b = glm::dot(q, r);
  const double c = glm::dot(q, q) - radius * radius;
  const double s = std::sqrt(std::max(b * b - c, 0.0));
  const double t = b > 0.0 ? -c / std::max(b + s, kParallaxEpsilon) : s - b;
  return {q + r * std::max(t, 0.0), ParallaxFade(outside, fade_distance)};
}

ParallaxResult CorrectAabb(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, glm::dvec3 box_min,
                           glm::dvec3 box_max, double fade_distance) {
  const glm::dvec3 r = Direction(reflection);
  const glm::dvec3 lo = box_min - origin, hi = box_max - origin, q = position - origin;
  const glm::dvec3 qc = glm::min(glm::max(q, lo), hi);
  const double t = NearestSlabExit(qc - lo, hi - qc, r);
  return {qc + r * t, ParallaxFade(glm::length(q - qc), fade_distance)};
}

ParallaxResult CorrectObb(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, const ObbRows& rows,
                          double fade_distance) {
  const glm::dvec3 r = Direction(reflection);
  const glm::dvec3 q = position - origin;
  glm::dvec3 u(0.0), ray(0.0), w(0.0);
  for (glm::length_t i = 0; i < 3; ++i) {
    const glm::dvec4& row = rows[static_cast<std::size_t>(i)];
    const glm::dvec3 a(row);
    u[i] = glm::dot(a, origin) + row.w + glm::dot(a, q);
    ray[i] = glm::dot(a, r);
  }
  const glm::dvec3 uc = glm::clamp(u, 0.0, 1.0);
  for (glm::length_t i = 0; i < 3; ++i) {
    const glm::dvec3 a(rows[static_cast<std::size_t>(i)]);
    w += a * ((uc[i] - u[i]) / std::max(glm::dot(a, a), 1.0e-18));  // inverse of orthogonal rows
  }
  const double t = NearestSlabExit(uc, 1.0 - uc, ray);
  return {q + w + r * t, ParallaxFade(glm::length(w), fade_distance)};
}

std::vector<RelativeEdge> ConvexEdges(std::span<const RelativePlane> planes, double extent) {
  double scale = 1.0;
  for (const RelativePlane& p : planes) scale = std::max(scale, std::abs(p.w));
  const double min_length = 1.0e-9 * scale;  // shorter: planes meeting at a corner only
  std::vector<RelativeEdge> edges;
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      const glm::dvec3 ni(planes[i]), nj(planes[j]), n = glm::cross(ni, nj);
      const double nn = glm::dot(n, n);
      if (nn < 1.0e-18) continue;  // parallel planes meet nowhere
      // The point of both planes nearest the origin, and the line's direction.
      const glm::dvec3 start = (planes[i].w * glm::cross(nj, n) + planes[j].w * glm::cross(n, ni)) / nn;
      const glm::dvec3 dir = n / std::sqrt(nn);
      // Clipped to the extent cube first: the slab |x_k| <= extent on each axis.
      double lo = -kParallaxFar, hi = kParallaxFar;
      for (glm::length_t a = 0; a < 3; ++a) {
        if (dir[a] == 0.0) {
          if (std::abs(start[a]) > extent) hi = lo;
          continue;
        }
        const double t0 = (-extent - start[a]) / dir[a], t1 = (extent - start[a]) / dir[a];
        lo = std::max(lo, std::min(t0, t1));
        hi = std::min(hi, std::max(t0, t1));
      }
      for (std::size_t k = 0; k < planes.size() && lo < hi; ++k) {
        if (k == i || k == j) continue;
        const glm::dvec3 nk(planes[k]);
        const double along = glm::dot(nk, dir), gap = planes[k].w - glm::dot(nk, start);
        if (along == 0.0) {
          if (gap < 0.0) hi = lo;  // the line is outside plane k everywhere
        } else if (along > 0.0) {
          hi = std::min(hi, gap / along);
        } else {
          lo = std::max(lo, gap / along);
        }
      }
      if (hi - lo > min_length) edges.push_back({start + dir * lo, start + dir * hi});
    }
  return edges;
}

ConvexClamp ClampToConvex(glm::dvec3 q, std::span<const RelativePlane> planes, std::span<const RelativeEdge> edges) {
  double worst = -kParallaxFar;
  glm::dvec3 normal(0.0);
  for (const RelativePlane& plane : planes) {
    const double s = glm::dot(glm::dvec3(plane), q) - plane.w;
    if (s > worst) worst = s, normal = glm::dvec3(plane);
  }
  const glm::dvec3 a = glm::abs(q);
  const double tolerance = kParallaxFaceTolerance * (1.0 + a.x + a.y + a.z);
  if (worst <= 0.0) return {q, 0.0};
  ConvexClamp nearest{q - normal * (worst / std::max(glm::dot(normal, normal), 1.0e-18)), 0.0};  // |n| != 1 in half
  double violation = -kParallaxFar;
  for (const RelativePlane& plane : planes) violation = std::max(violation, glm::dot(glm::dvec3(plane), nearest.point) - plane.w);
  if (violation > tolerance) {
    double best = kParallaxFar;
    for (const RelativeEdge& edge : edges) {
      const glm::dvec3 ab = edge[1] - edge[0];
      const double t = std::clamp(glm::dot(q - edge[0], ab) / std::max(glm::dot(ab, ab), 1.0e-18), 0.0, 1.0);
      const glm::dvec3 c = edge[0] + ab * t;
      const double d2 = glm::dot(q - c, q - c);
      if (d2 < best) best = d2, nearest.point = c;
    }
  }
  nearest.outside = glm::length(q - nearest.point);
  return nearest;
}

ParallaxResult CorrectConvex(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, std::span<const RelativePlane> planes,
                             std::span<const RelativeEdge> edges, double fade_distance) {
  const glm::dvec3 r = Direction(reflection);
  const glm::dvec3 q = position - origin;
  const ConvexClamp nearest = ClampToConvex(q, planes, edges);
  const glm::dvec3 qc = nearest.point;
  double t = kParallaxFar;
  for (const RelativePlane& plane : planes) {
    const glm::dvec3 n(plane);
    const double along = glm::dot(n, r);
    const double s = std::max(plane.w - glm::dot(n, qc), 0.0) / std::max(along, kParallaxParallel);
    if (along > kParallaxParallel) t = std::min(t, s);
  }
  return {qc + r * t, ParallaxFade(nearest.outside, fade_distance)};
}

ParallaxResult CorrectConcave(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, std::span<const RelativeTriangle> triangles,
                              std::span<const RelativePlane> hull_planes, std::span<const RelativeEdge> hull_edges,
                              double fade_distance) {
  const glm::dvec3 r = Direction(reflection);
  const ConvexClamp nearest = ClampToConvex(position - origin, hull_planes, hull_edges);
  const glm::dvec3 q = nearest.point;
  const double tmin = 1.0e-3 + 1.0e-5 * (std::abs(q.x) + std::abs(q.y) + std::abs(q.z));
  double t = kParallaxFar;
  for (const RelativeTriangle& tri : triangles) {
    const glm::dvec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
    const glm::dvec3 pv = glm::cross(r, e2);
    const double det = glm::dot(e1, pv);
    const glm::dvec3 normal = glm::cross(e1, e2);
    const bool facing = det * det > kParallaxInPlane * kParallaxInPlane * glm::dot(normal, normal) +
                                        1.0e-12 * glm::dot(e1, e1) * glm::dot(e2, e2) + 1.0e-30;
    const double inv = 1.0 / (facing ? det : 1.0);
    const glm::dvec3 tv = q - tri[0];
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double u = glm::dot(tv, pv) * inv, v = glm::dot(r, qv) * inv, s = glm::dot(e2, qv) * inv;
    if (facing && u >= -1.0e-6 && v >= -1.0e-6 && u + v <= 1.0 + 1.0e-6 && s > tmin && s < t) t = s;
  }
  return {q + r * t, ParallaxFade(nearest.outside, fade_distance)};
}

ParallaxResult CorrectConvexPrototype(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin,
                                      std::span<const glm::dvec4> planes) {
  double closest_dist = 9999999999.0;  // "Stupidly high distance"
  glm::dvec3 closest(0.0);
  for (const glm::dvec4& plane : planes) {
    const glm::dvec3 n(plane);
    const double r_dot_n = glm::dot(reflection, n);
    if (r_dot_n < 0.0000001) continue;  // "facing away or parallel"
    const double s = glm::dot(n, n * plane.w - position) / r_dot_n;
    const glm::dvec3 intersect = position + s * reflection;
    const double dist = glm::length(intersect - position);
    if (dist < closest_dist) {
      closest = intersect;
      closest_dist = dist;
    }
  }
  return {closest - origin, 1.0};
}

std::optional<RayInterval> IntersectLineConvex(glm::dvec3 start, glm::dvec3 dir, std::span<const glm::dvec4> planes) {
  return Clip(start, dir, planes);
}

std::optional<RayInterval> IntersectLineObb(glm::dvec3 start, glm::dvec3 dir, const ObbRows& rows) {
  // 0 <= dot(a, p) + w <= 1  as two planes per row: dot(a, p) <= 1 - w and dot(-a, p) <= w.
  std::array<glm::dvec4, 6> planes;
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 a(rows[static_cast<std::size_t>(i)]);
    const double w = rows[static_cast<std::size_t>(i)].w;
    planes[static_cast<std::size_t>(2 * i)] = glm::dvec4(a, 1.0 - w);
    planes[static_cast<std::size_t>(2 * i + 1)] = glm::dvec4(-a, w);
  }
  return Clip(start, dir, planes);
}

std::optional<RayInterval> IntersectLineSphere(glm::dvec3 start, glm::dvec3 dir, glm::dvec3 center, double radius) {
  const glm::dvec3 q = start - center;
  const double a = glm::dot(dir, dir);
  if (a == 0.0) return glm::dot(q, q) <= radius * radius ? std::optional<RayInterval>(RayInterval{-INFINITY, INFINITY}) : std::nullopt;
  const double b = glm::dot(q, dir), c = glm::dot(q, q) - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  // Stable pair: one root from -(b + sign(b)·root) / a, the other from c / that.
  const double k = -(b + std::copysign(root, b));
  double t0 = k / a, t1 = k != 0.0 ? c / k : -t0;
  if (t0 > t1) std::swap(t0, t1);
  return RayInterval{t0, t1};
}

std::optional<double> IntersectRayTriangles(glm::dvec3 start, glm::dvec3 dir, std::span<const RelativeTriangle> triangles,
                                            double tmin) {
  std::optional<double> best;
  for (const RelativeTriangle& tri : triangles) {
    // Plane first, then the barycentrics of the plane point (no epsilon; parallel = no hit).
    const glm::dvec3 n = glm::cross(tri[1] - tri[0], tri[2] - tri[0]);
    const double along = glm::dot(n, dir);
    if (along == 0.0 || glm::dot(n, n) == 0.0) continue;
    const double t = glm::dot(n, tri[0] - start) / along;
    if (!(t > tmin) || (best && t >= *best)) continue;
    const glm::dvec3 p = start + dir * t;
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      const glm::dvec3 a = tri[static_cast<std::size_t>(k)], b = tri[static_cast<std::size_t>((k + 1) % 3)];
      inside = glm::dot(glm::cross(b - a, p - a), n) >= 0.0;
    }
    if (inside) best = t;
  }
  return best;
}

std::array<glm::dvec4, 6> BoxPlanes(glm::dvec3 lo, glm::dvec3 hi) {
  return {glm::dvec4(1, 0, 0, hi.x), glm::dvec4(-1, 0, 0, -lo.x), glm::dvec4(0, 1, 0, hi.y),
          glm::dvec4(0, -1, 0, -lo.y), glm::dvec4(0, 0, 1, hi.z), glm::dvec4(0, 0, -1, -lo.z)};
}

ObbRows BoxRows(glm::dvec3 lo, glm::dvec3 hi) {
  const glm::dvec3 size = hi - lo;
  return {glm::dvec4(1.0 / size.x, 0, 0, -lo.x / size.x), glm::dvec4(0, 1.0 / size.y, 0, -lo.y / size.y),
          glm::dvec4(0, 0, 1.0 / size.z, -lo.z / size.z)};
}

RelativePlane ToRelativePlane(glm::dvec4 world_plane, glm::dvec3 origin) {
  const glm::dvec3 n(world_plane);
  const double length = glm::length(n);
  return {n / length, (world_plane.w - glm::dot(n, origin)) / length};
}

double AngleBetween(glm::dvec3 a, glm::dvec3 b) {
  if (glm::dot(a, a) == 0.0 || glm::dot(b, b) == 0.0) return 0.0;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace p9
