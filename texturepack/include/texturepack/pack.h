// Packing cubemap samples' parallax volumes into the geometry texture. The inputs are plain world
// geometry (no engine types), so the map compiler and the tests build them the same way.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "texturepack/layout.h"

namespace p9 {

// One cubemap sample's volume, in world space (double precision, as the compiler computes it).
struct GeometryRowInput {
  glm::dvec3 origin{0.0};  // the sample origin; stored values are relative to it
  GeometryKind kind = GeometryKind::kConvexPlanes;
  // kConvexPlanes: (normal.xyz, d) with dot(normal, p) = d for p on the plane, normal outward. The
  // normal need not be unit length (the plane is rescaled), but must not be zero.
  std::vector<glm::dvec4> planes;
  // kConcaveTriangles: world-space vertices.
  std::vector<std::array<glm::dvec3, 3>> triangles;
  std::uint32_t flags = 0;  // header texel z, for the shader; at most GeometryLimits::max_flags
};

struct GeometryPackOptions {
  GeometryPrecision precision = GeometryPrecision::kRGBA32F;
  GeometryLimits limits;
  int min_width = 1;  // pad rows to at least this width (e.g. a width a shader was specialised for)
};

struct GeometryPackResult {
  std::optional<GeometryTexture> texture;  // empty when there are errors
  std::vector<GeometryRowLayout> layout;   // one per input row (filled even with errors)
  // Every problem found, e.g. "row 3: plane 1: distance is not finite (nan)". All rows are checked.
  std::vector<std::string> errors;
  bool ok() const { return texture.has_value(); }
};

// Packs one row per input. Planes are stored as (unit normal, d - dot(normal, origin)) and
// vertices as (vertex - origin), computed in double and rounded once to the storage precision, so
// a volume far from the world origin keeps the precision of one near it.
[[nodiscard]] GeometryPackResult PackGeometry(std::span<const GeometryRowInput> rows, const GeometryPackOptions& options = {});

// The values a row stores before rounding to the storage precision (double): plane i as
// (unit normal, distance from the origin), triangle vertices relative to the origin. Used by the
// packer and by the precision report.
std::vector<glm::dvec4> RelativePlanes(const GeometryRowInput& row);
std::vector<std::array<glm::dvec3, 3>> RelativeTriangles(const GeometryRowInput& row);
// A convex row's edges relative to the origin (mathlib's ConvexEdges of RelativePlanes), which
// the packer stores after the planes for the shaders' nearest-point clamp. With `stored`, the
// edges of the planes as that precision stores them: the packer's, so a half row's edges lie on
// its own (rounded) planes and the clamp's face and edge tests agree; without, the exact ones.
std::vector<std::array<glm::dvec3, 2>> RelativeEdges(const GeometryRowInput& row, std::optional<GeometryPrecision> stored = std::nullopt);

// The stored value of `value` in `precision` (half rounding for kRGBA16F, float rounding otherwise).
float RoundToPrecision(double value, GeometryPrecision precision);

}  // namespace p9
