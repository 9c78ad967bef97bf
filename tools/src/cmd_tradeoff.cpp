// `parallax9 tradeoff [MAP.vmf|MAP.bsp|OUTDIR]... [--game DIR]... [--camera-entity NAME]... [--cubemap-sizes
// 16,32,64,128] [--size WxH] [--frames N] [--blend 1,2,4] [--prop-path NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS]
// --out DIR`: every applicable correction mode at every cubemap size and blend K on each view —
// frame time on llvmpipe, error against the ray-traced reference (over all reflective pixels and
// along the K = 1 sample seams), the validator's slot estimate — and optionally a prop moved along a
// line (its reflection's change per step), written as DIR/report.json, report.md,
// contact_sheet.png (labelled, bitmap/contactsheet.h) and error_vs_cost.svg (all replaced
// together). Without a map it runs on the bundled scenes.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "bitmap/contactsheet.h"
#include "bitmap/imageio.h"
#include "command.h"
#include "error_style.h"
#include "reference/tradeoff.h"
#include "tier1/atomicfile.h"

namespace p9::tools {
namespace {

struct TradeoffArgs {
  std::vector<std::string> inputs, games, views;
  std::string sizes = "16,32,64,128", out, cache, image_size = "320x240", blends = "1", prop_path;
  int frames = 20, warmup = 3;
};

bool ParseSizes(const std::string& text, std::vector<int>& sizes) {
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const int n = std::stoi(item, &used);
      if (used != item.size() || n < 1 || n > 2048) return false;
      sizes.push_back(n);
    } catch (const std::exception&) {
      return false;
    }
  }
  return !sizes.empty();
}

// --blend: sample counts 1..4 separated by commas, each once; empty when fine, else what is wrong
// with which item.
std::string ParseBlends(const std::string& text, std::vector<int>& blends) {
  const std::string whole = "--blend " + QuoteValue(text);
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    int n = 0;
    try {
      std::size_t used = 0;
      n = std::stoi(item, &used);
      if (used != item.size()) n = 0;
    } catch (const std::exception&) {
      n = 0;
    }
    if (n < 1 || n > 4) return whole + ": " + QuoteValue(item) + " is not a sample count 1..4 (a list like 1,2,4)";
    if (std::find(blends.begin(), blends.end(), n) != blends.end()) return whole + ": " + QuoteValue(item) + " is listed twice";
    blends.push_back(n);
  }
  if (blends.empty() || text.back() == ',') return whole + " is not a list of sample counts 1..4 separated by commas";
  return {};
}

int RunTradeoffCommand(const TradeoffArgs& a, const std::string& command_line) {
  TradeoffOptions options;
  options.cubemap_sizes.clear();
  if (!ParseSizes(a.sizes, options.cubemap_sizes)) {
    CommandError("tradeoff", "--cubemap-sizes " + QuoteValue(a.sizes) + " is not a list of sizes 1..2048 separated by commas");
    return kExitUsage;
  }
  options.blends.clear();
  if (const std::string problem = ParseBlends(a.blends, options.blends); !problem.empty()) {
    CommandError("tradeoff", problem);
    return kExitUsage;
  }
  if (!a.prop_path.empty()) {
    std::string problem;
    options.prop_path = ParsePropPath(a.prop_path, problem);
    if (!options.prop_path) {
      CommandError("tradeoff", problem);
      return kExitUsage;
    }
  }
  char x = 0;
  std::istringstream size_in(a.image_size);
  if (!(size_in >> options.width >> x >> options.height) || x != 'x' || size_in.peek() != EOF || options.width < 1 || options.height < 1 ||
      options.width > 4096 || options.height > 4096) {
    CommandError("tradeoff", "--size " + QuoteValue(a.image_size) + " is not WxH");
    return kExitUsage;
  }
  for (const std::string& input : a.inputs)
    if (const std::string problem = InputProblem(input, true); !problem.empty()) {
      std::fprintf(stderr, "%s: error: cannot read the map: %s\n", input.c_str(), problem.c_str());
      return kExitFailed;
    }
  // The output folder is made before minutes of measuring, so a bad --out fails at once.
  if (const std::string problem = CreateOutputFolder("--out", a.out); !problem.empty()) {
    CommandError("tradeoff", problem);
    return kExitUsage;
  }
  // So is a missing font for the contact sheet's labels.
  if (const std::string problem = LabelFontProblem(LabelFontPath()); !problem.empty()) {
    CommandError("tradeoff", problem);
    return kExitUsage;
  }
  if (a.inputs.empty()) {
    options.inputs = BundledScenes();
    options.games = {BundledGame()};
  } else {
    options.inputs.assign(a.inputs.begin(), a.inputs.end());
  }
  options.games.insert(options.games.end(), a.games.begin(), a.games.end());
  if (!a.views.empty()) options.views = a.views;
  options.frames = a.frames;
  options.warmup_frames = a.warmup;
  const std::filesystem::path out = a.out;
  options.cache = a.cache.empty() ? out / ".p9cache" : std::filesystem::path(a.cache);
  options.progress = [](const std::string& s) {
    std::printf("parallax9 tradeoff: %s\n", s.c_str());
    std::fflush(stdout);
  };
  Diagnostics d;
  const TradeoffReport report = RunTradeoff(options, d);
  for (const Diagnostic& e : d.All()) std::fprintf(stderr, "%s\n", e.ToString().c_str());
  if (report.results.empty()) {
    CommandError("tradeoff", "nothing was measured");
    return kExitFailed;
  }
  StagedFiles files;
  std::string error = files.Stage(out / "report.json", TradeoffJson(report).dump(1) + "\n");
  if (error.empty()) error = files.Stage(out / "report.md", TradeoffMarkdown(report, command_line, "contact_sheet.png", "error_vs_cost.svg"));
  if (error.empty()) error = files.Stage(out / "error_vs_cost.svg", TradeoffSvg(report));
  if (error.empty()) {
    const ContactSheet sheet = RenderContactSheet(TradeoffSheetLayout(report));
    error = sheet.error.empty() ? StageImageFile(files, out / "contact_sheet.png", sheet.image) : "contact_sheet.png: " + sheet.error;
  }
  if (error.empty()) error = files.Commit();
  if (!error.empty()) {
    CommandError("tradeoff", error);
    return kExitUsage;
  }
  std::printf("parallax9 tradeoff: wrote %s/report.json, report.md, contact_sheet.png, error_vs_cost.svg (%zu results)\n", out.string().c_str(),
              report.results.size());
  return d.HasErrors() ? kExitFailed : kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("tradeoff", "Measure every correction mode's speed and accuracy against a ray-traced reference");
  auto a = std::make_shared<TradeoffArgs>();
  sub->add_option("input", a->inputs, "Hammer maps (.vmf), compiled maps (.bsp: their baked and parallax9's rebuilt cubemaps as separate scenes) or compile output folders (default: the bundled scenes)");
  sub->add_option("--game", a->games, "Game directory: its gameinfo.txt SearchPaths (loose folders and VPKs), else the folder itself (repeatable)")->check(CLI::ExistingDirectory);
  sub->add_option("--camera-entity", a->views, "Views: camera entity targetnames (repeatable; default view_main)");
  sub->add_option("--cubemap-sizes", a->sizes, "Cubemap face sizes, comma-separated")->capture_default_str();
  sub->add_option("--size", a->image_size, "Image size WxH")->capture_default_str();
  sub->add_option("--frames", a->frames, "Timed frames per mode (median, min, max)")->check(CLI::Range(10, 1000))->capture_default_str();
  sub->add_option("--warmup", a->warmup, "Untimed frames before timing")->check(CLI::Range(0, 100))->capture_default_str();
  sub->add_option("--blend", a->blends, "Most cubemap samples blended per pixel, one row per K for every mode (1..4, comma-separated)")
      ->capture_default_str();
  sub->add_option("--prop-path", a->prop_path,
                  "NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS: move the prop NAME along the line in STEPS positions (camera with it) at K = 1 and each "
                  "K > 1 of --blend, and report how much its reflection changes per step");
  sub->add_option("--cache", a->cache, "Where maps are compiled and cubemaps built (default: DIR/.p9cache)");
  sub->add_option("--out", a->out, "Output folder")->required();
  return std::function<int()>([a] {
    std::string command_line = "parallax9 tradeoff";
    for (const std::string& i : a->inputs) command_line += " " + i;
    for (const std::string& g : a->games) command_line += " --game " + g;
    for (const std::string& v : a->views) command_line += " --camera-entity " + v;
    command_line += " --cubemap-sizes " + a->sizes + " --size " + a->image_size + " --frames " + std::to_string(a->frames);
    if (a->blends != "1") command_line += " --blend " + a->blends;
    if (!a->prop_path.empty()) command_line += " --prop-path " + a->prop_path;
    command_line += " --out " + a->out;
    return RunTradeoffCommand(*a, command_line);
  });
}});

}  // namespace
}  // namespace p9::tools
