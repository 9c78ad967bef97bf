// The render cache's stamp covers the build: a changed byte in the engine library, the shader
// library or one of its combo archives gives another stamp, so a rebuilt light model or shader
// never draws with cubemaps an earlier build baked (the cache under build/ outlives builds).
#include <gtest/gtest.h>

#include <fstream>

#include "engine/renderer.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

void Write(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(BuildStamp, CoversTheEngineTheShaderLibraryAndItsArchives) {
  const auto dir = test::ScratchDir("render_tests", "stamp");
  Write(dir / "libp9_engine.so", "engine v1");
  Write(dir / "libp9_stdshaders.so", "shaders v1");
  Write(dir / "p9_stdshaders" / "a_ps30.p9ca", "archive a");
  Write(dir / "p9_stdshaders" / "include" / "b.inc", "archive b");
  Write(dir / "libp9_unrelated.so", "not drawn with");
  const std::string first = BuildBinariesStamp(dir);
  EXPECT_NE(first.find("libp9_engine.so:9:"), std::string::npos) << first;
  EXPECT_NE(first.find("libp9_stdshaders.so:10:"), std::string::npos) << first;
  EXPECT_NE(first.find("p9_stdshaders/a_ps30.p9ca:9:"), std::string::npos) << first;
  EXPECT_NE(first.find("p9_stdshaders/include/b.inc:9:"), std::string::npos) << first;
  EXPECT_EQ(first.find("unrelated"), std::string::npos) << first;
  EXPECT_EQ(BuildBinariesStamp(dir), first) << "the same bytes, the same stamp";
  for (const char* changed : {"libp9_engine.so", "libp9_stdshaders.so", "p9_stdshaders/a_ps30.p9ca"}) {
    const std::string before = BuildBinariesStamp(dir);
    Write(dir / changed, "changed, same size?");
    EXPECT_NE(BuildBinariesStamp(dir), before) << changed;
  }
  // One byte changed in place, the size kept: the contents count, not only the sizes.
  Write(dir / "p9_stdshaders" / "include" / "b.inc", "archive c");
  EXPECT_NE(BuildBinariesStamp(dir).find("b.inc:9:"), std::string::npos);
  Write(dir / "p9_stdshaders" / "include" / "b.inc", "archive b");
  const std::string restored = BuildBinariesStamp(dir);
  Write(dir / "p9_stdshaders" / "include" / "b.inc", "archive c");
  EXPECT_NE(BuildBinariesStamp(dir), restored);
}

// The live stamp: the renderer's own build folder, and every stamp depends on it.
TEST(BuildStamp, TheLoadedBuildIsPartOfEveryStamp) {
  const std::filesystem::path lib = std::filesystem::path(P9_TEST_BINARY_DIR) / "lib";
  EXPECT_EQ(LoadedBuildStamp(), BuildBinariesStamp(lib)) << "libp9_engine.so is loaded from " << lib;
  EXPECT_NE(LoadedBuildStamp().find("p9_stdshaders/lightmappedgeneric_ps30.p9ca:"), std::string::npos) << LoadedBuildStamp();
  RenderSetup setup;
  const std::filesystem::path vmf = std::filesystem::path(P9_TEST_SOURCE_DIR) / "scenes" / "box_room.vmf";
  EXPECT_EQ(BuildStamp(vmf, setup), BuildStamp(vmf, setup, LoadedBuildStamp()));
  EXPECT_NE(BuildStamp(vmf, setup, "libp9_engine.so:9:1;"), BuildStamp(vmf, setup, "libp9_engine.so:9:2;")) << "a rebuilt library, another stamp";
}

}  // namespace
}  // namespace p9
