// The files of `parallax9 sweep` (docs/sweep.md): the plan, one JSON object a line, and a job's
// shard DIR/shards/<index>/ (shard.json, report.json, log.txt, images/*.exr), written together
// through StagedFiles so that a shard is complete or absent.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/tradeoffjobs.h"
#include "tier1/diagnostic.h"
#include "tradeoff_args.h"

namespace p9::tools {

// One plan line: {"index": i, "map": "/abs/a.vmf", "view": "view_main", "captures": true,
// "options": {TradeoffArgsJson}}.
struct SweepJob {
  int index = 0;
  std::string map, view;
  bool captures = true;  // the map's first job also compares a BSP's captures
  TradeoffArgs args;     // the options, with `inputs` = {map} and `views` = {view}
  nlohmann::json options;
};

nlohmann::json SweepJobJson(const SweepJob& job);

// Every line of `plan`: errors located at the line (and column for JSON syntax), naming the key and
// quoting the value; a line's index must be its position (0-based), and every line must carry the
// first line's options (one study). nullopt when any line is bad.
[[nodiscard]] std::optional<std::vector<SweepJob>> ReadSweepPlan(const std::filesystem::path& plan, Diagnostics& diagnostics);

// The options a job runs with (ParseTradeoffArgs of its args, the cache under `out` by default).
[[nodiscard]] std::string SweepJobOptions(const SweepJob& job, const std::filesystem::path& out, TradeoffOptions& options);

std::filesystem::path ShardDir(const std::filesystem::path& out, int index);

// What a shard says once complete. `status` "ok" or "failed".
struct ShardStatus {
  std::string status;
  std::vector<std::string> errors;
};
// The shard's status after finishing a commit a killed job left (RecoverInterruptedCommit); nullopt
// when the shard is incomplete or absent; `problem` set when shard.json is unreadable.
[[nodiscard]] std::optional<ShardStatus> ReadShardStatus(const std::filesystem::path& shard, std::string& problem);

// Replaces the shard with `part` (rows, images), `log` and the status (failed when `errors` is not
// empty: then no rows). Empty string or the error.
[[nodiscard]] std::string WriteShard(const std::filesystem::path& shard, const SweepJob& job, const TradeoffReport& part,
                                     const std::vector<std::string>& errors, const std::string& log, double seconds);

// A complete "ok" shard read back: its rows (TradeoffReportFromJson) and images. Empty or the error
// naming the file.
[[nodiscard]] std::string ReadShard(const std::filesystem::path& shard, TradeoffReport& part);

}  // namespace p9::tools
