// Bad files get one clear error naming the file, the structure, the index and the value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>

#include "studio/studiomodel.h"
#include "studio_writer.h"

namespace p9 {
namespace {

using ::testing::HasSubstr;

void Put32(std::vector<std::byte>& bytes, std::size_t at, std::int32_t v) {
  const auto u = std::bit_cast<std::uint32_t>(v);
  for (std::size_t i = 0; i < 4; ++i) bytes.at(at + i) = static_cast<std::byte>((u >> (8 * i)) & 0xFF);
}
void Put16(std::vector<std::byte>& bytes, std::size_t at, std::uint16_t v) {
  bytes.at(at) = static_cast<std::byte>(v & 0xFF);
  bytes.at(at + 1) = static_cast<std::byte>(v >> 8);
}

// Loads the triple as models/test/cube.mdl; returns the diagnostics' text (the load must fail).
std::string LoadError(const test::StudioFixture& f) {
  Diagnostics d;
  const auto m = LoadStudioModelFromBytes("models/test/cube.mdl", f.mdl, f.vvd, f.vtx, d);
  EXPECT_FALSE(m) << "the load succeeded";
  EXPECT_TRUE(d.HasErrors());
  return d.ToString();
}

TEST(StudioErrors, ChecksumMismatchNamesAllThreeFiles) {
  auto f = test::WriteCubeModel();
  Put32(f.vvd, 8, 77);
  const std::string e = LoadError(f);
  EXPECT_THAT(e, HasSubstr("checksums differ: models/test/cube.mdl has 305441741, models/test/cube.vvd has 77, "
                           "models/test/cube.dx90.vtx has 305441741"));
}

TEST(StudioErrors, VtxChecksumMismatchIsRefusedToo) {
  auto f = test::WriteCubeModel();
  Put32(f.vtx, 16, 5);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.dx90.vtx has 5"));
}

TEST(StudioErrors, TruncatedFiles) {
  const auto good = test::WriteCubeModel();
  auto f = good;
  f.mdl.resize(200);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.mdl: error: truncated header: 200 bytes, studiohdr_t is 408"));
  f = good;
  f.mdl.resize(f.mdl.size() - 8);
  EXPECT_THAT(LoadError(f), HasSubstr("truncated file: studiohdr_t length is " + std::to_string(good.mdl.size())));
  f = good;
  f.vvd.resize(f.layout.vvd_vertices + 48 * 10);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.vvd: error: vertexFileHeader_t: vertexDataStart"));
  f = good;
  f.vvd.resize(f.layout.vvd_tangents + 16 * 20);
  EXPECT_THAT(LoadError(f), HasSubstr("tangents (Vector4D): 24 records of 16 bytes at offset " + std::to_string(good.layout.vvd_tangents) +
                                      " run past the end of the file"));
  f = good;
  f.vtx.resize(f.layout.vtx_first_indices + 10);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.dx90.vtx: error: bodypart 0 model 0 lod 0 mesh 0 stripgroup 0 indices "
                                      "(unsigned short): 36 records of 2 bytes"));
  f = good;
  f.vtx.resize(20);
  EXPECT_THAT(LoadError(f), HasSubstr("truncated header: 20 bytes, FileHeader_t is 36"));
}

TEST(StudioErrors, BadOffsets) {
  auto f = test::WriteCubeModel();
  Put32(f.mdl, 236, 1000000);  // bodypartindex
  EXPECT_THAT(LoadError(f), HasSubstr("body parts (mstudiobodyparts_t): 1 records of 16 bytes at offset 1000000 run past the end"));
  f = test::WriteCubeModel();
  Put32(f.mdl, f.layout.mdl_bones, -100000);  // the root bone's sznameindex
  EXPECT_THAT(LoadError(f), HasSubstr("bone[0]: name offset " + std::to_string(static_cast<long>(f.layout.mdl_bones) - 100000) +
                                      " is outside the file"));
  f = test::WriteCubeModel();
  Put32(f.vtx, f.layout.vtx_first_strip_group + 4, 1 << 20);  // vertOffset
  EXPECT_THAT(LoadError(f), HasSubstr("stripgroup 0 vertices (Vertex_t): 24 records of 9 bytes at offset"));
}

TEST(StudioErrors, BoneParentOutOfRange) {
  auto f = test::WriteStudioModel(test::TwoBoneDesc());
  Put32(f.mdl, f.layout.mdl_bones + 216 + 4, 5);
  EXPECT_THAT(LoadError(f), HasSubstr("bone[1] ('arm'): parent 5 is out of range (1 earlier bones; -1 for a root)"));
  Put32(f.mdl, f.layout.mdl_bones + 216 + 4, 1);  // itself
  EXPECT_THAT(LoadError(f), HasSubstr("bone[1] ('arm'): parent 1 is out of range"));
}

TEST(StudioErrors, SkinTextureOutOfRange) {
  auto f = test::WriteCubeModel();
  Put16(f.mdl, f.layout.mdl_skins, 7);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.mdl: error: skin family[0] reference 0: texture 7 is out of range (1 textures)"));
}

TEST(StudioErrors, SkinFamiliesPastTheFile) {
  // Found by fuzz_mdl: families without references once made a huge empty table.
  auto f = test::WriteStudioModel(test::TwoBoneDesc());
  Put32(f.mdl, 220, 0);       // numskinref
  Put32(f.mdl, 224, 249856);  // numskinfamilies
  EXPECT_THAT(LoadError(f), HasSubstr("skin table (short): 249856 records of 2 bytes at offset " + std::to_string(f.layout.mdl_skins) +
                                      " run past the end of the file"));
}

TEST(StudioErrors, MeshMaterialOutOfRange) {
  auto f = test::WriteCubeModel();
  Put32(f.mdl, f.layout.mdl_first_mesh, 3);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.mdl: error: bodypart 0 model 0 mesh 0: material 3 is out of range (1 skin references)"));
}

TEST(StudioErrors, VtxIndexPastStripGroupVertices) {
  auto f = test::WriteCubeModel();
  Put16(f.vtx, f.layout.vtx_first_indices + 2 * 5, 999);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.dx90.vtx: error: bodypart 0 model 0 lod 0 mesh 0 stripgroup 0 index 5: "
                                      "vertex 999 is out of range (24 strip group vertices)"));
}

TEST(StudioErrors, OrigMeshVertIdPastTheMesh) {
  auto f = test::WriteCubeModel();
  Put16(f.vtx, f.layout.vtx_first_vertices + 9 * 3 + 4, 24);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.dx90.vtx: error: bodypart 0 model 0 lod 0 mesh 0 stripgroup 0 vertex 3: "
                                      "origMeshVertID 24 is out of range (24 vertices in the mesh of models/test/cube.mdl)"));
}

TEST(StudioErrors, VvdBoneOutOfRange) {
  auto f = test::WriteCubeModel();
  f.vvd.at(f.layout.vvd_vertices + 48 * 2 + 12) = std::byte{4};
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.vvd: error: vertex 2 weight 0: bone 4 is out of range (1 bones in models/test/cube.mdl)"));
}

TEST(StudioErrors, StripRangeAndFixupTable) {
  auto f = test::WriteCubeModel();
  Put32(f.vtx, f.layout.vtx_first_strip, 40);  // numIndices past the group's 36
  EXPECT_THAT(LoadError(f), HasSubstr("stripgroup 0 strip 0: indices 0+40 or vertices 0+24 are out of range (the strip group has 36 indices, 24 vertices)"));
  test::StudioFixtureDesc desc = test::CubeModelDesc();
  desc.lod_fixups = true;
  f = test::WriteStudioModel(desc);
  Put32(f.vvd, f.layout.vvd_fixups + 12 + 8, 100);  // fixup 1's count
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.vvd: error: fixup[1]: vertices 0+100 are out of range (the file holds 24 vertices)"));
}

TEST(StudioErrors, HierarchyMismatchBetweenFiles) {
  const auto cube = test::WriteCubeModel();
  const auto two = test::WriteStudioModel(test::TwoBodyPartsDesc());
  test::StudioFixture f{cube.mdl, cube.vvd, two.vtx, cube.layout};
  Put32(f.vtx, 16, 0x1234ABCD);
  EXPECT_THAT(LoadError(f), HasSubstr("models/test/cube.dx90.vtx: error: 2 body parts, models/test/cube.mdl has 1"));
}

TEST(StudioErrors, NotStudioFiles) {
  auto f = test::WriteCubeModel();
  f.mdl[0] = std::byte{'X'};
  EXPECT_THAT(LoadError(f), HasSubstr("not a Source model (the file does not start with \"IDST\")"));
  f = test::WriteCubeModel();
  Put32(f.mdl, 4, 37);
  EXPECT_THAT(LoadError(f), HasSubstr("unsupported version 37 (44 to 49 are read)"));
  f = test::WriteCubeModel();
  Put32(f.vtx, 0, 6);
  EXPECT_THAT(LoadError(f), HasSubstr("FileHeader_t: unsupported version 6"));
}

}  // namespace
}  // namespace p9
