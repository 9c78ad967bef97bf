#include "vbsp/displacement.h"

#include <cstddef>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// The first winding vertex nearest `start` (ties keep the earlier one, as Source's strict <).
std::size_t NearestCorner(const Winding& winding, const glm::dvec3& start) {
  std::size_t best = 0;
  double best_distance = 0;
  for (std::size_t i = 0; i < winding.size(); ++i) {
    const glm::dvec3 d = start - winding[i];
    const double distance = glm::dot(d, d);
    if (i == 0 || distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

// Source's VectorNormalize leaves a zero vector at zero.
glm::dvec3 NormalizeOrZero(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0 ? v / length : glm::dvec3(0.0);
}

// Normal of the triangle (a, b, c) for this codebase's clockwise-front convention.
glm::dvec3 TriangleNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return NormalizeOrZero(glm::cross(a - b, c - b));
}

void BuildNormals(DisplacementSurface& surface, const glm::dvec3& face_normal) {
  const int s = surface.VertsPerSide();
  auto at = [&](int r, int c) -> const glm::dvec3& { return surface.positions[static_cast<std::size_t>(r * s + c)]; };
  // The two triangles CalcNormalFromEdges uses in the cell with lower corner (r, c): the split
  // from (r + 1, c) to (r, c + 1), whatever the render split is.
  auto cell_normals = [&](int r, int c) {
    return TriangleNormal(at(r, c), at(r + 1, c), at(r, c + 1)) + TriangleNormal(at(r, c + 1), at(r + 1, c), at(r + 1, c + 1));
  };
  surface.normals.assign(surface.positions.size(), face_normal);
  for (int r = 0; r < s; ++r) {
    for (int c = 0; c < s; ++c) {
      glm::dvec3 sum(0.0);
      for (int dr = -1; dr <= 0; ++dr)
        for (int dc = -1; dc <= 0; ++dc)
          if (r + dr >= 0 && r + dr < s - 1 && c + dc >= 0 && c + dc < s - 1) sum += cell_normals(r + dr, c + dc);
      const glm::dvec3 normal = NormalizeOrZero(sum);
      if (normal != glm::dvec3(0.0)) surface.normals[static_cast<std::size_t>(r * s + c)] = normal;
    }
  }
}

void BuildIndices(DisplacementSurface& surface) {
  const auto s = static_cast<std::uint32_t>(surface.VertsPerSide());
  for (std::uint32_t r = 0; r + 1 < s; ++r) {
    for (std::uint32_t c = 0; c + 1 < s; ++c) {
      const std::uint32_t k = r * s + c;
      if (k % 2 == 1)  // BuildTriTLtoBR
        surface.indices.insert(surface.indices.end(), {k, k + s, k + 1, k + 1, k + s, k + s + 1});
      else  // BuildTriBLtoTR
        surface.indices.insert(surface.indices.end(), {k, k + s, k + s + 1, k, k + s + 1, k + 1});
    }
  }
}

}  // namespace

std::optional<DisplacementSurface> BuildDisplacementSurface(const Winding& winding, const glm::dvec3& face_normal,
                                                            const VmfDispInfo& disp) {
  if (winding.size() != 4 || disp.power < 1 || disp.power > 8) return std::nullopt;
  const auto count = static_cast<std::size_t>(disp.VertsPerSide()) * static_cast<std::size_t>(disp.VertsPerSide());
  if (disp.normals.size() != count || disp.distances.size() != count || disp.offsets.size() != count)
    return std::nullopt;

  DisplacementSurface surface;
  surface.power = disp.power;
  const std::size_t start = NearestCorner(winding, disp.start_position);
  for (std::size_t i = 0; i < 4; ++i) surface.corners[i] = winding[(i + start) % 4];

  const int s = surface.VertsPerSide();
  const double n = s - 1;
  const auto& p = surface.corners;
  const glm::dvec3 elevation = face_normal * disp.elevation;
  surface.flat_positions.reserve(count);
  surface.positions.reserve(count);
  for (int r = 0; r < s; ++r) {
    const glm::dvec3 a = p[0] + (p[1] - p[0]) * (r / n);
    const glm::dvec3 b = p[3] + (p[2] - p[3]) * (r / n);
    for (int c = 0; c < s; ++c) {
      const auto k = static_cast<std::size_t>(r * s + c);
      const glm::dvec3 flat = a + (b - a) * (c / n);
      surface.flat_positions.push_back(flat);
      surface.positions.push_back(flat + elevation + disp.normals[k] * disp.distances[k] + disp.offsets[k]);
    }
  }
  BuildNormals(surface, face_normal);
  BuildIndices(surface);
  return surface;
}

}  // namespace p9
