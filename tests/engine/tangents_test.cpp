// Model tangents by Lengyel's method (engine/tangents.h), against frames worked out by hand.
#include "engine/tangents.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// A unit quad in the z = 0 plane facing +z, two clockwise triangles, with uvs from `uv_of`.
ModelMesh Quad(glm::vec2 (*uv_of)(glm::vec3)) {
  ModelMesh mesh;
  for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)})
    mesh.vertices.push_back({p, {0, 0, 1}, uv_of(p)});
  mesh.indices = {0, 2, 1, 0, 3, 2};
  return mesh;
}

// u along +x and v (D3D: down the image) along -y, as a floor seen from above: the tangent is +x,
// t = dp/dv = -y, and n x tangent = +y points against it: w = -1, a brush floor's frame
// (WorldMesh.TangentsAreTheTextureSAxisWithSourcesHandedness).
TEST(ModelTangents, FollowTheUvDirectionsWithTheirHandedness) {
  ModelMesh mesh = Quad([](glm::vec3 p) { return glm::vec2(p.x, -p.y); });
  ComputeMissingTangents(mesh);
  for (const ModelVertex& v : mesh.vertices) {
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-6f);
    EXPECT_EQ(v.tangent.w, -1.0f);
  }
  // v along +y instead (a mirrored layout): the same tangent, the other sign.
  ModelMesh mirrored = Quad([](glm::vec3 p) { return glm::vec2(p.x, p.y); });
  ComputeMissingTangents(mirrored);
  for (const ModelVertex& v : mirrored.vertices) EXPECT_EQ(v.tangent, glm::vec4(1, 0, 0, 1));
  // u along +y: the tangent turns with it.
  ModelMesh turned = Quad([](glm::vec3 p) { return glm::vec2(p.y, p.x); });
  ComputeMissingTangents(turned);
  for (const ModelVertex& v : turned.vertices) EXPECT_NEAR(v.tangent.y, 1.0f, 1e-6f);
}

// A loader's own tangents (w != 0, an MDL's VVD) are kept; degenerate uvs still give a unit
// tangent in the plane.
TEST(ModelTangents, KeepGivenTangentsAndNeverLeaveAZeroOne) {
  ModelMesh mesh = Quad([](glm::vec3) { return glm::vec2(0.5f, 0.5f); });
  mesh.vertices[0].tangent = glm::vec4(1, 0, 0, -1);  // not what the fallback would give
  ComputeMissingTangents(mesh);
  EXPECT_EQ(mesh.vertices[0].tangent, glm::vec4(1, 0, 0, -1));
  for (std::size_t i = 1; i < mesh.vertices.size(); ++i) {
    EXPECT_NEAR(glm::length(glm::vec3(mesh.vertices[i].tangent)), 1.0f, 1e-6f);
    EXPECT_NEAR(mesh.vertices[i].tangent.z, 0.0f, 1e-6f);
    EXPECT_NE(mesh.vertices[i].tangent.w, 0.0f);
  }
}

}  // namespace
}  // namespace p9
