// Outputs are replaced atomically: a file at a time, or a set of files that all change at Commit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tier1/atomicfile.h"

namespace p9 {
namespace {

std::filesystem::path Dir(const char* name) {
  const auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "atomicfile_tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t FileCount(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) n += entry.is_regular_file() ? 1u : 0u;
  return n;
}

TEST(StagedFilesTest, NothingChangesUntilCommit) {
  const auto dir = Dir("commit");
  ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "old a"), "");
  {
    StagedFiles staged;
    ASSERT_EQ(staged.Stage(dir / "a.txt", "new a"), "");
    ASSERT_EQ(staged.Stage(dir / "sub" / "b.txt", "new b"), "");
    std::ofstream(staged.StagePath(dir / "c.bin"), std::ios::binary) << "new c";
    EXPECT_EQ(Read(dir / "a.txt"), "old a");
    EXPECT_FALSE(std::filesystem::exists(dir / "sub" / "b.txt"));
    EXPECT_EQ(staged.Count(), 3u);
    ASSERT_EQ(staged.Commit(), "");
    EXPECT_EQ(staged.Count(), 0u);
  }
  EXPECT_EQ(Read(dir / "a.txt"), "new a");
  EXPECT_EQ(Read(dir / "sub" / "b.txt"), "new b");
  EXPECT_EQ(Read(dir / "c.bin"), "new c");
  EXPECT_EQ(FileCount(dir), 3u) << "no temporaries left";
}

TEST(StagedFilesTest, AbandonedStagingLeavesEarlierOutputsAndNoTemporaries) {
  const auto dir = Dir("abandon");
  ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "old a"), "");
  {
    StagedFiles staged;
    ASSERT_EQ(staged.Stage(dir / "a.txt", "new a"), "");
    std::ofstream(staged.StagePath(dir / "b.bin"), std::ios::binary) << "partial";
    // a later step fails: no Commit()
  }
  EXPECT_EQ(Read(dir / "a.txt"), "old a");
  EXPECT_FALSE(std::filesystem::exists(dir / "b.bin"));
  EXPECT_EQ(FileCount(dir), 1u);
}

TEST(StagedFilesTest, CommitFailureNamesTheTarget) {
  const auto dir = Dir("failure");
  StagedFiles staged;
  const auto target = dir / "never.bin";
  staged.StagePath(target);  // nothing is written there, so the rename fails
  const std::string error = staged.Commit();
  EXPECT_NE(error.find("never.bin"), std::string::npos) << error;
  EXPECT_NE(staged.Stage("/proc/no_such_dir/x.txt", "x"), "") << "an unwritable target is an error at Stage";
}

}  // namespace
}  // namespace p9
