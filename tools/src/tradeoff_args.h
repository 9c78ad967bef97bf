// The options `parallax9 tradeoff` takes, shared with `parallax9 sweep plan` (which records them in
// each plan line) and `sweep run` (which reads them back): one definition, one parser, so a sweep
// and a tradeoff with the same options describe the same study.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/tradeoff.h"

namespace p9::tools {

struct TradeoffArgs {
  std::vector<std::string> inputs, games, views;
  std::string sizes = "16,32,64,128", cache, image_size = "320x240", blends = "1", prop_path;
  int frames = 20, warmup = 3;
};

// The map arguments and every option but the output (--out for tradeoff, -o for sweep plan).
void AddTradeoffOptions(CLI::App& sub, TradeoffArgs& a);

// Fills `options` (inputs, games, views, sizes, image size, blends, prop path, frames, cache) from
// `a` — a folder that is not a compile output standing for every .bsp and .vmf under it, sorted —
// the bundled scenes and their game when `a` names no map; `default_cache` when --cache is
// not given. Empty when fine, else the problem naming the option and quoting its value.
[[nodiscard]] std::string ParseTradeoffArgs(const TradeoffArgs& a, const std::filesystem::path& default_cache, TradeoffOptions& options);

// "parallax9 tradeoff MAP... --game ... --out OUT", for report.md.
std::string TradeoffCommandLine(const TradeoffArgs& a, const std::string& out);

// The options of `a` (not the maps or views) as a plan line's "options" object, keyed by the
// option's name without "--": {"game": [...], "cubemap-sizes": "16,32", "size": "80x60", "frames":
// 20, "warmup": 3, "blend": "1", "prop-path": "", "cache": ""}; paths made absolute so a job
// on another machine or in another folder reads the same files.
nlohmann::json TradeoffArgsJson(const TradeoffArgs& a);
// The reverse, strictly: an unknown key, a missing one or one of the wrong type is the error
// returned ("\"frames\": \"ten\" is not a whole number"); values are checked by ParseTradeoffArgs.
[[nodiscard]] std::string TradeoffArgsFromJson(const nlohmann::json& options, TradeoffArgs& a);

}  // namespace p9::tools
