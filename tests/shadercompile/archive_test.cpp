// Combo archives: round trip, the archive the build produced, on-demand compilation.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "shadercompile/archive.h"
#include "shadercompile/compiler.h"
#include "tinted_ps30.inc"

#include "scratch_dir.h"
#include "shader_source.h"

namespace p9 {
namespace {

TEST(ComboArchive, RoundTrip) {
  ComboHeader header = ParseComboHeader("// STATIC: \"S\" \"0..1\"\n// DYNAMIC: \"D\" \"0..2\"\n", "f", Profile::kVs30, nullptr);
  ComboArchive archive("round_vs30", Profile::kVs30, header);
  archive.Add(4, {0x07230203u, 1, 2, 3});
  archive.Add(0, {0x07230203u, 9});
  std::string error;
  auto back = ComboArchive::Parse(archive.Serialize(), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->shader_name(), "round_vs30");
  EXPECT_EQ(back->profile(), Profile::kVs30);
  EXPECT_EQ(back->stage(), ShaderStage::kVertex);
  ASSERT_EQ(back->header().statics.size(), 1u);
  EXPECT_EQ(back->header().dynamics[0].max, 2);
  const auto combo4 = back->Find(3, 1);
  ASSERT_EQ(combo4.size(), 4u);
  EXPECT_EQ(combo4[3], 3u);
  EXPECT_EQ(back->Find(0).size(), 2u);
  EXPECT_TRUE(back->Find(1).empty());
}

TEST(ComboArchive, RejectsCorruptFiles) {
  std::string error;
  const std::vector<std::uint8_t> junk{1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_FALSE(ComboArchive::Parse(junk, &error));
  EXPECT_NE(error.find("magic"), std::string::npos);
  ComboArchive archive("t", Profile::kPs30, {});
  archive.Add(0, {1, 2, 3});
  std::vector<std::uint8_t> bytes = archive.Serialize();
  bytes.resize(bytes.size() - 4);  // cut the SPIR-V short
  EXPECT_FALSE(ComboArchive::Parse(bytes, &error));
}

TEST(ComboArchive, BuildProducedArchiveHasEveryNonSkippedCombo) {
  std::string error;
  auto archive = ComboArchive::ReadFile(std::string(P9_TEST_SHADER_DIR) + "/tinted_ps30.p9ca", &error);
  ASSERT_TRUE(archive) << error;
  EXPECT_EQ(archive->entries().size(), 7u);
  tinted_ps30_Static_Index s;
  s.SetTINT(1);
  tinted_ps30_Dynamic_Index d;
  d.SetLAYERS(3);
  const auto spirv = archive->Find(s.GetIndex(), d.GetIndex());
  ASSERT_FALSE(spirv.empty());
  EXPECT_EQ(spirv[0], 0x07230203u);  // SPIR-V magic
  s.SetTINT(0);
  EXPECT_TRUE(archive->Find(s.GetIndex(), d.GetIndex()).empty());  // skipped combo
}

TEST(ComboArchive, CompileWriteReadMatches) {
  const ShaderCompileResult result = CompileShaderCombos(ReadSource("tinted_ps30.glsl"), "tinted_ps30.glsl", {});
  ASSERT_TRUE(result.ok);
  EXPECT_EQ(result.combos_compiled, 7);
  EXPECT_EQ(result.combos_skipped, 1);
  const std::string path = (test::ScratchDir("shadercompile_tests", "archive_roundtrip") / "tinted_ps30.p9ca").string();
  std::string error;
  ASSERT_TRUE(result.archive.WriteFile(path, &error)) << error;
  auto back = ComboArchive::ReadFile(path, &error);
  ASSERT_TRUE(back) << error;
  for (const auto& entry : result.archive.entries()) {
    const auto words = back->Find(entry.combo_index);
    EXPECT_EQ(std::vector<std::uint32_t>(words.begin(), words.end()), entry.spirv);
  }
  std::filesystem::remove(path);
}

// WriteFile goes through tier1's atomic writer: a temporary of its own per write (a fixed
// `<archive>.tmp`, another build's or a killed one's, is in nobody's way), and a write that fails
// part-way (past the file-size limit, RLIMIT_FSIZE, which stops root too) names the file and leaves
// the earlier archive as it was, with no temporary beside it.
TEST(ComboArchive, WriteFileIsAtomicAndReportsAFailedWrite) {
  const auto dir = test::ScratchDir("shadercompile_tests", "archive_write");
  std::filesystem::create_directories(dir / "tinted_ps30.p9ca.tmp");  // what a parallel build's temporary was named
  const std::string path = (dir / "tinted_ps30.p9ca").string();
  ComboArchive small("tinted_ps30", Profile::kPs30, {});
  small.Add(0, {0x07230203u, 1});
  std::string error;
  ASSERT_TRUE(small.WriteFile(path, &error)) << error;
  const std::vector<std::uint8_t> old = small.Serialize();

  const ShaderCompileResult result = CompileShaderCombos(ReadSource("tinted_ps30.glsl"), "tinted_ps30.glsl", {});
  ASSERT_TRUE(result.ok);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = static_cast<rlim_t>(result.archive.Serialize().size() / 2);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const bool written = result.archive.WriteFile(path, &error);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, previous);

  EXPECT_FALSE(written);
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  std::ifstream in(path, std::ios::binary);
  EXPECT_EQ(std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), old);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2) << "the archive and the old .tmp folder only";
  std::filesystem::remove_all(dir);
}

TEST(ComboArchive, BrokenComboFailsWithItsCombo) {
  const ShaderCompileResult result = CompileShaderCombos(ReadSource("broken/broken_ps20.glsl"), "broken_ps20.glsl", {});
  EXPECT_FALSE(result.ok);
  ASSERT_FALSE(result.diagnostics.empty());
  EXPECT_EQ(result.profile, Profile::kPs20);
  EXPECT_EQ(result.diagnostics[0].line, 11);
  EXPECT_NE(result.diagnostics[0].message.find("[combo LOOP=1]"), std::string::npos);
}

TEST(ComboCache, CompilesOnDemandAndCaches) {
  ComboCache cache(ReadSource("tinted_ps30.glsl"), "tinted_ps30.glsl", Profile::kPs30);
  const auto first = cache.Get(4, 2);
  ASSERT_FALSE(first.empty());
  const auto again = cache.Get(4, 2);
  EXPECT_EQ(first.data(), again.data());  // cached, not recompiled
  EXPECT_TRUE(cache.Get(0, 3).empty());   // skipped
  EXPECT_TRUE(cache.Get(8, 0).empty());   // out of range
}

TEST(ResolveProfile, DeclaredSuffixAndExtension) {
  EXPECT_EQ(ResolveProfile("// PROFILE: vs_2_0\n", "x_ps30.glsl", std::nullopt), Profile::kVs20);
  EXPECT_EQ(ResolveProfile("", "dir/water_ps20b.glsl", std::nullopt), Profile::kPs2b);
  EXPECT_EQ(ResolveProfile("", "model.vert", std::nullopt), Profile::kVs30);
  EXPECT_EQ(ResolveProfile("", "model.glsl", std::nullopt), std::nullopt);
  EXPECT_EQ(ResolveProfile("", "model.glsl", Profile::kPs20), Profile::kPs20);
}

}  // namespace
}  // namespace p9
