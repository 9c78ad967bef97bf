// Every field the fixture writer puts into the three files, read back.
#include <gtest/gtest.h>

#include "studio/mdl.h"
#include "studio/vtx.h"
#include "studio/vvd.h"
#include "studio_writer.h"

namespace p9 {
namespace {

TEST(StudioReader, MdlHeaderBonesTexturesSkinsAndBodyPartsReadBack) {
  test::StudioFixtureDesc desc = test::TwoBodyPartsDesc();
  desc.version = 44;
  desc.eye_position = {1, 2, 3};
  desc.cdmaterials = {"models/test/", "models/other"};
  const auto f = test::WriteStudioModel(desc);
  Diagnostics d;
  const auto mdl = ReadMdl(f.mdl, "cube.mdl", d);
  ASSERT_TRUE(mdl) << d.ToString();
  EXPECT_TRUE(d.Empty()) << d.ToString();
  EXPECT_EQ(mdl->version, 44);
  EXPECT_EQ(mdl->checksum, 0x1234ABCD);
  EXPECT_EQ(mdl->name, "test/twoparts.mdl");
  EXPECT_EQ(mdl->flags, 0x10);
  EXPECT_EQ(mdl->eye_position, glm::vec3(1, 2, 3));
  EXPECT_EQ(mdl->illum_position, glm::vec3(0, 0, 1));
  EXPECT_EQ(mdl->hull_min, glm::vec3(-16));
  EXPECT_EQ(mdl->hull_max, glm::vec3(16));
  EXPECT_EQ(mdl->view_min, glm::vec3(-16));
  EXPECT_EQ(mdl->view_max, glm::vec3(16));
  ASSERT_EQ(mdl->bones.size(), 1u);
  EXPECT_EQ(mdl->bones[0].name, "root");
  EXPECT_EQ(mdl->bones[0].parent, -1);
  EXPECT_EQ(mdl->bones[0].pose_to_bone, (std::array<float, 12>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(mdl->textures, (std::vector<std::string>{"cube", "hat", "cube_red"}));
  EXPECT_EQ(mdl->cdmaterials, (std::vector<std::string>{"models/test/", "models/other"}));
  EXPECT_EQ(mdl->skins, (std::vector<std::vector<int>>{{0, 1}, {2, 1}}));
  ASSERT_EQ(mdl->bodyparts.size(), 2u);
  EXPECT_EQ(mdl->bodyparts[0].name, "body");
  EXPECT_EQ(mdl->bodyparts[0].base, 1);
  EXPECT_EQ(mdl->bodyparts[1].name, "hat");
  EXPECT_EQ(mdl->bodyparts[1].base, 1);  // the product of the earlier parts' model counts
  ASSERT_EQ(mdl->bodyparts[1].models.size(), 2u);
  const StudioModel& cube = mdl->bodyparts[0].models[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_EQ(cube.num_vertices, 24);
  EXPECT_EQ(cube.vertex_index, 0);
  ASSERT_EQ(cube.meshes.size(), 1u);
  EXPECT_EQ(cube.meshes[0].material, 0);
  EXPECT_EQ(cube.meshes[0].num_vertices, 24);
  EXPECT_EQ(cube.meshes[0].vertex_offset, 0);
  const StudioModel& hat = mdl->bodyparts[1].models[0];
  EXPECT_EQ(hat.name, "hat");
  EXPECT_EQ(hat.vertex_index, 24);  // vertexindex 24 * 48 bytes
  EXPECT_EQ(hat.meshes.at(0).material, 1);
  EXPECT_EQ(mdl->bodyparts[1].models[1].name, "none");
  EXPECT_TRUE(mdl->bodyparts[1].models[1].meshes.empty());
}

TEST(StudioReader, BoneRestPoseAndPoseToBoneReadBack) {
  const auto f = test::WriteStudioModel(test::TwoBoneDesc());
  Diagnostics d;
  const auto mdl = ReadMdl(f.mdl, "twobone.mdl", d);
  ASSERT_TRUE(mdl) << d.ToString();
  ASSERT_EQ(mdl->bones.size(), 2u);
  EXPECT_EQ(mdl->bones[1].name, "arm");
  EXPECT_EQ(mdl->bones[1].parent, 0);
  EXPECT_EQ(mdl->bones[1].pos, glm::vec3(10, 0, 0));
  const float s = std::sqrt(0.5f);
  EXPECT_NEAR(mdl->bones[1].quat.w, s, 1e-6);
  EXPECT_NEAR(mdl->bones[1].quat.y, s, 1e-6);
  EXPECT_NEAR(mdl->bones[0].quat.z, s, 1e-6);
  EXPECT_EQ(mdl->bones[1].pose_to_bone, (std::array<float, 12>{1, 0, 0, -10, 0, 1, 0, 0, 0, 0, 1, 0}));
}

TEST(StudioReader, VvdVerticesAndTangentsReadBack) {
  const auto desc = test::CubeModelDesc(16.0f);
  const auto f = test::WriteStudioModel(desc);
  Diagnostics d;
  const auto vvd = ReadVvd(f.vvd, "cube.vvd", d);
  ASSERT_TRUE(vvd) << d.ToString();
  EXPECT_EQ(vvd->version, 4);
  EXPECT_EQ(vvd->checksum, 0x1234ABCD);
  EXPECT_EQ(vvd->num_lods, 1);
  EXPECT_EQ(vvd->lod_vertices[0], 24);
  EXPECT_EQ(vvd->num_fixups, 0);
  const auto& written = desc.bodyparts[0].models[0].meshes[0].vertices;
  ASSERT_EQ(vvd->vertices.size(), 24u);
  ASSERT_EQ(vvd->tangents.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(vvd->vertices[i].pos, written[i].pos) << i;
    EXPECT_EQ(vvd->vertices[i].normal, written[i].normal) << i;
    EXPECT_EQ(vvd->vertices[i].uv, written[i].uv) << i;
    EXPECT_EQ(vvd->vertices[i].num_bones, 1);
    EXPECT_EQ(vvd->vertices[i].weights[0], 1.0f);
    EXPECT_EQ(vvd->tangents[i], written[i].tangent) << i;
  }
  EXPECT_EQ(vvd->vertices[0].pos, glm::vec3(16, -16, -16));  // +X face, corner (-u, -v)
}

TEST(StudioReader, VvdFixupTableRestoresLod0Order) {
  test::StudioFixtureDesc desc = test::CubeModelDesc(16.0f);
  desc.lod_fixups = true;
  desc.num_lods = 2;
  const auto f = test::WriteStudioModel(desc);
  Diagnostics d;
  const auto vvd = ReadVvd(f.vvd, "cube.vvd", d);
  ASSERT_TRUE(vvd) << d.ToString();
  EXPECT_EQ(vvd->num_fixups, 2);
  EXPECT_EQ(vvd->num_lods, 2);
  EXPECT_EQ(vvd->lod_vertices[1], 12);
  const auto& written = desc.bodyparts[0].models[0].meshes[0].vertices;
  ASSERT_EQ(vvd->vertices.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(vvd->vertices[i].pos, written[i].pos) << i;
    EXPECT_EQ(vvd->tangents[i], written[i].tangent) << i;
  }
}

TEST(StudioReader, VtxHierarchyReadsBack) {
  const auto f = test::WriteStudioModel(test::TwoBodyPartsDesc());
  Diagnostics d;
  const auto vtx = ReadVtx(f.vtx, "cube.dx90.vtx", d);
  ASSERT_TRUE(vtx) << d.ToString();
  EXPECT_EQ(vtx->version, 7);
  EXPECT_EQ(vtx->checksum, 0x1234ABCD);
  EXPECT_EQ(vtx->num_lods, 1);
  EXPECT_EQ(vtx->vert_cache_size, 24);
  EXPECT_EQ(vtx->max_bones_per_strip, 53);
  EXPECT_EQ(vtx->max_bones_per_tri, 9);
  EXPECT_EQ(vtx->max_bones_per_vert, 3);
  ASSERT_EQ(vtx->bodyparts.size(), 2u);
  ASSERT_EQ(vtx->bodyparts[1].models.size(), 2u);
  EXPECT_TRUE(vtx->bodyparts[1].models[1].lods.at(0).meshes.empty());
  const VtxModelLod& lod = vtx->bodyparts[0].models.at(0).lods.at(0);
  ASSERT_EQ(lod.meshes.size(), 1u);
  ASSERT_EQ(lod.meshes[0].strip_groups.size(), 1u);
  const VtxStripGroup& g = lod.meshes[0].strip_groups[0];
  EXPECT_EQ(g.flags, 0x02);
  ASSERT_EQ(g.vertices.size(), 24u);
  ASSERT_EQ(g.indices.size(), 36u);
  // First-use order of the triangles (0,2,1), (0,3,2): mesh vertices 0, 2, 1, 3.
  EXPECT_EQ(g.vertices[0].orig_mesh_vert_id, 0);
  EXPECT_EQ(g.vertices[1].orig_mesh_vert_id, 2);
  EXPECT_EQ(g.vertices[2].orig_mesh_vert_id, 1);
  EXPECT_EQ(g.vertices[3].orig_mesh_vert_id, 3);
  EXPECT_EQ(g.vertices[0].num_bones, 1);
  EXPECT_EQ((std::vector<std::uint16_t>(g.indices.begin(), g.indices.begin() + 6)), (std::vector<std::uint16_t>{0, 1, 2, 0, 3, 1}));
  ASSERT_EQ(g.strips.size(), 1u);
  EXPECT_EQ(g.strips[0].num_indices, 36);
  EXPECT_EQ(g.strips[0].num_vertices, 24);
  EXPECT_EQ(g.strips[0].flags, kVtxStripIsTriList);
}

TEST(StudioReader, VtxOfTheLaterBranchesWithTopologyFieldsReadsToo) {
  test::StudioFixtureDesc desc = test::CubeModelDesc();
  desc.strips_per_group = 2;
  Diagnostics d;
  const auto sdk = ReadVtx(test::WriteStudioModel(desc).vtx, "cube.dx90.vtx", d);
  ASSERT_TRUE(sdk) << d.ToString();
  EXPECT_FALSE(sdk->topology_extension);
  desc.vtx_topology = true;
  const auto later = ReadVtx(test::WriteStudioModel(desc).vtx, "cube.vtx", d);
  ASSERT_TRUE(later) << d.ToString();
  EXPECT_TRUE(d.Empty()) << d.ToString();
  EXPECT_TRUE(later->topology_extension);
  for (const auto* vtx : {&*sdk, &*later}) {
    const VtxStripGroup& g = vtx->bodyparts.at(0).models.at(0).lods.at(0).meshes.at(0).strip_groups.at(0);
    ASSERT_EQ(g.strips.size(), 2u);
    EXPECT_EQ(g.strips[0].num_indices, 18);
    EXPECT_EQ(g.strips[1].index_offset, 18);
    EXPECT_EQ(g.strips[1].num_indices, 18);
    EXPECT_EQ(g.strips[1].flags, kVtxStripIsTriList);
  }
}

}  // namespace
}  // namespace p9
