// `parallax9 sweep plan | run | merge` against `parallax9 tradeoff` in one process (issue 28): the
// merged report's rows equal tradeoff's (same order, same figures but frame times), also after a
// job killed with SIGKILL is run again; a map that fails to load is named and leaves the other
// shards intact; a nonsense plan line is a located error; two jobs sharing a map's cache (the
// engine's flock) build it once between them and measure what one process measures.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "scratch_dir.h"
#include "sweep_helpers.h"

namespace p9 {
namespace {

using namespace sweeptest;  // NOLINT: the suite's own helpers
namespace fs = std::filesystem;

// The key property, on two maps where one has both views and the other only one (each map takes
// the named cameras it has), two cubemap sizes (a map's jobs interleave by size) and two K.
TEST_F(SweepTest, MergedRowsEqualInProcessTradeoffInOrder) {
  const fs::path dir = test::ScratchDir("sweep_tests", "equal");
  const Study s{{Scene("box_room.vmf"), Scene("two_rooms.vmf")},
                {"--game", game, "--camera-entity", "view_main", "--camera-entity", "view_hall", "--cubemap-sizes", "8,16", "--size", "40x30",
                 "--frames", "0", "--blend", "1,2"}};  // untimed: frame times are not compared
  const fs::path expected = Tradeoff(s, dir);
  ASSERT_EQ(Plan(s, dir), 3);  // box_room view_main, two_rooms view_main and view_hall
  for (int i = 0; i < 3; ++i) ASSERT_EQ(RunJob(dir, i), 0) << Read(dir / ("run" + std::to_string(i) + ".log"));
  std::string out;
  ASSERT_EQ(Merge(dir, &out), 0) << out;
  const nlohmann::json rows = Rows(dir / "sweep" / "report.json");
  ExpectSameRows(Rows(expected), rows);
  ExpectSameRest(expected, dir / "sweep" / "report.json");
  // The order written out by hand: per map, per size, per view, (modes, K) within.
  std::vector<std::string> blocks;
  for (const nlohmann::json& r : rows) {
    const std::string b = r["scene"].get<std::string>() + " " + std::to_string(r["cubemap_size"].get<int>()) + " " + r["view"].get<std::string>();
    if (blocks.empty() || blocks.back() != b) blocks.push_back(b);
  }
  EXPECT_EQ(blocks, (std::vector<std::string>{"box_room 8 view_main", "box_room 16 view_main", "two_rooms 8 view_main", "two_rooms 8 view_hall",
                                              "two_rooms 16 view_main", "two_rooms 16 view_hall"}));
  for (const char* f : {"report.md", "contact_sheet.png", "error_vs_cost.svg"}) EXPECT_TRUE(fs::exists(dir / "sweep" / f)) << f;
  const nlohmann::json merged = nlohmann::json::parse(Read(dir / "sweep" / "report.json"));
  for (const nlohmann::json& r : merged.at("results"))
    EXPECT_EQ(r.at("frame_ms").at("median").get<double>(), 0.0) << "--frames 0 (untimed) reaches every job through the plan";
}

// The prop path's rows (per view at the largest size) go through the shards too.
TEST_F(SweepTest, PropPathRowsMergeLikeTradeoffs) {
  const fs::path dir = test::ScratchDir("sweep_tests", "prop_path");
  const Study s{{Scene("two_rooms.vmf")},
                {"--game", game, "--camera-entity", "view_main", "--camera-entity", "view_hall", "--cubemap-sizes", "8,16", "--size", "40x30",
                 "--frames", "0", "--blend", "1,2", "--prop-path", "mover:160,256,64:1000,256,64:3"}};
  const fs::path expected = Tradeoff(s, dir);
  ASSERT_EQ(Plan(s, dir), 2);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(RunJob(dir, i), 0);
  ASSERT_EQ(Merge(dir), 0) << Read(dir / "merge.log");
  ExpectSameRows(Rows(expected), Rows(dir / "sweep" / "report.json"));
  ExpectSameRest(expected, dir / "sweep" / "report.json");
  EXPECT_EQ(nlohmann::json::parse(Read(dir / "sweep" / "report.json")).at("prop_path").size(), 4u);  // 2 views x K 1, 2
}

// A compiled map: its rebuilt cubemaps at each size, then its baked ones (a block of their own), on
// two views; the capture comparison (per map) comes from the map's first job only, as once in
// tradeoff.
TEST_F(SweepTest, BspBlocksAndCapturesMergeLikeTradeoffs) {
  const fs::path dir = test::ScratchDir("sweep_tests", "bsp");
  ASSERT_EQ(std::system(("'" + std::string(P9_MAKE_BSP_FIXTURE) + "' '" + (dir / "map").string() + "' > '" + (dir / "fixture.log").string() + "' 2>&1").c_str()), 0)
      << Read(dir / "fixture.log");
  const Study s{{(dir / "map" / "p9_box.bsp").string()},
                {"--game", (dir / "map" / "game").string(), "--camera-entity", "view_main", "--camera-entity", "view_bumped", "--cubemap-sizes",
                 "8,16", "--size", "40x30", "--frames", "10", "--warmup", "0"}};
  const fs::path expected = Tradeoff(s, dir);
  ASSERT_EQ(Plan(s, dir), 2);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(RunJob(dir, i), 0) << Read(dir / ("run" + std::to_string(i) + ".log"));
  ASSERT_EQ(Merge(dir), 0) << Read(dir / "merge.log");
  const nlohmann::json rows = Rows(dir / "sweep" / "report.json");
  ExpectSameRows(Rows(expected), rows);
  ExpectSameRest(expected, dir / "sweep" / "report.json");
  std::vector<std::string> blocks;
  for (const nlohmann::json& r : rows) {
    const std::string b = r["cubemaps"].get<std::string>() + " " + std::to_string(r["cubemap_size"].get<int>()) + " " + r["view"].get<std::string>();
    if (blocks.empty() || blocks.back() != b) blocks.push_back(b);
  }
  EXPECT_EQ(blocks, (std::vector<std::string>{"rebuilt 8 view_main", "rebuilt 8 view_bumped", "rebuilt 16 view_main", "rebuilt 16 view_bumped",
                                              "baked 16 view_main", "baked 16 view_bumped"}));
  EXPECT_EQ(nlohmann::json::parse(Read(dir / "sweep" / "report.json")).at("capture").size(), 1u);  // the fixture's one sample
}

// A job killed with SIGKILL part-way leaves no shard: merge names it; run again (the finished job
// skipped), the merge is complete and equal.
TEST_F(SweepTest, KilledJobLeavesNoShardAndRerunCompletesTheMerge) {
  const fs::path dir = test::ScratchDir("sweep_tests", "killed");
  const Study s{{Scene("box_room.vmf"), Scene("two_rooms.vmf")},
                {"--game", game, "--cubemap-sizes", "16", "--size", "80x60", "--frames", "10", "--warmup", "0"}};
  const fs::path expected = Tradeoff(s, dir);
  ASSERT_EQ(Plan(s, dir), 2);
  ASSERT_EQ(RunJob(dir, 0), 0);
  const fs::path log = dir / "killed.log";
  const pid_t pid = Start({"sweep", "run", (dir / "plan.jsonl").string(), "--index", "1", "--out", (dir / "sweep").string()}, log);
  // Killed once it has measured its first row, well before it writes its shard.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (Read(log).find("psnr") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  ASSERT_EQ(Wait(pid), 128 + SIGKILL) << "the job finished before it was killed: " << Read(log);
  EXPECT_FALSE(fs::exists(dir / "sweep" / "shards" / "1" / "shard.json"));
  std::string out;
  EXPECT_EQ(Merge(dir, &out), 1);
  EXPECT_NE(out.find("1 of 2 jobs have no usable shard"), std::string::npos) << out;
  EXPECT_NE(out.find("job 1 (" + (SourceDir() / "scenes" / "two_rooms.vmf").lexically_normal().string() + " view_main): no complete shard"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "sweep" / "report.json"));
  for (int i = 0; i < 2; ++i) ASSERT_EQ(RunJob(dir, i, &out), 0) << out;
  EXPECT_NE(Read(dir / "run0.log").find("is complete"), std::string::npos) << "job 0 is not run twice";
  ASSERT_EQ(Merge(dir, &out), 0) << out;
  ExpectSameRows(Rows(expected), Rows(dir / "sweep" / "report.json"));
}

// A map that fails to load: its shard says why and the job exits 1, merge exits 1 naming it, the
// other shard is left as it was.
TEST_F(SweepTest, MapThatFailsToLoadIsRecordedAndNamed) {
  const fs::path dir = test::ScratchDir("sweep_tests", "bad_map");
  fs::copy_file(Scene("box_room.vmf"), dir / "box_room.vmf");
  fs::copy_file(Scene("two_rooms.vmf"), dir / "two_rooms.vmf");
  const Study s{{(dir / "box_room.vmf").string(), (dir / "two_rooms.vmf").string()},
                {"--game", game, "--cubemap-sizes", "8", "--size", "40x30", "--frames", "0"}};
  ASSERT_EQ(Plan(s, dir), 2);
  ASSERT_EQ(RunJob(dir, 0), 0);
  const std::string good = Read(dir / "sweep" / "shards" / "0" / "report.json");
  ASSERT_FALSE(good.empty());
  { std::ofstream(dir / "two_rooms.vmf") << "versioninfo\n{\n\"editorversion\" \"400\"\n"; }  // cut short after planning
  std::string out;
  EXPECT_EQ(RunJob(dir, 1, &out), 1) << out;
  const nlohmann::json status = nlohmann::json::parse(Read(dir / "sweep" / "shards" / "1" / "shard.json"));
  EXPECT_EQ(status.at("status"), "failed");
  ASSERT_FALSE(status.at("errors").empty());
  EXPECT_NE(status.at("errors")[0].get<std::string>().find("two_rooms.vmf"), std::string::npos) << status.dump();
  EXPECT_FALSE(fs::exists(dir / "sweep" / "shards" / "1" / "report.json"));
  EXPECT_EQ(Merge(dir, &out), 1);
  EXPECT_NE(out.find("job 1 (" + (dir / "two_rooms.vmf").string() + " view_main): failed: " + status.at("errors")[0].get<std::string>()),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("job 0"), std::string::npos) << out;
  EXPECT_EQ(Read(dir / "sweep" / "shards" / "0" / "report.json"), good);
  EXPECT_EQ(nlohmann::json::parse(Read(dir / "sweep" / "shards" / "0" / "shard.json")).at("status"), "ok");
  EXPECT_FALSE(fs::exists(dir / "sweep" / "report.json"));
}

// A plan line edited into nonsense: run and merge stop with the plan's file and line, the key and
// the value, before anything is measured.
TEST_F(SweepTest, NonsensePlanLineIsALocatedError) {
  const fs::path dir = test::ScratchDir("sweep_tests", "nonsense");
  const Study s{{Scene("box_room.vmf"), Scene("two_rooms.vmf")}, {"--game", game, "--cubemap-sizes", "8", "--size", "40x30"}};
  ASSERT_EQ(Plan(s, dir), 2);
  std::ifstream in(dir / "plan.jsonl");
  std::string first, second;
  std::getline(in, first), std::getline(in, second);
  const nlohmann::json job = nlohmann::json::parse(second);
  auto edited = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json j = job;
    j[key] = value;
    return j.dump();
  };
  nlohmann::json bad_options = job["options"];
  bad_options["size"] = "40by30";
  nlohmann::json unknown_option = job["options"];
  unknown_option["sizes"] = "8";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"index\": 1, \"map\": ", "plan.jsonl:2:"},  // cut short
      {edited("index", 7), "plan.jsonl:2:1: error: \"index\": 7 is not this line's job number 1"},
      {edited("map", 42), "plan.jsonl:2:1: error: \"map\": 42 is not a non-empty string"},
      {edited("captures", "yes"), "plan.jsonl:2:1: error: \"captures\": \"yes\" is not true or false"},
      {edited("options", bad_options), "plan.jsonl:2:1: error: \"options\": --size '40by30' is not WxH"},
      {edited("options", unknown_option), "plan.jsonl:2:1: error: \"options\" has the unknown key \"sizes\""},
      {edited("colour", "red"), "plan.jsonl:2:1: error: unknown key \"colour\""},
  };
  for (const auto& [line, message] : cases) {
    { std::ofstream(dir / "plan.jsonl") << first << "\n" << line << "\n"; }
    std::string out;
    EXPECT_EQ(RunJob(dir, 0, &out), 1) << line;
    EXPECT_NE(out.find(message), std::string::npos) << "expected " << message << " in:\n" << out;
    EXPECT_EQ(out.find("psnr"), std::string::npos) << out;
    EXPECT_EQ(Merge(dir, &out), 1) << line;
    EXPECT_NE(out.find(message), std::string::npos) << "merge: expected " << message << " in:\n" << out;
  }
}

// Two jobs started together on two views of one map share its cache: the engine's lock (flock on
// the cache folder) lets one compile and build the cubemaps while the other waits and then finds
// them up to date; both measure what tradeoff measures in one process.
TEST_F(SweepTest, TwoProcessesShareOneCacheSafely) {
  const fs::path dir = test::ScratchDir("sweep_tests", "shared_cache");
  const Study s{{Scene("two_rooms.vmf")}, {"--game", game, "--camera-entity", "view_main", "--camera-entity", "view_hall", "--cubemap-sizes", "16",
                                           "--size", "40x30", "--frames", "0"}};
  const fs::path expected = Tradeoff(s, dir);
  ASSERT_EQ(Plan(s, dir), 2);
  std::vector<pid_t> pids;
  for (int i = 0; i < 2; ++i)
    pids.push_back(Start({"sweep", "run", (dir / "plan.jsonl").string(), "--index", std::to_string(i), "--out", (dir / "sweep").string()},
                         dir / ("run" + std::to_string(i) + ".log")));
  for (pid_t p : pids) EXPECT_EQ(Wait(p), 0);
  int compiled = 0, reused = 0;
  for (int i = 0; i < 2; ++i) {
    const std::string log = Read(dir / "sweep" / "shards" / std::to_string(i) / "log.txt");
    for (std::size_t at = 0; (at = log.find("two_rooms 16: compiling ", at)) != std::string::npos; ++at) ++compiled;
    for (std::size_t at = 0; (at = log.find("two_rooms 16: using the compiled map and cubemaps", at)) != std::string::npos; ++at) ++reused;
  }
  EXPECT_EQ(compiled, 1) << "the cache was compiled by both jobs";
  EXPECT_GE(reused, 1);
  ASSERT_EQ(Merge(dir), 0) << Read(dir / "merge.log");
  ExpectSameRows(Rows(expected), Rows(dir / "sweep" / "report.json"));
}

}  // namespace
}  // namespace p9
