// The plan and the shards of `parallax9 sweep` (sweep_files.h).
#include "sweep_files.h"

#include <fstream>
#include <sstream>

#include "bitmap/imageio.h"
#include "error_style.h"
#include "materialsystem/icubemaptexture.h"
#include "tier1/atomicfile.h"

namespace p9::tools {
namespace {

std::string ReadText(const std::filesystem::path& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One plan line into `job`: empty or the problem (the key and its value).
std::string ParseJob(const nlohmann::json& j, int line_index, SweepJob& job) {
  if (!j.is_object()) return "a plan line is a JSON object, not " + j.dump();
  for (const auto& [key, value] : j.items())
    if (key != "index" && key != "map" && key != "view" && key != "captures" && key != "options")
      return "unknown key \"" + key + "\" (a job has index, map, view, captures and options)";
  for (const char* key : {"index", "map", "view", "captures", "options"})
    if (!j.contains(key)) return std::string("no \"") + key + "\"";
  const nlohmann::json& index = j.at("index");
  if (!index.is_number_integer() || index.get<long long>() != line_index)
    return "\"index\": " + index.dump() + " is not this line's job number " + std::to_string(line_index) + " (lines count from 0)";
  job.index = line_index;
  for (const char* key : {"map", "view"})
    if (!j.at(key).is_string() || j.at(key).get<std::string>().empty()) return std::string("\"") + key + "\": " + j.at(key).dump() + " is not a non-empty string";
  if (!j.at("captures").is_boolean()) return "\"captures\": " + j.at("captures").dump() + " is not true or false";
  job.map = j.at("map").get<std::string>();
  job.view = j.at("view").get<std::string>();
  job.captures = j.at("captures").get<bool>();
  job.options = j.at("options");
  if (std::string e = TradeoffArgsFromJson(job.options, job.args); !e.empty()) return e;
  job.args.inputs = {job.map};
  job.args.views = {job.view};
  TradeoffOptions checked;  // the values, as tradeoff checks them
  if (std::string e = ParseTradeoffArgs(job.args, {}, checked); !e.empty()) return "\"options\": " + e;
  return {};
}

std::string ImageName(std::size_t view, const std::string& what) { return "images/" + std::to_string(view) + "_" + what + ".exr"; }

}  // namespace

nlohmann::json SweepJobJson(const SweepJob& job) {
  return {{"index", job.index}, {"map", job.map}, {"view", job.view}, {"captures", job.captures}, {"options", job.options}};
}

std::optional<std::vector<SweepJob>> ReadSweepPlan(const std::filesystem::path& plan, Diagnostics& diagnostics) {
  bool ok = false;
  const std::string text = ReadText(plan, ok);
  if (!ok) {
    diagnostics.Error({plan.string(), 0, 0}, "cannot read the plan");
    return std::nullopt;
  }
  std::vector<SweepJob> jobs;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const SourceLocation where{plan.string(), number, 1};  // the line as a whole
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      diagnostics.Error({plan.string(), number, static_cast<int>(e.byte)}, std::string("not a JSON object: ") + e.what() + " in " +
                                                                            QuoteForMessage(line));
      continue;
    }
    SweepJob job;
    if (std::string problem = ParseJob(j, number - 1, job); !problem.empty()) {
      diagnostics.Error(where, problem);
      continue;
    }
    if (!jobs.empty() && job.options != jobs.front().options) {
      diagnostics.Error(where, "\"options\": " + job.options.dump() + " differ from line 1's (a plan is one study)");
      continue;
    }
    jobs.push_back(std::move(job));
  }
  if (jobs.empty() && !diagnostics.HasErrors()) diagnostics.Error({plan.string(), 0, 0}, "the plan has no jobs");
  if (diagnostics.HasErrors()) return std::nullopt;
  return jobs;
}

std::string SweepJobOptions(const SweepJob& job, const std::filesystem::path& out, TradeoffOptions& options) {
  return ParseTradeoffArgs(job.args, out / ".p9cache", options);
}

std::filesystem::path ShardDir(const std::filesystem::path& out, int index) { return out / "shards" / std::to_string(index); }

std::optional<ShardStatus> ReadShardStatus(const std::filesystem::path& shard, std::string& problem) {
  if (std::error_code ec; !std::filesystem::exists(shard / "shard.json", ec)) {
    if (!std::filesystem::exists(shard / kCommitJournalName, ec)) return std::nullopt;
  }
  if (std::string e = RecoverInterruptedCommit(shard); !e.empty()) {
    problem = e;
    return std::nullopt;
  }
  bool ok = false;
  const std::string text = ReadText(shard / "shard.json", ok);
  if (!ok) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    ShardStatus status{j.at("status").get<std::string>(), j.at("errors").get<std::vector<std::string>>()};
    if (status.status != "ok" && status.status != "failed") throw std::invalid_argument("\"status\" is " + j.at("status").dump());
    return status;
  } catch (const std::exception& e) {
    problem = (shard / "shard.json").string() + ": " + e.what();
    return std::nullopt;
  }
}

std::string WriteShard(const std::filesystem::path& shard, const SweepJob& job, const TradeoffReport& part,
                       const std::vector<std::string>& errors, const std::string& log, double seconds) {
  StagedFiles files;
  std::string error = files.Stage(shard / "log.txt", log);
  nlohmann::json views = nlohmann::json::array();
  if (errors.empty()) {
    if (error.empty()) error = files.Stage(shard / "report.json", TradeoffJson(part).dump(1) + "\n");
    for (std::size_t v = 0; v < part.views.size() && error.empty(); ++v) {
      const TradeoffView& view = part.views[v];
      nlohmann::json reflections = nlohmann::json::array();
      error = StageImageFile(files, shard / ImageName(v, "reference"), view.reference, {ExrPixels::kFloat, {}});
      if (error.empty()) error = StageImageFile(files, shard / ImageName(v, "mask"), view.mask, {ExrPixels::kFloat, {}});
      for (const auto& [mode, image] : view.reflections) {
        const std::string name(ParallaxModeName(mode));
        if (error.empty()) error = StageImageFile(files, shard / ImageName(v, name), image, {ExrPixels::kFloat, {}});
        reflections.push_back({{"mode", name}, {"image", ImageName(v, name)}});
      }
      const bool oracle = view.oracle.width > 0;  // a baked BSP scene has none
      if (oracle && error.empty()) error = StageImageFile(files, shard / ImageName(v, "oracle"), view.oracle, {ExrPixels::kFloat, {}});
      views.push_back({{"scene", view.scene},
                       {"view", view.view},
                       {"cubemap_size", view.cubemap_size},
                       {"reference", ImageName(v, "reference")},
                       {"mask", ImageName(v, "mask")},
                       {"oracle", oracle ? nlohmann::json(ImageName(v, "oracle")) : nlohmann::json(nullptr)},
                       {"reflections", reflections}});
    }
  }
  // shard.json last: Commit renames in staging order, so its presence means the rest is in place.
  const nlohmann::json status = {{"index", job.index},   {"map", job.map}, {"view", job.view}, {"status", errors.empty() ? "ok" : "failed"},
                                 {"errors", errors},     {"views", views}, {"seconds", seconds}};
  if (error.empty()) error = files.Stage(shard / "shard.json", status.dump(1) + "\n");
  if (error.empty()) error = files.Commit();
  return error;
}

std::string ReadShard(const std::filesystem::path& shard, TradeoffReport& part) {
  bool ok = false;
  const std::filesystem::path report_path = shard / "report.json", status_path = shard / "shard.json";
  try {
    const std::string report = ReadText(report_path, ok);
    if (!ok) return report_path.string() + ": cannot read it";
    part = TradeoffReportFromJson(nlohmann::json::parse(report));
  } catch (const std::exception& e) {
    return report_path.string() + ": " + e.what();
  }
  try {
    const nlohmann::json status = nlohmann::json::parse(ReadText(status_path, ok));
    for (const nlohmann::json& v : status.at("views")) {
      TradeoffView view{v.at("scene").get<std::string>(), v.at("view").get<std::string>(), v.at("cubemap_size").get<int>(), {}, {}, {}, {}};
      if (std::string e = ReadImageFile((shard / v.at("reference").get<std::string>()).string(), view.reference); !e.empty()) return e;
      if (std::string e = ReadImageFile((shard / v.at("mask").get<std::string>()).string(), view.mask); !e.empty()) return e;
      if (!v.at("oracle").is_null())
        if (std::string e = ReadImageFile((shard / v.at("oracle").get<std::string>()).string(), view.oracle); !e.empty()) return e;
      for (const nlohmann::json& r : v.at("reflections")) {
        const std::optional<ParallaxMode> mode = ParseParallaxMode(r.at("mode").get<std::string>());
        if (!mode) return status_path.string() + ": \"mode\": " + r.at("mode").dump() + " is not a correction mode";
        Image image;
        if (std::string e = ReadImageFile((shard / r.at("image").get<std::string>()).string(), image); !e.empty()) return e;
        view.reflections.emplace_back(*mode, std::move(image));
      }
      part.views.push_back(std::move(view));
    }
  } catch (const std::exception& e) {
    return status_path.string() + ": " + e.what();
  }
  return {};
}

}  // namespace p9::tools
