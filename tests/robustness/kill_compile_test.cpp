// "Nothing lost": `parallax9 compile` killed part-way never leaves its output folder holding a mix
// of the earlier compile's files and the new one's. Each run starts from the earlier output (map A),
// compiles a different version of the map (B: other cubemap sizes and geometry precision, so every
// kind of output differs) into the same folder and is killed, either at one of tier1's fault
// points (P9_FAULT_INJECT, tier1/faultpoint.h) or by SIGKILL from this process. Afterwards:
// before recovery, a folder without a commit journal is exactly A's output; after
// RecoverInterruptedCommit it is exactly A's or exactly B's (compiled into a clean folder for the
// expected bytes); a later successful compile leaves B's output and no temporaries.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tier1/atomicfile.h"

extern char** environ;

namespace p9 {
namespace {

namespace fs = std::filesystem;

using Snapshot = std::map<std::string, std::string>;  // path under the folder → bytes

fs::path SourceDir() {
  const char* dir = std::getenv("P9_SOURCE_DIR");
  return dir != nullptr ? dir : P9_TEST_SOURCE_DIR;
}

fs::path Work(const std::string& name) {
  const fs::path dir = fs::path(P9_TEST_BINARY_DIR) / "robustness_tests" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool IsLeftover(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.find(".p9tmp-") != std::string::npos || name == kCommitJournalName;
}

// Every file's bytes, leaving out temporaries and the journal (they are looked at separately).
Snapshot Take(const fs::path& dir) {
  Snapshot s;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && !IsLeftover(entry.path())) s[entry.path().lexically_relative(dir).generic_string()] = ReadFile(entry.path());
  }
  return s;
}

std::vector<std::string> Leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (IsLeftover(entry.path())) found.push_back(entry.path().lexically_relative(dir).generic_string());
  }
  return found;
}

// "all-old", "all-new" or what the mix is.
std::string Classify(const Snapshot& got, const Snapshot& old, const Snapshot& fresh) {
  if (got == old) return "all-old";
  if (got == fresh) return "all-new";
  std::string as_old, as_new, neither;
  for (const auto& [path, bytes] : got) {
    const auto o = old.find(path), n = fresh.find(path);
    const bool is_old = o != old.end() && o->second == bytes, is_new = n != fresh.end() && n->second == bytes;
    if (is_old && is_new) continue;
    (is_old ? as_old : is_new ? as_new : neither) += " " + path;
  }
  for (const auto& [path, bytes] : old) {
    if (got.count(path) == 0) neither += " (missing) " + path;
  }
  return "a mix: old:" + as_old + "; new:" + as_new + "; neither:" + neither;
}

std::size_t Differing(const Snapshot& a, const Snapshot& b) {
  std::size_t n = 0;
  for (const auto& [path, bytes] : a) {
    const auto other = b.find(path);
    n += other == b.end() || other->second != bytes ? 1u : 0u;
  }
  return n;
}

void CopyTree(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

struct CompileRun {
  fs::path vmf;
  fs::path out;
  bool half_precision = false;
};

// Starts `parallax9 compile` with P9_FAULT_INJECT=fault (unset when empty), output to `log`.
pid_t Start(const CompileRun& run, const std::string& fault, const fs::path& log) {
  const std::string tool = P9_PARALLAX9, game = (SourceDir() / "scenes" / "game").string();
  std::vector<std::string> args = {tool, "compile", run.vmf.string(), "--game", game, "-o", run.out.string()};
  if (run.half_precision) args.insert(args.end(), {"--precision", "rgba16f"});
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "P9_FAULT_INJECT=", 16) != 0) env.emplace_back(*e);
  }
  if (!fault.empty()) env.push_back("P9_FAULT_INJECT=" + fault);
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  for (std::string& e : env) envp.push_back(e.data());
  argv.push_back(nullptr);
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

int Compile(const CompileRun& run, const std::string& fault, const fs::path& log) { return Wait(Start(run, fault, log)); }

bool Succeeded(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }
bool KilledBySigkill(int status) { return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL; }

std::string Describe(int status, const fs::path& log) {
  std::string s = WIFEXITED(status)     ? "exit " + std::to_string(WEXITSTATUS(status))
                  : WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                        : "status " + std::to_string(status);
  return s + "; output:\n" + ReadFile(log);
}

// The VMF with every "cubemapsize" set to `size`.
std::string WithCubemapSize(const std::string& vmf, int size) {
  const std::string key = "\"cubemapsize\" \"";
  std::string out;
  std::size_t at = 0;
  for (std::size_t found; (found = vmf.find(key, at)) != std::string::npos;) {
    const std::size_t value = found + key.size(), end = vmf.find('"', value);
    out += vmf.substr(at, value - at) + std::to_string(size);
    at = end;
  }
  return out + vmf.substr(at);
}

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Earlier (A) and new (B) outputs of one map, compiled into clean folders.
struct Outputs {
  CompileRun a, b;
  Snapshot old, fresh;
};

// Writes A (the map as given) and B (cubemap size `b_size`, rgba16f geometry; a copy in another
// folder under the same name, so the same files are written with other bytes) and compiles both.
void CompileBoth(const fs::path& work, const std::string& name, const std::string& vmf_text, int b_size, Outputs& o) {
  o.a = {work / "a" / (name + ".vmf"), work / "old", false};
  o.b = {work / "b" / (name + ".vmf"), work / "new", true};
  WriteText(o.a.vmf, vmf_text);
  const std::string b_text = WithCubemapSize(vmf_text, b_size);
  ASSERT_NE(b_text, vmf_text) << name << ": B must differ from A";
  WriteText(o.b.vmf, b_text);
  const fs::path log = work / "log.txt";
  int status = Compile(o.a, "", log);
  ASSERT_TRUE(Succeeded(status)) << Describe(status, log);
  status = Compile(o.b, "", log);
  ASSERT_TRUE(Succeeded(status)) << Describe(status, log);
  o.old = Take(o.a.out);
  o.fresh = Take(o.b.out);
  ASSERT_GE(o.fresh.size(), 3u) << "at least a VPD, a material and the manifest";
  ASSERT_EQ(o.old.size(), o.fresh.size());
  for (const auto& [path, bytes] : o.old) ASSERT_EQ(o.fresh.count(path), 1u) << path << ": A and B write the same files";
  ASSERT_GE(Differing(o.old, o.fresh), 2u) << "the VPDs and the manifest differ, or all-old and all-new cannot be told apart";
  // The compile is deterministic, so "all-new" can be compared byte for byte.
  const CompileRun again{o.b.vmf, work / "new_again", true};
  status = Compile(again, "", log);
  ASSERT_TRUE(Succeeded(status)) << Describe(status, log);
  ASSERT_EQ(Take(again.out), o.fresh);
}

// After an interrupted run: a later successful compile of B leaves B's output and nothing else.
void ExpectCleanRecompile(const Outputs& o, const fs::path& out, const fs::path& log, const std::string& what) {
  const int status = Compile({o.b.vmf, out, true}, "", log);
  ASSERT_TRUE(Succeeded(status)) << what << ": " << Describe(status, log);
  EXPECT_EQ(Classify(Take(out), o.old, o.fresh), "all-new") << what;
  const std::vector<std::string> left = Leftovers(out);
  EXPECT_TRUE(left.empty()) << what << ": temporaries left after a successful compile, e.g. " << (left.empty() ? "" : left.front());
}

struct SceneCase {
  const char* map;
  int b_size;  // A keeps the scene's own cubemap size
};

void PrintTo(const SceneCase& scene, std::ostream* os) { *os << scene.map; }

class KillCompileTest : public ::testing::TestWithParam<SceneCase> {};

TEST_P(KillCompileTest, EveryFaultPointLeavesAllOldOrAllNew) {
  const SceneCase scene = GetParam();
  const fs::path work = Work(std::string("faults_") + scene.map);
  Outputs o;
  ASSERT_NO_FATAL_FAILURE(CompileBoth(work, scene.map, ReadFile(SourceDir() / "scenes" / (std::string(scene.map) + ".vmf")), scene.b_size, o));
  const fs::path out = work / "out", log = work / "log.txt";

  // One "stage" and one "commit" hit per output file, one "journal".
  const std::size_t outputs = o.fresh.size();
  std::vector<std::string> points;
  for (std::size_t i = 1; i <= outputs; ++i) points.push_back("stage:" + std::to_string(i));
  points.push_back("journal:1");
  for (std::size_t i = 1; i <= outputs; ++i) points.push_back("commit:" + std::to_string(i));

  for (const std::string& point : points) {
    SCOPED_TRACE(point);
    const bool before_journal = point.rfind("stage:", 0) == 0;
    CopyTree(o.a.out, out);
    const int status = Compile({o.b.vmf, out, true}, point, log);
    ASSERT_TRUE(KilledBySigkill(status)) << Describe(status, log);

    const bool journal = fs::exists(out / kCommitJournalName);
    EXPECT_EQ(journal, !before_journal) << "the journal exists exactly from the journal point on";
    if (!journal) {
      EXPECT_EQ(Classify(Take(out), o.old, o.fresh), "all-old") << "killed before the commit point";
    }
    if (before_journal) {
      EXPECT_FALSE(Leftovers(out).empty()) << "the killed compile's temporaries are on disk";
    }

    EXPECT_EQ(RecoverInterruptedCommit(out), "");
    EXPECT_FALSE(fs::exists(out / kCommitJournalName));
    EXPECT_EQ(Classify(Take(out), o.old, o.fresh), before_journal ? "all-old" : "all-new");
    ExpectCleanRecompile(o, out, log, point);
  }

  // The counts are exact: one hit more than the outputs is never reached.
  for (const std::string& point : {"stage:" + std::to_string(outputs + 1), "commit:" + std::to_string(outputs + 1), std::string("journal:2")}) {
    CopyTree(o.a.out, out);
    const int status = Compile({o.b.vmf, out, true}, point, log);
    EXPECT_TRUE(Succeeded(status)) << point << ": " << Describe(status, log);
    EXPECT_EQ(Classify(Take(out), o.old, o.fresh), "all-new") << point;
  }
}

// box_room has no geometry texture (every output is Stage()d); hex_room's geometry.exr is written
// by OpenEXR into a StagePath() temporary, flushed at Commit.
INSTANTIATE_TEST_SUITE_P(Scenes, KillCompileTest, ::testing::Values(SceneCase{"box_room", 7}, SceneCase{"hex_room", 6}),
                         [](const ::testing::TestParamInfo<SceneCase>& param) { return std::string(param.param.map); });

// box_room with a grid of extra env_cubemaps in its parallax volume: 151 samples, 153 output files,
// so the commit is long enough for kills from outside to land before, inside and after it.
std::string BigRoom() {
  const std::string room = ReadFile(SourceDir() / "scenes" / "box_room.vmf");
  std::string extra;
  int id = 1000;
  for (int x = -224; x <= 224; x += 32) {
    for (int y = -144; y <= 144; y += 32) {  // off the scene's own sample at (-128 64 64)
      extra += "entity\n{\n\t\"id\" \"" + std::to_string(++id) +
               "\"\n\t\"classname\" \"env_cubemap\"\n\t\"cubemapsize\" \"6\"\n\t\"sides\" \"\"\n\t\"parallaxobb\" \"room_volume\"\n\t\"origin\" \"" +
               std::to_string(x) + " " + std::to_string(y) + " 64\"\n}\n";
    }
  }
  const std::size_t at = room.find("cameras\n{");
  return at == std::string::npos ? std::string() : room.substr(0, at) + extra + room.substr(at);
}

TEST(KillCompileFromOutsideTest, SigkillAtAnyMomentLeavesAllOldOrAllNew) {
  const fs::path work = Work("outside");
  const std::string big = BigRoom();
  ASSERT_FALSE(big.empty()) << "box_room.vmf has no cameras block to insert before";
  Outputs o;
  ASSERT_NO_FATAL_FAILURE(CompileBoth(work, "big_room", big, 7, o));
  ASSERT_GT(o.fresh.size(), 100u);
  const fs::path out = work / "out", log = work / "log.txt", journal = out / kCommitJournalName;

  // Kills at fractions of an uninterrupted run's time (the commit is near the end), then one the
  // moment the journal is seen. Which phase each kill lands in is not asserted (timing varies
  // with the machine's load); the invariant holds for every one.
  CopyTree(o.a.out, out);
  const auto start = std::chrono::steady_clock::now();
  const int timed = Compile({o.b.vmf, out, true}, "", log);
  ASSERT_TRUE(Succeeded(timed)) << Describe(timed, log);
  const double run_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  struct Kill {
    bool at_journal;  // count the delay from when the journal is first seen, not from the start
    double delay_ms;
  };
  std::vector<Kill> kills;
  for (const double f : {0.0, 0.1, 0.3, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.88, 0.91, 0.94, 0.97, 1.0, 1.2}) kills.push_back({false, f * run_ms});
  for (const double ms : {0.0, 0.2, 0.5, 1.0, 2.0, 4.0}) kills.push_back({true, ms});
  std::map<std::string, int> tally;
  for (const Kill& k : kills) {
    const std::string what = std::to_string(k.delay_ms) + " ms after " + (k.at_journal ? "the journal appeared" : "the start");
    SCOPED_TRACE(what);
    CopyTree(o.a.out, out);
    const pid_t pid = Start({o.b.vmf, out, true}, "", log);
    std::optional<int> exited;
    if (k.at_journal) {
      while (!fs::exists(journal)) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) {
          exited = status;
          break;
        }
        ::sched_yield();
      }
    }
    if (!exited) {
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(k.delay_ms));
      ::kill(pid, SIGKILL);
      exited = Wait(pid);
    }
    const int status = *exited;
    ASSERT_TRUE(KilledBySigkill(status) || Succeeded(status)) << Describe(status, log);
    const bool had_journal = fs::exists(journal);
    if (!had_journal) {
      const std::string state = Classify(Take(out), o.old, o.fresh);
      EXPECT_TRUE(state == "all-old" || state == "all-new") << "without a journal, before recovery: " << state;
    }
    EXPECT_EQ(RecoverInterruptedCommit(out), "");
    const std::string state = Classify(Take(out), o.old, o.fresh);
    EXPECT_TRUE(state == "all-old" || state == "all-new") << state;
    if (Succeeded(status)) {
      EXPECT_EQ(state, "all-new") << "a finished compile";
    }
    ++tally[std::string(Succeeded(status) ? "finished" : "killed") + (had_journal ? " with a journal" : "") + ", " + state];
  }
  std::string summary;
  for (const auto& [k, n] : tally) summary += "  " + std::to_string(n) + " × " + k + "\n";
  std::printf("an uninterrupted compile took %.0f ms; outcomes of %zu kills:\n%s", run_ms, kills.size(), summary.c_str());
  ExpectCleanRecompile(o, out, log, "after the kills");
}

}  // namespace
}  // namespace p9
