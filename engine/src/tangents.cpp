#include "engine/tangents.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

namespace p9 {

void ComputeMissingTangents(ModelMesh& mesh) {
  std::vector<glm::dvec3> s(mesh.vertices.size(), glm::dvec3(0.0)), t(mesh.vertices.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (a >= mesh.vertices.size() || b >= mesh.vertices.size() || c >= mesh.vertices.size()) continue;  // the loader checked them
    const glm::dvec3 e1 = glm::dvec3(mesh.vertices[b].pos - mesh.vertices[a].pos), e2 = glm::dvec3(mesh.vertices[c].pos - mesh.vertices[a].pos);
    const glm::dvec2 d1 = glm::dvec2(mesh.vertices[b].uv - mesh.vertices[a].uv), d2 = glm::dvec2(mesh.vertices[c].uv - mesh.vertices[a].uv);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20) continue;  // no uv area: no direction
    const glm::dvec3 sdir = (e1 * d2.y - e2 * d1.y) / det, tdir = (e2 * d1.x - e1 * d2.x) / det;
    for (const std::uint32_t v : {a, b, c}) s[v] += sdir, t[v] += tdir;
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    ModelVertex& vertex = mesh.vertices[v];
    if (vertex.tangent.w != 0.0f) continue;
    const glm::dvec3 n = glm::dvec3(vertex.normal);
    glm::dvec3 tangent = s[v] - n * glm::dot(n, s[v]);
    if (glm::dot(tangent, tangent) < 1e-20) tangent = glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
    tangent = glm::normalize(tangent);
    const float w = glm::dot(glm::cross(n, tangent), t[v]) < 0.0 ? -1.0f : 1.0f;
    vertex.tangent = glm::vec4(glm::vec3(tangent), w);
  }
}

}  // namespace p9
