// Displacement surfaces built the way vbsp builds them (Source SDK 2013: CCoreDispInfo in
// public/builddisp.cpp, fed by DispMapToCoreDispInfo in utils/vbsp/disp_vbsp.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "vmf/vmf.h"
#include "vbsp/winding.h"

namespace p9 {

// A displaced grid of (2^power + 1)^2 vertices, index = row * VertsPerSide() + column (the VMF's
// row/column order).
struct DisplacementSurface {
  int power = 0;
  // The base quad, rotated so that corner 0 is the winding vertex nearest the start position
  // (CCoreDispSurface::FindSurfPointStartIndex + AdjustSurfPointData); the order stays clockwise
  // seen from the front.
  std::array<glm::dvec3, 4> corners{};
  std::vector<glm::dvec3> flat_positions;  // on the base quad (texture coordinates come from these)
  std::vector<glm::dvec3> positions;       // displaced
  std::vector<glm::dvec3> normals;         // unit, from the displaced triangles around each vertex
  std::vector<std::uint32_t> indices;      // 2 * 4^power triangles, clockwise seen from the front

  int VertsPerSide() const { return (1 << power) + 1; }
};

// Builds the surface of `disp` on a face with `winding` (clockwise seen from the front, as
// BuildBrush makes it) and unit `face_normal`. Returns nullopt when the winding is not a quad or
// the displacement's arrays do not match its power (a contract violation: LoadVmf never makes one).
//
// Vertex (row r, column c), n = 2^power, s = n + 1, k = r * s + c (CCoreDispInfo::GenerateDispSurf):
//   a = corner0 + (corner1 - corner0) * r / n,  b = corner3 + (corner2 - corner3) * r / n
//   flat = a + (b - a) * c / n
//   position = flat + face_normal * elevation + normals[k] * distances[k] + offsets[k]
// offset_normals and alphas do not move vertices. Triangles per grid cell follow
// CCoreDispInfo::GenerateCollisionSurface: cells with an odd k split from (r, c + 1) to (r + 1, c),
// even ones from (r, c) to (r + 1, c + 1), a checkerboard. Vertex normals average the normalised
// normals of the two triangles of each adjacent cell as CCoreDispInfo::CalcNormalFromEdges does,
// then are normalised (Source leaves the average unnormalised); a vertex whose triangles are all
// degenerate gets the face normal.
[[nodiscard]] std::optional<DisplacementSurface> BuildDisplacementSurface(const Winding& winding, const glm::dvec3& face_normal,
                                                                          const VmfDispInfo& disp);

}  // namespace p9
