// The geometry texture's addressing, written once for C++ and GLSL.
//
// This file is in the common subset of the C++ and GLSL preprocessors and expression syntax, so
// the CPU mirror (texturepack/fetch.h) and every shader compute texel coordinates with the same
// float operations. C++ includes it through texturepack/layout.h; GLSL includes it as
// "texturepack/geometry_texel.inc" (CMake: P9_TEXTUREPACK_GLSL_INCLUDE_DIR). Layout:
// docs/texturepack.md.
//
// `float(0.5)` rather than `0.5`: a bare 0.5 is a double in C++ and would turn the C++ expression
// into double arithmetic, while GLSL's is float.
#ifndef P9_GEOMETRY_TEXEL_INC
#define P9_GEOMETRY_TEXEL_INC

// Layout version, written to the EXR header (p9GeometryVersion).
#define P9_GEOMETRY_VERSION 2

// Texel 0 of a row: (count, mode, flags, edges). Modes are p9::ParallaxMode's values; `edges` is
// the number of edges a convex row stores after its planes (0 in a concave row).
#define P9_GEOMETRY_HEADER_TEXEL 0
#define P9_GEOMETRY_MODE_CONVEX 4
#define P9_GEOMETRY_MODE_CONCAVE 5

// A plane is one texel (normal.xyz, distance from the sample origin); an edge of a convex row is
// two (its end points relative to the sample origin, 0), after the row's `planes` planes; a
// triangle is three (vertex.xyz relative to the sample origin, 0).
#define P9_GEOMETRY_TEXELS_PER_PLANE 1
#define P9_GEOMETRY_TEXELS_PER_EDGE 2
#define P9_GEOMETRY_TEXELS_PER_TRIANGLE 3
#define P9_GEOMETRY_PLANE_TEXEL(plane) (1 + (plane))
#define P9_GEOMETRY_EDGE_TEXEL(planes, edge, end) (1 + (planes) + 2 * (edge) + (end))
#define P9_GEOMETRY_TRIANGLE_TEXEL(triangle, vertex) (1 + 3 * (triangle) + (vertex))

// Texel centres: u of texel `index` in a row `width` texels wide, v of row `row` of `rows`. A
// point-sampled fetch at a centre selects that texel whatever the rounding of the division; the
// edge i / width lies on the boundary between two texels (see docs/texturepack.md).
#define P9_GEOMETRY_TEXEL_U(index, width) ((float(index) + float(0.5)) / float(width))
#define P9_GEOMETRY_TEXEL_V(row, rows) ((float(row) + float(0.5)) / float(rows))

#ifndef __cplusplus
// GLSL only. `size` = (width, rows) of the texture. textureLod at level 0 is ps_3_0's tex2Dlod
// (DX9 has no integer texel fetch); the sampler must use point filtering.
vec4 p9GeometryTexel(sampler2D geometry, vec2 size, int row, int index) {
  return textureLod(geometry, vec2(P9_GEOMETRY_TEXEL_U(index, size.x), P9_GEOMETRY_TEXEL_V(row, size.y)), 0.0);
}
// (count, mode, flags, edges) of `row`.
ivec4 p9GeometryHeader(sampler2D geometry, vec2 size, int row) {
  return ivec4(p9GeometryTexel(geometry, size, row, P9_GEOMETRY_HEADER_TEXEL));
}
// Plane `plane` of `row`: xyz = unit normal, w = distance: dot(normal, p - origin) = w.
vec4 p9GeometryPlane(sampler2D geometry, vec2 size, int row, int plane) {
  return p9GeometryTexel(geometry, size, row, P9_GEOMETRY_PLANE_TEXEL(plane));
}
// End `end` (0, 1) of edge `edge` of a convex `row` of `planes` planes, relative to the sample origin.
vec3 p9GeometryEdge(sampler2D geometry, vec2 size, int row, int planes, int edge, int end) {
  return p9GeometryTexel(geometry, size, row, P9_GEOMETRY_EDGE_TEXEL(planes, edge, end)).xyz;
}
// Vertex `vertex` (0..2) of triangle `triangle` of `row`, relative to the sample origin.
vec3 p9GeometryVertex(sampler2D geometry, vec2 size, int row, int triangle, int vertex) {
  return p9GeometryTexel(geometry, size, row, P9_GEOMETRY_TRIANGLE_TEXEL(triangle, vertex)).xyz;
}
#endif

#endif  // P9_GEOMETRY_TEXEL_INC
