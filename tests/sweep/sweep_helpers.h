// Helpers of the sweep tests: the tool as a child process, tradeoff and sweep runs into a scratch
// folder, report.json rows compared.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace p9::sweeptest {

namespace fs = std::filesystem;

inline fs::path SourceDir() {
  const char* dir = std::getenv("P9_SOURCE_DIR");
  return dir != nullptr ? fs::path(dir) : fs::path(P9_TEST_SOURCE_DIR);
}

inline std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts the tool with `args`, stdout and stderr to `log`.
inline pid_t Start(std::vector<std::string> args, const fs::path& log) {
  args.insert(args.begin(), P9_PARALLAX9);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

inline int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the tool; the exit status, and its output in `output`.
inline int Tool(const std::vector<std::string>& args, const fs::path& log, std::string* output = nullptr) {
  const int status = Wait(Start(args, log));
  if (output != nullptr) *output = Read(log);
  return status;
}

struct Study {
  std::vector<std::string> maps, options;  // options shared by tradeoff and sweep plan
};

inline std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The rows of tradeoff's report.json without the frame times, which differ run to run.
inline nlohmann::json Rows(const fs::path& report) {
  nlohmann::json j = nlohmann::json::parse(Read(report));
  nlohmann::json rows = j.at("results");
  for (nlohmann::json& r : rows) r.erase("frame_ms");
  return rows;
}

// Every field of every row equal, figures up to float noise.
inline void ExpectSameRows(const nlohmann::json& expected, const nlohmann::json& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(expected[i].size(), actual[i].size()) << "row " << i << ": " << actual[i].dump();
    for (const auto& [key, value] : expected[i].items()) {
      ASSERT_TRUE(actual[i].contains(key)) << "row " << i << " has no " << key;
      if (value.is_number_float()) {
        EXPECT_NEAR(value.get<double>(), actual[i][key].get<double>(), 1e-9 * std::max(1.0, std::abs(value.get<double>())))
            << "row " << i << " " << key;
      } else {
        EXPECT_EQ(value, actual[i][key]) << "row " << i << " " << key;
      }
    }
  }
}

// The parts of report.json besides the rows that a merge must reproduce.
inline void ExpectSameRest(const fs::path& expected, const fs::path& actual) {
  const nlohmann::json e = nlohmann::json::parse(Read(expected)), a = nlohmann::json::parse(Read(actual));
  for (const char* key : {"skipped", "reference_cubemap_size", "prop_path", "capture"}) {
    EXPECT_EQ(e.contains(key), a.contains(key)) << key;
    if (e.contains(key) && a.contains(key)) {
      EXPECT_EQ(e.at(key).dump(), a.at(key).dump()) << key;
    }
  }
}

class SweepTest : public ::testing::Test {
 protected:
  const std::string game = (SourceDir() / "scenes" / "game").string();
  std::string Scene(const char* name) const { return (SourceDir() / "scenes" / name).string(); }

  // `parallax9 tradeoff` on the study into dir/tradeoff; its report.json.
  fs::path Tradeoff(const Study& s, const fs::path& dir) {
    std::string out;
    const int status = Tool(Concat(Concat(Concat({"tradeoff"}, s.maps), s.options), {"--out", (dir / "tradeoff").string()}), dir / "tradeoff.log", &out);
    EXPECT_EQ(status, 0) << out;
    return dir / "tradeoff" / "report.json";
  }
  // `sweep plan` into dir/plan.jsonl; the number of jobs.
  int Plan(const Study& s, const fs::path& dir) {
    std::string out;
    const int status = Tool(Concat(Concat(Concat({"sweep", "plan"}, s.maps), s.options), {"-o", (dir / "plan.jsonl").string()}), dir / "plan.log", &out);
    EXPECT_EQ(status, 0) << out;
    std::ifstream in(dir / "plan.jsonl");
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    return lines;
  }
  int RunJob(const fs::path& dir, int index, std::string* output = nullptr) {
    return Tool({"sweep", "run", (dir / "plan.jsonl").string(), "--index", std::to_string(index), "--out", (dir / "sweep").string()},
                dir / ("run" + std::to_string(index) + ".log"), output);
  }
  int Merge(const fs::path& dir, std::string* output = nullptr) {
    return Tool({"sweep", "merge", (dir / "plan.jsonl").string(), "--out", (dir / "sweep").string()}, dir / "merge.log", output);
  }
};

}  // namespace p9::sweeptest
