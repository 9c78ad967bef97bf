// A tradeoff study as jobs: the camera rule, the parts merged in RunTradeoff's order, the report's
// files written (reference/tradeoffjobs.h).
#include "reference/tradeoffjobs.h"

#include <algorithm>
#include <optional>

#include "bitmap/contactsheet.h"
#include "bitmap/imageio.h"
#include "engine/bspmap.h"
#include "engine/camera.h"
#include "engine/mapload.h"
#include "engine/renderer.h"
#include "tier1/atomicfile.h"
#include "vmf/vmf.h"

namespace p9 {
namespace {

// The entities of a VMF, a BSP or a compile output folder (its manifest's source VMF), without
// compiling or drawing anything.
std::optional<VmfMap> ReadMapEntities(const std::filesystem::path& input, Diagnostics& diagnostics) {
  if (IsBspPath(input)) {
    const std::optional<BspMap> bsp = ReadBspMap(input, diagnostics);
    if (!bsp) return std::nullopt;
    return BspEntitiesAsVmf(*bsp);
  }
  if (std::filesystem::is_directory(input)) {
    const std::optional<std::filesystem::path> vmf = CompiledMapSource(input, diagnostics);
    return vmf ? LoadVmf(*vmf, diagnostics) : std::nullopt;
  }
  return LoadVmf(input, diagnostics);
}

// A part's rows, views and prop path results by block: sizes in `sizes` order, then "baked".
int BlockOf(const std::string& cubemaps, int size, const std::vector<int>& sizes) {
  if (cubemaps == "baked") return static_cast<int>(sizes.size());
  const auto it = std::find(sizes.begin(), sizes.end(), size);
  return static_cast<int>(it - sizes.begin());
}

bool IsBakedScene(const std::string& scene) { return scene.size() > 8 && scene.compare(scene.size() - 8, 8, " (baked)") == 0; }

// Appends from each of `parts` the entries of `block`, parts in order.
template <typename T, typename Get, typename Block>
void AppendBlock(std::vector<T>& to, std::vector<TradeoffReport>& parts, std::size_t first, std::size_t last, int block, Get get,
                 Block block_of) {
  for (std::size_t p = first; p < last; ++p)
    for (T& item : get(parts[p]))
      if (block_of(item) == block) to.push_back(std::move(item));
}

}  // namespace

std::vector<TradeoffMapViews> ResolveTradeoffViews(const TradeoffOptions& options, Diagnostics& diagnostics) {
  std::vector<TradeoffMapViews> jobs;
  std::vector<VmfMap> maps;
  for (const std::filesystem::path& input : options.inputs) {
    std::optional<VmfMap> map = ReadMapEntities(input, diagnostics);
    if (!map) continue;
    TradeoffMapViews job{input, {}, true};
    for (const std::string& view : options.views)
      if (HasCameraEntity(*map, view) && std::find(job.views.begin(), job.views.end(), view) == job.views.end()) job.views.push_back(view);
    maps.push_back(std::move(*map));
    jobs.push_back(std::move(job));
  }
  for (const std::string& view : options.views) {
    const bool somewhere = std::any_of(jobs.begin(), jobs.end(), [&](const TradeoffMapViews& j) {
      return std::find(j.views.begin(), j.views.end(), view) != j.views.end();
    });
    if (somewhere || maps.empty()) continue;
    if (maps.size() == 1) {
      diagnostics.Error({maps.front().file, 0, 0}, "no camera entity named " + QuoteForMessage(view) + "; " + AvailableCameras(maps.front()));
      continue;
    }
    std::string each;
    for (const VmfMap& m : maps) each += (each.empty() ? "" : "; ") + m.file + ": " + AvailableCameras(m);
    diagnostics.Error({"--camera-entity", 0, 0}, "no map has a camera entity named " + QuoteForMessage(view) + " (" + each + ")");
  }
  std::vector<TradeoffMapViews> kept;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (jobs[i].views.empty()) {
      diagnostics.Warning({maps[i].file, 0, 0}, "has none of the camera entities asked for, so it is left out; " + AvailableCameras(maps[i]));
      continue;
    }
    kept.push_back(std::move(jobs[i]));
  }
  return kept;
}

TradeoffReport MergeTradeoffParts(const TradeoffOptions& options, const std::vector<TradeoffMapViews>& jobs, std::vector<TradeoffReport> parts) {
  TradeoffReport report;
  const int largest = options.cubemap_sizes.empty() ? 0 : *std::max_element(options.cubemap_sizes.begin(), options.cubemap_sizes.end());
  report.reference_size = options.reference_size > 0 ? options.reference_size : largest;
  report.sheet_blend = options.blends.empty() ? 1 : options.blends.front();
  report.prop_path = options.prop_path;
  const std::vector<int>& sizes = options.cubemap_sizes;
  const int blocks = static_cast<int>(sizes.size()) + 1;
  for (std::size_t first = 0; first < parts.size() && first < jobs.size();) {
    std::size_t last = first + 1;
    while (last < parts.size() && last < jobs.size() && jobs[last].input == jobs[first].input) ++last;
    for (int b = 0; b < blocks; ++b) {
      AppendBlock(report.results, parts, first, last, b, [](TradeoffReport& r) -> auto& { return r.results; },
                  [&](const TradeoffResult& r) { return BlockOf(r.cubemaps, r.cubemap_size, sizes); });
      AppendBlock(report.views, parts, first, last, b, [](TradeoffReport& r) -> auto& { return r.views; },
                  [&](const TradeoffView& v) { return BlockOf(IsBakedScene(v.scene) ? "baked" : "", v.cubemap_size, sizes); });
      AppendBlock(report.prop_path_results, parts, first, last, b, [](TradeoffReport& r) -> auto& { return r.prop_path_results; },
                  [&](const PropPathResult& p) { return BlockOf(IsBakedScene(p.scene) ? "baked" : "", p.cubemap_size, sizes); });
    }
    for (std::size_t p = first; p < last; ++p) {
      for (std::string& s : parts[p].skipped)
        if (std::find(report.skipped.begin(), report.skipped.end(), s) == report.skipped.end()) report.skipped.push_back(std::move(s));
      for (CaptureComparison& c : parts[p].captures) report.captures.push_back(std::move(c));
      report.exact_modes.insert(parts[p].exact_modes.begin(), parts[p].exact_modes.end());
    }
    first = last;
  }
  return report;
}

std::string WriteTradeoffOutputs(const TradeoffReport& report, const std::filesystem::path& dir, const std::string& command_line) {
  StagedFiles files;
  std::string error = files.Stage(dir / "report.json", TradeoffJson(report).dump(1) + "\n");
  if (error.empty()) error = files.Stage(dir / "report.md", TradeoffMarkdown(report, command_line, "contact_sheet.png", "error_vs_cost.svg"));
  if (error.empty()) error = files.Stage(dir / "error_vs_cost.svg", TradeoffSvg(report));
  if (error.empty()) {
    const ContactSheet sheet = RenderContactSheet(TradeoffSheetLayout(report));
    error = sheet.error.empty() ? StageImageFile(files, dir / "contact_sheet.png", sheet.image) : "contact_sheet.png: " + sheet.error;
  }
  if (error.empty()) error = files.Commit();
  return error;
}

}  // namespace p9
