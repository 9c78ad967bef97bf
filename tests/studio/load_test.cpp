// The three files through the game filesystem: either slash, any case, the .vtx fallbacks, a
// missing sibling, and materials resolved in $cdmaterials order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "scratch_dir.h"
#include "filesystem/zip.h"
#include "studio/studiomodel.h"
#include "studio_writer.h"

namespace p9 {
namespace {

using ::testing::HasSubstr;

void Write(const std::filesystem::path& path, const std::vector<std::byte>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

FileSystem Mount(const std::filesystem::path& dir) {
  FileSystem fs;
  EXPECT_EQ(fs.AddDirectory(dir), "");
  return fs;
}

TEST(StudioLoad, ReadsTheSiblingsThroughTheFileSystem) {
  const auto dir = test::ScratchDir("studio", "load");
  ASSERT_TRUE(test::WriteStudioFixtureFiles(dir, "models/test/cube.mdl", test::WriteCubeModel()));
  const FileSystem fs = Mount(dir);
  Diagnostics d;
  const auto m = LoadStudioModel(fs, "Models\\Test\\CUBE.mdl", d);
  ASSERT_TRUE(m) << d.ToString();
  EXPECT_EQ(m->mdl_path, "Models\\Test\\CUBE.mdl");
  EXPECT_EQ(m->vvd.vertices.size(), 24u);
  EXPECT_EQ(m->vtx.bodyparts.size(), 1u);
}

TEST(StudioLoad, ReadsAModelFromAPakfile) {
  const auto f = test::WriteStudioModel(test::TwoBoneDesc());
  std::vector<ZipInput> inputs;
  for (const auto& file : test::StudioFixtureFiles("models/props/arm.mdl", f)) inputs.push_back({file.name, *file.bytes});
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip(inputs, ZipCompression::kDeflate, zip), "");
  FileSystem fs;
  ASSERT_EQ(fs.AddPakfile(std::move(zip), "maps/x.bsp"), "");
  Diagnostics d;
  const auto m = LoadStudioModel(fs, "models/props/arm.mdl", d);
  ASSERT_TRUE(m) << d.ToString();
  EXPECT_EQ(m->mdl.bones.size(), 2u);
}

TEST(StudioLoad, FallsBackToTheOtherVtxNames) {
  const auto dir = test::ScratchDir("studio", "fallback");
  const auto f = test::WriteCubeModel();
  Write(dir / "models/test/cube.mdl", f.mdl);
  Write(dir / "models/test/cube.vvd", f.vvd);
  Write(dir / "models/test/cube.vtx", f.vtx);
  auto bad = f.vtx;
  bad[0] = std::byte{9};
  Write(dir / "models/test/cube.dx80.vtx", bad);  // later in the order: never read
  Diagnostics d;
  EXPECT_TRUE(LoadStudioModel(Mount(dir), "models/test/cube.mdl", d)) << d.ToString();
  std::filesystem::remove(dir / "models/test/cube.vtx");
  Diagnostics d2;
  EXPECT_FALSE(LoadStudioModel(Mount(dir), "models/test/cube.mdl", d2));
  EXPECT_THAT(d2.ToString(), HasSubstr("models/test/cube.dx80.vtx: error: FileHeader_t: unsupported version 9"));
}

TEST(StudioLoad, MissingSiblingsAreNamed) {
  const auto dir = test::ScratchDir("studio", "missing");
  const auto f = test::WriteCubeModel();
  Write(dir / "models/test/cube.mdl", f.mdl);
  Diagnostics d;
  EXPECT_FALSE(LoadStudioModel(Mount(dir), "models/test/cube.mdl", d));
  EXPECT_THAT(d.ToString(), HasSubstr("models/test/cube.vvd: error: not found in the game's search paths"));
  EXPECT_THAT(d.ToString(), HasSubstr("models/test/cube.dx90.vtx: error: not found in the game's search paths (nor models/test/cube.vtx"));
  Diagnostics d3;
  EXPECT_FALSE(LoadStudioModel(Mount(dir), "models/test/none.mdl", d3));
  EXPECT_THAT(d3.ToString(), HasSubstr("models/test/none.mdl: error: not found"));
}

TEST(StudioLoad, MaterialsResolveInCdmaterialsOrder) {
  const auto dir = test::ScratchDir("studio", "materials");
  Write(dir / "materials/models/Other/sub/cube.vmt", {std::byte{'x'}});
  Write(dir / "materials/models/third/sub/cube.vmt", {std::byte{'x'}});
  MdlFile mdl;
  mdl.textures = {"sub/cube", "gone"};
  mdl.cdmaterials = {"models/test/", "models/other", "models/third/"};
  const FileSystem fs = Mount(dir);
  EXPECT_EQ(ResolveStudioMaterial(mdl, 0, fs), "materials/models/other/sub/cube.vmt");
  EXPECT_EQ(ResolveStudioMaterial(mdl, 1, fs), std::nullopt);
}

}  // namespace
}  // namespace p9
