// `parallax9 tradeoff [MAP.vmf|MAP.bsp|OUTDIR]... [--game DIR]... [--camera-entity NAME]... [--cubemap-sizes
// 16,32,64,128] [--size WxH] [--frames N] [--blend 1,2,4] [--prop-path NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS]
// --out DIR`: every applicable correction mode at every cubemap size and blend K on each view —
// frame time on llvmpipe, error against the ray-traced reference (over all reflective pixels and
// along the K = 1 sample seams), the validator's slot estimate — and optionally a prop moved along a
// line (its reflection's change per step), written as DIR/report.json, report.md,
// contact_sheet.png (labelled, bitmap/contactsheet.h) and error_vs_cost.svg (all replaced
// together). Without a map it runs on the bundled scenes.
#include <cstdio>

#include "bitmap/contactsheet.h"
#include "command.h"
#include "error_style.h"
#include "reference/tradeoffjobs.h"
#include "tradeoff_args.h"

namespace p9::tools {
namespace {

struct TradeoffCommandArgs : TradeoffArgs {
  std::string out;
};

int RunTradeoffCommand(const TradeoffCommandArgs& a) {
  TradeoffOptions options;
  const std::filesystem::path out = a.out;
  if (const std::string problem = ParseTradeoffArgs(a, out / ".p9cache", options); !problem.empty()) {
    CommandError("tradeoff", problem);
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
  if (const std::string error = WriteTradeoffOutputs(report, out, TradeoffCommandLine(a, a.out)); !error.empty()) {
    CommandError("tradeoff", error);
    return kExitUsage;
  }
  std::printf("parallax9 tradeoff: wrote %s/report.json, report.md, contact_sheet.png, error_vs_cost.svg (%zu results)\n", out.string().c_str(),
              report.results.size());
  return d.HasErrors() ? kExitFailed : kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("tradeoff", "Measure every correction mode's speed and accuracy against a ray-traced reference");
  auto a = std::make_shared<TradeoffCommandArgs>();
  AddTradeoffOptions(*sub, *a);
  sub->add_option("--out", a->out, "Output folder")->required();
  return std::function<int()>([a] { return RunTradeoffCommand(*a); });
}});

}  // namespace
}  // namespace p9::tools
