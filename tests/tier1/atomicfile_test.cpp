// Outputs are replaced atomically: a file at a time, or a set of files that all change at Commit.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tier1/atomicfile.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

std::filesystem::path Dir(const char* name) { return test::ScratchDir("atomicfile_tests", name); }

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

unsigned Mode(const std::filesystem::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_mode & 07777 : 07777;
}

// Sets the umask for one scope (the process's; the tests of this executable run one at a time).
class ScopedUmask {
 public:
  explicit ScopedUmask(mode_t mask) : old_(::umask(mask)) {}
  ~ScopedUmask() { ::umask(old_); }
  ScopedUmask(const ScopedUmask&) = delete;
  ScopedUmask& operator=(const ScopedUmask&) = delete;

 private:
  mode_t old_;
};

TEST(AtomicFileMode, NewFilesFollowTheUmask) {
  const auto dir = Dir("mode_new");
  const ScopedUmask mask(027);
  ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "a"), "");
  EXPECT_EQ(Mode(dir / "a.txt"), 0640u);
  StagedFiles staged;
  ASSERT_EQ(staged.Stage(dir / "b.txt", "b"), "");
  std::ofstream(staged.StagePath(dir / "c.bin"), std::ios::binary) << "c";
  ASSERT_EQ(staged.Commit(), "");
  EXPECT_EQ(Mode(dir / "b.txt"), 0640u);
  EXPECT_EQ(Mode(dir / "c.bin"), 0640u);
}

TEST(AtomicFileMode, AReplacedFileKeepsItsMode) {
  const auto dir = Dir("mode_kept");
  const ScopedUmask mask(022);
  for (const char* name : {"a.txt", "b.txt", "c.bin"}) std::ofstream(dir / name) << "old";
  ASSERT_EQ(::chmod((dir / "a.txt").c_str(), 0600), 0);
  ASSERT_EQ(::chmod((dir / "b.txt").c_str(), 0751), 0);
  ASSERT_EQ(::chmod((dir / "c.bin").c_str(), 0604), 0);
  ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "new"), "");
  StagedFiles staged;
  ASSERT_EQ(staged.Stage(dir / "b.txt", "new"), "");
  std::ofstream(staged.StagePath(dir / "c.bin"), std::ios::binary) << "new";
  ASSERT_EQ(staged.Commit(), "");
  EXPECT_EQ(Read(dir / "a.txt"), "new");
  EXPECT_EQ(Mode(dir / "a.txt"), 0600u);
  EXPECT_EQ(Mode(dir / "b.txt"), 0751u);
  EXPECT_EQ(Mode(dir / "c.bin"), 0604u);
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

// --- Interrupted commits -------------------------------------------------------------------------
// The child is tests/tier1/atomicfile_child.cpp (fork + exec with P9_FAULT_INJECT set), so it is
// really killed part-way (SIGKILL: no destructors run) rather than simulated. It stages four
// files, "new 0".."new 3", over a folder holding "old 0".."old 3", in two sub-folders, and commits.

constexpr int kFiles = 4;

std::filesystem::path Target(const std::filesystem::path& dir, int i) {
  return dir / (i % 2 == 0 ? "even" : "odd") / ("f" + std::to_string(i) + ".txt");
}

void WriteOld(const std::filesystem::path& dir) {
  for (int i = 0; i < kFiles; ++i) ASSERT_EQ(WriteFileAtomically(Target(dir, i), "old " + std::to_string(i)), "");
}

// How many targets hold the new bytes (-1 when one holds neither old nor new).
int NewCount(const std::filesystem::path& dir) {
  int n = 0;
  for (int i = 0; i < kFiles; ++i) {
    const std::string text = Read(Target(dir, i));
    if (text == "new " + std::to_string(i)) ++n;
    else if (text != "old " + std::to_string(i)) return -1;
  }
  return n;
}

std::size_t Temporaries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    n += entry.path().filename().string().find(".p9tmp-") != std::string::npos ? 1u : 0u;
  return n;
}

// Runs the child with P9_FAULT_INJECT=fault; returns the wait status.
int RunChild(const std::filesystem::path& dir, const std::string& fault) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("P9_FAULT_INJECT", fault.c_str(), 1);
    const char* argv[] = {P9_ATOMICFILE_CHILD, dir.c_str(), nullptr};
    ::execv(P9_ATOMICFILE_CHILD, const_cast<char* const*>(argv));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

bool KilledBySigkill(int status) { return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL; }

TEST(StagedFilesTest, UninterruptedChildCommitsEverything) {
  const auto dir = Dir("child_ok");
  WriteOld(dir);
  const int status = RunChild(dir, "");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(NewCount(dir), kFiles);
  EXPECT_FALSE(std::filesystem::exists(dir / kCommitJournalName));
  EXPECT_EQ(Temporaries(dir), 0u);
}

TEST(StagedFilesTest, KilledBeforeTheJournalChangesNothing) {
  for (int hit = 1; hit <= kFiles; ++hit) {
    const auto dir = Dir(("stage" + std::to_string(hit)).c_str());
    WriteOld(dir);
    ASSERT_TRUE(KilledBySigkill(RunChild(dir, "stage:" + std::to_string(hit)))) << "stage:" << hit;
    EXPECT_FALSE(std::filesystem::exists(dir / kCommitJournalName));
    EXPECT_EQ(NewCount(dir), 0) << "stage:" << hit;
    EXPECT_GT(Temporaries(dir), 0u) << "the killed process left its temporaries";
    EXPECT_EQ(RecoverInterruptedCommit(dir), "");
    EXPECT_EQ(NewCount(dir), 0);
    // The next commit to the same targets removes the dead process's temporaries.
    StagedFiles staged;
    for (int i = 0; i < kFiles; ++i) ASSERT_EQ(staged.Stage(Target(dir, i), "new " + std::to_string(i)), "");
    ASSERT_EQ(staged.Commit(), "");
    EXPECT_EQ(NewCount(dir), kFiles);
    EXPECT_EQ(Temporaries(dir), 0u) << "stage:" << hit;
  }
}

TEST(StagedFilesTest, JournalRollsForwardAfterAnInterruptedCommit) {
  for (const std::string fault : {"journal:1", "commit:1", "commit:2", "commit:3"}) {
    const auto dir = Dir(("interrupted_" + fault.substr(0, fault.find(':')) + fault.substr(fault.find(':') + 1)).c_str());
    WriteOld(dir);
    ASSERT_TRUE(KilledBySigkill(RunChild(dir, fault))) << fault;
    ASSERT_TRUE(std::filesystem::exists(dir / kCommitJournalName)) << fault << ": the journal is in the targets' common folder";
    const int renamed = fault == "journal:1" ? 0 : std::stoi(fault.substr(7));
    EXPECT_EQ(NewCount(dir), renamed) << fault << ": killed with " << renamed << " of " << kFiles << " renamed (a mix)";
    EXPECT_EQ(RecoverInterruptedCommit(dir), "") << fault;
    EXPECT_EQ(NewCount(dir), kFiles) << fault << ": rolled forward";
    EXPECT_FALSE(std::filesystem::exists(dir / kCommitJournalName)) << fault;
    EXPECT_EQ(Temporaries(dir), 0u) << fault;
    EXPECT_EQ(RecoverInterruptedCommit(dir), "") << "recovering twice is harmless";
    EXPECT_EQ(NewCount(dir), kFiles);
  }
  // The last rename done, the journal not yet removed: recovery only removes it.
  const auto dir = Dir("interrupted_commit4");
  WriteOld(dir);
  ASSERT_TRUE(KilledBySigkill(RunChild(dir, "commit:4")));
  EXPECT_EQ(NewCount(dir), kFiles);
  EXPECT_TRUE(std::filesystem::exists(dir / kCommitJournalName));
  EXPECT_EQ(RecoverInterruptedCommit(dir), "");
  EXPECT_FALSE(std::filesystem::exists(dir / kCommitJournalName));
}

TEST(StagedFilesTest, NextCommitFinishesAStaleJournalFirst) {
  const auto dir = Dir("stale");
  WriteOld(dir);
  ASSERT_TRUE(KilledBySigkill(RunChild(dir, "commit:1")));
  ASSERT_EQ(NewCount(dir), 1);
  {
    // An unrelated pair of outputs in the same folder: its Commit finishes the interrupted one.
    StagedFiles staged;
    ASSERT_EQ(staged.Stage(dir / "other" / "a.txt", "a"), "");
    ASSERT_EQ(staged.Stage(dir / "b.txt", "b"), "");
    ASSERT_EQ(staged.Commit(), "");
  }
  EXPECT_EQ(NewCount(dir), kFiles);
  EXPECT_EQ(Read(dir / "other" / "a.txt"), "a");
  EXPECT_EQ(Read(dir / "b.txt"), "b");
  EXPECT_FALSE(std::filesystem::exists(dir / kCommitJournalName));
  EXPECT_EQ(Temporaries(dir), 0u);
}

TEST(StagedFilesTest, NoFaultPointBeyondTheLastHit) {
  // Four files: four "stage" and four "commit" hits, one "journal"; a fifth is never reached.
  for (const char* fault : {"stage:5", "commit:5", "journal:2", "no_such_point:1"}) {
    const auto dir = Dir("beyond");
    WriteOld(dir);
    const int status = RunChild(dir, fault);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << fault;
    EXPECT_EQ(NewCount(dir), kFiles) << fault;
  }
}

// --- Malformed journals ---------------------------------------------------------------------------

std::uint64_t Fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string WithChecksum(const std::string& body) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a(body)));
  return body + "checksum " + hex + "\n";
}

TEST(StagedFilesTest, TheJournalFormatIsWhatRecoveryReads) {
  // Recovery of a journal written by hand in the documented format: it is the format, not an
  // accident of one writer.
  const auto dir = Dir("handmade");
  ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "old a"), "");
  ASSERT_EQ(WriteFileAtomically(dir / "sub" / ".b.txt.p9tmp-1-x", "new b"), "");
  ASSERT_EQ(WriteFileAtomically(dir / ".a.txt.p9tmp-1-y", "new a"), "");
  ASSERT_EQ(WriteFileAtomically(dir / kCommitJournalName,
                                WithChecksum("parallax9 commit journal 1\nentries 2\n.a.txt.p9tmp-1-y\na.txt\nsub/.b.txt.p9tmp-1-x\nsub/b.txt\n")),
            "");
  EXPECT_EQ(RecoverInterruptedCommit(dir), "");
  EXPECT_EQ(Read(dir / "a.txt"), "new a");
  EXPECT_EQ(Read(dir / "sub" / "b.txt"), "new b");
  EXPECT_EQ(FileCount(dir), 2u);
}

TEST(StagedFilesTest, MalformedJournalIsAnErrorAndRenamesNothing) {
  const std::string good_first = ".a.txt.p9tmp-1-y\na.txt\n";
  const std::string header = "parallax9 commit journal 1\n";
  const struct {
    const char* what;
    std::string text;
  } cases[] = {
      {"empty", ""},
      {"binary garbage", std::string("\x00\xff\x13garbage\n", 11)},
      {"wrong header", WithChecksum("parallax9 commit journal 2\nentries 1\n" + good_first)},
      {"truncated", WithChecksum(header + "entries 1\n" + good_first).substr(0, 60)},
      {"checksum", header + "entries 1\n" + good_first + "checksum 0000000000000000\n"},
      {"count too large", WithChecksum(header + "entries 3\n" + good_first)},
      {"count not a number", WithChecksum(header + "entries x\n" + good_first)},
      {"huge count", WithChecksum(header + "entries 99999999999999999999\n" + good_first)},
      // The first entry is valid, the second is not: nothing at all is renamed.
      {"path outside", WithChecksum(header + "entries 2\n" + good_first + "../.c.txt.p9tmp-1-z\n../c.txt\n")},
      {"absolute path", WithChecksum(header + "entries 2\n" + good_first + "/tmp/.c.txt.p9tmp-1-z\n/tmp/c.txt\n")},
      {"not a temporary", WithChecksum(header + "entries 2\n" + good_first + "precious.txt\nc.txt\n")},
      {"temporary of another target", WithChecksum(header + "entries 2\n" + good_first + ".d.txt.p9tmp-1-z\nc.txt\n")},
      {"other folder", WithChecksum(header + "entries 2\n" + good_first + "sub/.c.txt.p9tmp-1-z\nc.txt\n")},
  };
  for (const auto& c : cases) {
    const auto dir = Dir("malformed");
    ASSERT_EQ(WriteFileAtomically(dir / "a.txt", "old a"), "");
    ASSERT_EQ(WriteFileAtomically(dir / ".a.txt.p9tmp-1-y", "new a"), "");
    ASSERT_EQ(WriteFileAtomically(dir / "precious.txt", "keep"), "");
    ASSERT_EQ(WriteFileAtomically(dir / kCommitJournalName, c.text), "");
    const std::string error = RecoverInterruptedCommit(dir);
    EXPECT_NE(error.find((dir / kCommitJournalName).string()), std::string::npos) << c.what << ": " << error;
    EXPECT_NE(error.find("malformed"), std::string::npos) << c.what << ": " << error;
    EXPECT_EQ(Read(dir / "a.txt"), "old a") << c.what << ": not executed partly";
    EXPECT_EQ(Read(dir / "precious.txt"), "keep") << c.what;
    EXPECT_TRUE(std::filesystem::exists(dir / kCommitJournalName)) << c.what << ": left for a person to look at";
    // A Commit into the folder reports it too, and changes nothing.
    StagedFiles staged;
    ASSERT_EQ(staged.Stage(dir / "a.txt", "newer a"), "");
    ASSERT_EQ(staged.Stage(dir / "e.txt", "e"), "");
    EXPECT_NE(staged.Commit().find("malformed"), std::string::npos) << c.what;
    EXPECT_EQ(Read(dir / "a.txt"), "old a") << c.what;
    EXPECT_FALSE(std::filesystem::exists(dir / "e.txt")) << c.what;
  }
}

}  // namespace
}  // namespace p9
