// A tradeoff study as independent jobs (issue 28): which views each map takes, the work of one map
// (all or some of its views), the parts joined back into one report in RunTradeoff's order, the
// report's JSON read back, and the report's files written. `parallax9 tradeoff` runs every part in
// one process; `parallax9 sweep` runs each (map, view) as its own job and merges the shards with
// the same functions (docs/sweep.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/tradeoff.h"
#include "tier1/diagnostic.h"

namespace p9 {

// One map and the named views (camera entity targetnames) it is measured on, in the order given.
struct TradeoffMapViews {
  std::filesystem::path input;
  std::vector<std::string> views;
  // BSP inputs: compare each sample's rebuilt cube with the baked one (report.captures). Per map,
  // not per view: a sweep gives it to the map's first job only.
  bool captures = true;
};

// The multi-map camera rule that `tradeoff` and `sweep plan` share: each map takes those of
// `options.views` it has a camera entity for (HasCameraEntity); a name no map has is an error
// listing every map's cameras; a map that has none of them is left out with a warning; a map whose
// entities cannot be read is reported (its own error) and left out. In input order.
std::vector<TradeoffMapViews> ResolveTradeoffViews(const TradeoffOptions& options, Diagnostics& diagnostics);

// Everything RunTradeoff measures on one map, on `job.views` only.
TradeoffReport RunTradeoffMap(const TradeoffOptions& options, const TradeoffMapViews& job, Diagnostics& diagnostics);

// Parts of RunTradeoffMap, `jobs[i]` giving part i, joined in RunTradeoff's order: a map's parts
// (consecutive jobs with the same input) interleaved block by block, a block being one cubemap
// size of `options.cubemap_sizes` in order, then a BSP's baked cubemaps; within a block the parts'
// order (their views'). "Not applicable" notes once each, in first-seen order.
TradeoffReport MergeTradeoffParts(const TradeoffOptions& options, const std::vector<TradeoffMapViews>& jobs, std::vector<TradeoffReport> parts);

// One row of report.json's "results", and its reader (every field the writer writes; throws
// nlohmann::json::exception or std::invalid_argument naming the key on a bad row).
nlohmann::json TradeoffRowJson(const TradeoffResult& row);
TradeoffResult TradeoffRowFromJson(const nlohmann::json& row);
// TradeoffJson read back: results, reference size, not-applicable notes, prop path results and
// captures (the images and the PropPath itself are not in it). Throws as TradeoffRowFromJson.
TradeoffReport TradeoffReportFromJson(const nlohmann::json& report);

// DIR/report.json, report.md, contact_sheet.png and error_vs_cost.svg, replaced together
// (StagedFiles). Empty string or the error.
[[nodiscard]] std::string WriteTradeoffOutputs(const TradeoffReport& report, const std::filesystem::path& dir, const std::string& command_line);

}  // namespace p9
