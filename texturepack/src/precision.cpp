#include "texturepack/precision.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

bool Finite(const glm::dvec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

glm::dvec4 Stored(const glm::dvec4& v, GeometryPrecision precision) {
  return {RoundToPrecision(v.x, precision), RoundToPrecision(v.y, precision), RoundToPrecision(v.z, precision), RoundToPrecision(v.w, precision)};
}

GeometryPrecisionError PlaneError(const GeometryRowInput& row, GeometryPrecision precision, double radius) {
  GeometryPrecisionError error;
  for (const glm::dvec4& p : row.planes)
    if (!Finite(p) || glm::length(glm::dvec3(p)) < 1e-12) return error;
  const auto planes = RelativePlanes(row);
  if (radius <= 0.0)
    for (const glm::dvec4& p : planes) radius = std::max(radius, std::abs(p.w));
  error.radius = radius;
  for (const glm::dvec4& exact : planes) {
    const glm::dvec4 stored = Stored(exact, precision);
    const double normal = glm::length(glm::dvec3(stored) - glm::dvec3(exact));
    const double distance = std::abs(stored.w - exact.w);
    // A point q of the exact plane with |q| <= radius is off the stored plane by
    // |dot(n' - n, q) - (d' - d)| / |n'|, at most this (q along n' - n, signs aligned).
    const double position = (normal * radius + distance) / glm::length(glm::dvec3(stored));
    error.normal = std::max(error.normal, normal);
    error.distance = std::max(error.distance, distance);
    error.position = std::max(error.position, position);
  }
  return error;
}

GeometryPrecisionError TriangleError(const GeometryRowInput& row, GeometryPrecision precision, double radius) {
  GeometryPrecisionError error;
  const auto triangles = RelativeTriangles(row);
  double extent = 0.0;
  for (const auto& t : triangles)
    for (const glm::dvec3& exact : t) {
      if (!Finite(glm::dvec4(exact, 0.0))) return {};
      const glm::dvec3 stored(Stored(glm::dvec4(exact, 0.0), precision));
      error.position = std::max(error.position, glm::length(stored - exact));
      extent = std::max(extent, glm::length(exact));
    }
  error.radius = radius > 0.0 ? radius : extent;
  return error;
}

}  // namespace

GeometryPrecisionError RowPrecisionError(const GeometryRowInput& row, GeometryPrecision precision, double radius) {
  if (!std::isfinite(row.origin.x) || !std::isfinite(row.origin.y) || !std::isfinite(row.origin.z)) return {};
  return row.kind == GeometryKind::kConvexPlanes ? PlaneError(row, precision, radius) : TriangleError(row, precision, radius);
}

}  // namespace p9
