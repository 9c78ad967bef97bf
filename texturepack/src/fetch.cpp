#include "texturepack/fetch.h"

#include <algorithm>
#include <cmath>

namespace p9 {
namespace {

// floor(coordinate * size) clamped to [0, size - 1]; the product in float as on the device.
int SelectTexel(float coordinate, int size) {
  const float scaled = coordinate * static_cast<float>(size);
  const int index = static_cast<int>(std::floor(scaled));
  return std::clamp(index, 0, size - 1);
}

}  // namespace

glm::vec4 SampleGeometryNearest(const GeometryTexture& texture, float u, float v) {
  const float* t = texture.Texel(SelectTexel(v, texture.rows), SelectTexel(u, texture.width));
  return glm::vec4(t[0], t[1], t[2], t[3]);
}

glm::vec4 FetchGeometryTexel(const GeometryTexture& texture, int row, int index) {
  return SampleGeometryNearest(texture, P9_GEOMETRY_TEXEL_U(index, texture.width), P9_GEOMETRY_TEXEL_V(row, texture.rows));
}

GeometryRowHeader FetchGeometryHeader(const GeometryTexture& texture, int row) {
  const glm::vec4 h = FetchGeometryTexel(texture, row, P9_GEOMETRY_HEADER_TEXEL);
  // GLSL's int(float) truncates toward zero, as static_cast does.
  return {static_cast<int>(h.x), static_cast<int>(h.y), static_cast<int>(h.z), static_cast<int>(h.w)};
}

glm::vec4 FetchGeometryPlane(const GeometryTexture& texture, int row, int plane) {
  return FetchGeometryTexel(texture, row, P9_GEOMETRY_PLANE_TEXEL(plane));
}

std::array<glm::vec3, 2> FetchGeometryEdge(const GeometryTexture& texture, int row, int edge) {
  const int planes = FetchGeometryHeader(texture, row).count;
  return {glm::vec3(FetchGeometryTexel(texture, row, P9_GEOMETRY_EDGE_TEXEL(planes, edge, 0))),
          glm::vec3(FetchGeometryTexel(texture, row, P9_GEOMETRY_EDGE_TEXEL(planes, edge, 1)))};
}

std::array<glm::vec3, 3> FetchGeometryTriangle(const GeometryTexture& texture, int row, int triangle) {
  return {glm::vec3(FetchGeometryTexel(texture, row, P9_GEOMETRY_TRIANGLE_TEXEL(triangle, 0))),
          glm::vec3(FetchGeometryTexel(texture, row, P9_GEOMETRY_TRIANGLE_TEXEL(triangle, 1))),
          glm::vec3(FetchGeometryTexel(texture, row, P9_GEOMETRY_TRIANGLE_TEXEL(triangle, 2)))};
}

}  // namespace p9
