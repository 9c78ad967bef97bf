// The CPU mirror of the shader-side fetch in geometry_texel.inc: the same texel-centre macros, a
// point-sampled lookup as the GL spec defines it, and the same decode. What these return is what
// p9GeometryTexel / p9GeometryHeader / p9GeometryPlane / p9GeometryVertex return on the device
// (tests/texturepack/render_test.cpp compares them bit for bit).
#pragma once

#include <array>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "texturepack/layout.h"

namespace p9 {

// Nearest-texel lookup at normalised (u, v), clamp-to-edge, level 0: texel
// (floor(u * width), floor(v * rows)) clamped to the texture (OpenGL 4.5 core, 8.14.2 "Coordinate
// Wrapping and Texel Selection", NEAREST with CLAMP_TO_EDGE). The product is computed in float,
// as a shader computes it; that is what makes edge coordinates (i / width) ambiguous.
glm::vec4 SampleGeometryNearest(const GeometryTexture& texture, float u, float v);

// p9GeometryTexel: texel `index` of `row` through the texel-centre macros.
glm::vec4 FetchGeometryTexel(const GeometryTexture& texture, int row, int index);

struct GeometryRowHeader {
  int count = 0;
  int mode = 0;  // P9_GEOMETRY_MODE_CONVEX / P9_GEOMETRY_MODE_CONCAVE
  int flags = 0;
  int edges = 0;  // a convex row's stored edges
};
// p9GeometryHeader: the header texel converted with int() (truncation, as GLSL's ivec3()).
GeometryRowHeader FetchGeometryHeader(const GeometryTexture& texture, int row);
// p9GeometryPlane: (unit normal, distance from the sample origin).
glm::vec4 FetchGeometryPlane(const GeometryTexture& texture, int row, int plane);
// p9GeometryEdge for ends 0 and 1 of `edge` of a convex row (its header gives the plane count).
std::array<glm::vec3, 2> FetchGeometryEdge(const GeometryTexture& texture, int row, int edge);
// p9GeometryVertex for vertices 0..2: the triangle relative to the sample origin.
std::array<glm::vec3, 3> FetchGeometryTriangle(const GeometryTexture& texture, int row, int triangle);

}  // namespace p9
