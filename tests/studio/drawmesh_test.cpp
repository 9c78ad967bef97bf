// LOD 0 at the bind pose: positions, winding, skins, body parts and two-bone skinning against
// hand-computed values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <glm/geometric.hpp>

#include "studio/studiomodel.h"
#include "studio_writer.h"

namespace p9 {
namespace {

StudioModelData Load(const test::StudioFixture& f) {
  Diagnostics d;
  auto m = LoadStudioModelFromBytes("models/test/x.mdl", f.mdl, f.vvd, f.vtx, d);
  EXPECT_TRUE(m) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  return m ? std::move(*m) : StudioModelData{};
}

StudioDrawMesh Build(const StudioModelData& m, int skin, Diagnostics& d) {
  auto mesh = BuildStudioDrawMesh(m, skin, d);
  EXPECT_TRUE(mesh) << d.ToString();
  return mesh ? std::move(*mesh) : StudioDrawMesh{};
}

void ExpectNear(const glm::vec3& got, const glm::vec3& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-4f) << what;
  EXPECT_NEAR(got.y, want.y, 1e-4f) << what;
  EXPECT_NEAR(got.z, want.z, 1e-4f) << what;
}

TEST(StudioDrawMesh, CubeIsTwelveClockwiseTrianglesAtTheWrittenPositions) {
  const auto desc = test::CubeModelDesc(16.0f);
  const auto m = Load(test::WriteStudioModel(desc));
  Diagnostics d;
  const auto mesh = Build(m, 0, d);
  EXPECT_TRUE(d.Empty()) << d.ToString();
  ASSERT_EQ(mesh.indices.size(), 36u);
  ASSERT_EQ(mesh.batches.size(), 1u);
  EXPECT_EQ(mesh.batches[0].texture, 0);
  EXPECT_EQ(mesh.batches[0].first_index, 0u);
  EXPECT_EQ(mesh.batches[0].index_count, 36u);
  EXPECT_EQ(mesh.bounds_min, glm::vec3(-16));
  EXPECT_EQ(mesh.bounds_max, glm::vec3(16));
  const auto& written = desc.bodyparts[0].models[0].meshes[0].vertices;
  for (const StudioDrawVertex& v : mesh.vertices) {
    const auto& w = written.at(static_cast<std::size_t>(v.vvd_index));
    EXPECT_EQ(v.pos, w.pos);
    EXPECT_EQ(v.normal, w.normal);
    EXPECT_EQ(v.uv, w.uv);
    EXPECT_EQ(v.tangent, w.tangent);
  }
  // Clockwise seen from the front: the geometric normal (b-a)x(c-a) points away from the
  // vertex normals (inwards), and every face's two triangles are there.
  std::map<int, int> per_face;
  for (std::size_t t = 0; t < 12; ++t) {
    const auto& a = mesh.vertices[mesh.indices[3 * t]];
    const auto& b = mesh.vertices[mesh.indices[3 * t + 1]];
    const auto& c = mesh.vertices[mesh.indices[3 * t + 2]];
    const glm::vec3 geometric = glm::cross(b.pos - a.pos, c.pos - a.pos);
    EXPECT_LT(glm::dot(geometric, a.normal), 0.0f) << "triangle " << t;
    EXPECT_NEAR(glm::length(geometric), 2 * 32.0f * 32.0f / 2, 1e-3f);
    ++per_face[a.vvd_index / 4];
  }
  ASSERT_EQ(per_face.size(), 6u);
  for (const auto& [face, count] : per_face) EXPECT_EQ(count, 2) << "face " << face;
}

// Every triangle of the draw mesh is clockwise seen from the front of its vertex normals.
void ExpectClockwise(const StudioDrawMesh& mesh) {
  for (std::size_t t = 0; t * 3 < mesh.indices.size(); ++t) {
    const auto& a = mesh.vertices[mesh.indices[3 * t]];
    const auto& b = mesh.vertices[mesh.indices[3 * t + 1]];
    const auto& c = mesh.vertices[mesh.indices[3 * t + 2]];
    EXPECT_LT(glm::dot(glm::cross(b.pos - a.pos, c.pos - a.pos), a.normal), 0.0f) << "triangle " << t;
  }
}

TEST(StudioDrawMesh, TriangleStripsKeepTheFirstTrianglesWinding) {
  auto m = Load(test::WriteCubeModel());
  // The cube's strip group holds each face's mesh vertices 0, 2, 1, 3 as group vertices 4k..4k+3;
  // the face's triangles (0,2,1), (0,3,2) are the strip mesh 1,0,2,3 = group 2,0,1,3. All six
  // faces in one strip joined by degenerate triangles (the last index and the next first twice).
  VtxStripGroup& group = m.vtx.bodyparts[0].models[0].lods[0].meshes[0].strip_groups[0];
  group.indices.clear();
  for (std::uint16_t k = 0; k < 6; ++k) {
    if (k > 0) group.indices.insert(group.indices.end(), {group.indices.back(), static_cast<std::uint16_t>(4 * k + 2)});
    for (const int i : {2, 0, 1, 3}) group.indices.push_back(static_cast<std::uint16_t>(4 * k + i));
  }
  group.strips = {{static_cast<int>(group.indices.size()), 0, 24, 0, 1, kVtxStripIsTriStrip}};
  EXPECT_EQ(StudioStripGroupTriangles(group), 12u);
  Diagnostics d;
  const auto mesh = Build(m, 0, d);
  ASSERT_EQ(mesh.indices.size(), 36u);
  ExpectClockwise(mesh);
}

TEST(StudioDrawMesh, BodyGroupZeroOfEachPartAndTheSkinFamily) {
  const auto m = Load(test::WriteStudioModel(test::TwoBodyPartsDesc()));
  Diagnostics d;
  const auto skin0 = Build(m, 0, d);
  ASSERT_EQ(skin0.batches.size(), 2u);
  EXPECT_EQ(skin0.batches[0].texture, 0);
  EXPECT_EQ(skin0.batches[1].texture, 1);
  EXPECT_EQ(skin0.batches[1].first_index, 36u);
  EXPECT_EQ(skin0.batches[1].index_count, 36u);
  EXPECT_EQ(skin0.bounds_max, glm::vec3(16, 16, 28));  // the hat: half 4 at z 24
  EXPECT_EQ(skin0.vertices.size(), 48u);
  const auto skin1 = Build(m, 1, d);
  ASSERT_EQ(skin1.batches.size(), 2u);
  EXPECT_EQ(skin1.batches[0].texture, 2);
  EXPECT_EQ(skin1.batches[1].texture, 1);
  EXPECT_TRUE(d.Empty()) << d.ToString();
  const auto skin5 = Build(m, 5, d);
  EXPECT_EQ(skin5.batches.at(0).texture, 0);
  EXPECT_THAT(d.ToString(), ::testing::HasSubstr("models/test/x.mdl: warning: skin 5 is out of range (2 skin families): family 0 is drawn"));
  EXPECT_FALSE(d.HasErrors());
}

TEST(StudioDrawMesh, TwoBoneSkinningMatchesHandComputedPositions) {
  const auto m = Load(test::WriteStudioModel(test::TwoBoneDesc()));
  // Rest: root = Rz(90); arm = Rz(90) T(10,0,0) Ry(90). poseToBone: root I, arm T(-10,0,0).
  const auto rest = StudioRestBoneToModel(m.mdl);
  ASSERT_EQ(rest.size(), 2u);
  const std::array<float, 12> arm{0, -1, 0, 0, 0, 0, 1, 10, -1, 0, 0, 0};  // columns: Rz Ry x, y, z; origin (0,10,0)
  for (std::size_t i = 0; i < 12; ++i) EXPECT_NEAR(rest[1][i], arm[i], 1e-6f) << i;
  Diagnostics d;
  const auto mesh = Build(m, 0, d);
  std::map<int, StudioDrawVertex> by_vvd;
  for (const auto& v : mesh.vertices) by_vvd[v.vvd_index] = v;
  ASSERT_EQ(by_vvd.size(), 4u);
  // (12,0,0) on arm: T(-10) -> (2,0,0); Ry(90) -> (0,0,-2); T(10) -> (10,0,-2); Rz(90) -> (0,10,-2).
  ExpectNear(by_vvd[0].pos, {0, 10, -2}, "arm vertex");
  ExpectNear(by_vvd[0].normal, {0, 0, -1}, "arm normal: Rz Ry (1,0,0)");
  ExpectNear(by_vvd[1].pos, {-2, 0, 0}, "root vertex: Rz(90) (0,2,0)");
  // (10,0,5): arm gives (0,15,0), root gives (0,10,5); 0.75 / 0.25.
  ExpectNear(by_vvd[2].pos, {0, 13.75f, 1.25f}, "blended vertex");
  ExpectNear(by_vvd[3].pos, {0, 0, 0}, "origin");
  ExpectNear(mesh.bounds_min, {-2, 0, -2}, "bounds min");
  ExpectNear(mesh.bounds_max, {0, 13.75f, 1.25f}, "bounds max");
}

TEST(StudioDrawMesh, PoseToBoneOfTheRestPoseLeavesTheVerticesWhereTheyAre) {
  // As studiomdl writes a static prop: poseToBone is the inverse of the (here turned and moved)
  // rest pose, so the skinning reduces to the identity.
  test::StudioFixtureDesc desc = test::CubeModelDesc(16.0f);
  desc.bones[0].pos = {5, -7, 3};
  desc.bones[0].quat = glm::angleAxis(glm::radians(30.0f), glm::normalize(glm::vec3(1, 2, 3)));
  const auto m = Load(test::WriteStudioModel(desc));
  Diagnostics d;
  const auto mesh = Build(m, 0, d);
  const auto& written = desc.bodyparts[0].models[0].meshes[0].vertices;
  ASSERT_EQ(mesh.vertices.size(), 24u);
  for (const StudioDrawVertex& v : mesh.vertices) {
    ExpectNear(v.pos, written.at(static_cast<std::size_t>(v.vvd_index)).pos, "position");
    ExpectNear(v.normal, written.at(static_cast<std::size_t>(v.vvd_index)).normal, "normal");
  }
}

TEST(StudioDrawMesh, FixupTableGivesTheSameMesh) {
  test::StudioFixtureDesc desc = test::CubeModelDesc(8.0f);
  const auto plain = Load(test::WriteStudioModel(desc));
  desc.lod_fixups = true;
  desc.num_lods = 2;
  const auto fixed = Load(test::WriteStudioModel(desc));
  Diagnostics d;
  const auto a = Build(plain, 0, d), b = Build(fixed, 0, d);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].pos, b.vertices[i].pos) << i;
    EXPECT_EQ(a.vertices[i].tangent, b.vertices[i].tangent) << i;
  }
  EXPECT_EQ(a.indices, b.indices);
}

TEST(StudioMaterials, CandidatesFollowStudiorendersJoin) {
  MdlFile mdl;
  mdl.textures = {"sub/Cube", "\\lead"};
  mdl.cdmaterials = {"models/test/", "\\models\\other", ""};
  EXPECT_EQ(StudioMaterialCandidates(mdl, 0),
            (std::vector<std::string>{"materials/models/test/sub/Cube.vmt", "materials/models/other/sub/Cube.vmt", "materials/sub/Cube.vmt"}));
  EXPECT_EQ(StudioMaterialCandidates(mdl, 1).at(0), "materials/models/test/lead.vmt");
  EXPECT_TRUE(StudioMaterialCandidates(mdl, 2).empty());
  EXPECT_TRUE(StudioMaterialCandidates(mdl, -1).empty());
}

}  // namespace
}  // namespace p9
