// A real Slurm (issue 28): scripts/slurm-local starts a one-node cluster from Debian's slurm-wlm
// and munge in a scratch folder, scripts/sweep-slurm runs a 4-job plan over two bundled scenes as
// one job array, and the merge must equal `parallax9 tradeoff` in one process; the cluster is
// stopped whatever happens. Needs root; run by scripts/test when P9_SLURM_TESTS=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "scratch_dir.h"
#include "sweep_helpers.h"

namespace p9 {
namespace {

using namespace sweeptest;  // NOLINT: the suite's own helpers
namespace fs = std::filesystem;

class SweepSlurmTest : public SweepTest {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir("sweep_tests", "slurm");
    ::setenv("P9_SLURM_DIR", (dir_ / "cluster").c_str(), 1);
    ::setenv("P9_SLURM_PORT", "17817", 1);  // not the default, so a cluster someone runs by hand is left alone
    ::setenv("SLURM_CONF", (dir_ / "cluster" / "slurm.conf").c_str(), 1);
    ASSERT_EQ(std::system(("'" + Script("slurm-local") + "' start > '" + (dir_ / "start.log").string() + "' 2>&1").c_str()), 0)
        << Read(dir_ / "start.log");
  }
  void TearDown() override {
    EXPECT_EQ(std::system(("'" + Script("slurm-local") + "' stop > '" + (dir_ / "stop.log").string() + "' 2>&1").c_str()), 0);
    EXPECT_FALSE(fs::exists(dir_ / "cluster")) << "slurm-local stop removes its folder";
  }
  static std::string Script(const char* name) { return (SourceDir() / "scripts" / name).string(); }
  fs::path dir_;
};

TEST_F(SweepSlurmTest, JobArrayMergeEqualsTradeoff) {
  // box_room has view_main and view_corner, two_rooms view_main and view_hall: 4 jobs.
  const Study s{{Scene("box_room.vmf"), Scene("two_rooms.vmf")},
                {"--game", game, "--camera-entity", "view_main", "--camera-entity", "view_corner", "--camera-entity", "view_hall",
                 "--cubemap-sizes", "8,16", "--size", "40x30", "--frames", "10", "--warmup", "0"}};
  const fs::path expected = Tradeoff(s, dir_);
  ASSERT_EQ(Plan(s, dir_), 4);
  const std::string command = "P9_PARALLAX9='" + std::string(P9_PARALLAX9) + "' '" + Script("sweep-slurm") + "' '" + (dir_ / "plan.jsonl").string() +
                              "' '" + (dir_ / "sweep").string() + "' > '" + (dir_ / "sweep-slurm.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << Read(dir_ / "sweep-slurm.log");
  const std::string log = Read(dir_ / "sweep-slurm.log");
  EXPECT_NE(log.find("4 tasks (--array=0-3)"), std::string::npos) << log;
  // Each task ran under Slurm: its log is Slurm's --output file, and its index came from the array.
  int task_logs = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "sweep" / "slurm")) {
    const std::string text = Read(entry.path());
    task_logs += text.find("parallax9 sweep run: job ") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(task_logs, 4);
  ExpectSameRows(Rows(expected), Rows(dir_ / "sweep" / "report.json"));
  ExpectSameRest(expected, dir_ / "sweep" / "report.json");
}

}  // namespace
}  // namespace p9
