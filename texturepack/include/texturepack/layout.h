// The geometry texture: what one row holds and the limits every row is checked against. The texel
// addressing itself is in geometry_texel.inc, shared with the shaders; docs/texturepack.md has
// the layout table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "texturepack/geometry_texel.inc"

namespace p9 {

// Storage format of the texture (the EXR channel type and the device texture format).
enum class GeometryPrecision : std::uint8_t {
  kRGBA32F,  // default: FLOAT channels, values stored as they were packed
  kRGBA16F,  // HALF channels: every value rounded to half (11 significant bits, |x| <= 65504)
};
// "rgba32f" / "rgba16f" (the EXR attribute p9GeometryPrecision).
std::string_view GeometryPrecisionName(GeometryPrecision precision);

// What a row holds. The values are p9::ParallaxMode's (materialsystem/icubemaptexture.h), written
// to the header texel. No shader reads it (a shader's MODE combo already says what its row holds);
// the EXR reader checks it, and tools and tests read it to decode a row.
enum class GeometryKind : std::uint8_t {
  kConvexPlanes = P9_GEOMETRY_MODE_CONVEX,
  kConcaveTriangles = P9_GEOMETRY_MODE_CONCAVE,
};

inline constexpr int kGeometryTexelsPerPlane = P9_GEOMETRY_TEXELS_PER_PLANE;
inline constexpr int kGeometryTexelsPerTriangle = P9_GEOMETRY_TEXELS_PER_TRIANGLE;
inline constexpr int kGeometryTexelsPerEdge = P9_GEOMETRY_TEXELS_PER_EDGE;
inline constexpr int kGeometryLayoutVersion = P9_GEOMETRY_VERSION;

// Limits a packed texture must respect. Defaults: D3D9 hardware of the ps_3_0 generation reports
// MaxTextureWidth/Height 4096; a plane loop must stay one ps_3_0 `rep`/`loop` (<= 255
// iterations, docs/shader-model-limits.md); triangles are bounded by the row width
// ((4096 - 1) / 3), which a shader walks with nested loops.
struct GeometryLimits {
  int max_rows = 4096;
  int max_width = 4096;
  int max_planes_per_row = 255;
  int max_triangles_per_row = (4096 - 1) / kGeometryTexelsPerTriangle;
  // Header flags are stored as a float and must stay exact in half precision (integers <= 2048).
  std::uint32_t max_flags = 2047;
};

// A packed geometry texture. Row r is the row of the r-th input; texel 0 of each row is the
// header (count, mode, flags, edges), then count items (and a convex row's edges); unused texels are 0.
struct GeometryTexture {
  int width = 0;
  int rows = 0;
  GeometryPrecision precision = GeometryPrecision::kRGBA32F;
  // rows * width RGBA values, row 0 first: exactly what the shader reads (for kRGBA16F each value
  // is already rounded to half, so converting to half again is exact).
  std::vector<float> texels;

  const float* Texel(int row, int index) const {
    return &texels[(static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(index)) * 4];
  }
  float* Texel(int row, int index) {
    return &texels[(static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(index)) * 4];
  }
};

// Where a row's data is.
struct GeometryRowLayout {
  GeometryKind kind = GeometryKind::kConvexPlanes;
  int count = 0;        // planes or triangles
  int edges = 0;        // a convex row's edges (ConvexEdges of its planes), after the planes
  int first_texel = 1;  // texel index of item 0 (after the header)
  int texel_count = 1;  // header included
};

}  // namespace p9
