// `parallax9 stability [--out DIR]`: the parallax-correction shader functions on OSMesa over grids
// of extreme inputs against the double-precision reference (stability/, docs/accuracy.md).
// Writes DIR/report.json and DIR/report.md (atomically). Exit 0: no NaN/Inf in the shipped
// functions and every shipped case within its regression bounds (max, p99, p99.9) and its spec bound; 1: a check
// failed; 2: usage or I/O.
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "error_style.h"
#include "stability/stability.h"
#include "tier1/atomicfile.h"

namespace {

struct StabilityArgs {
  std::string out = "out/stability";
  int inputs_per_case = 16384;
  std::string filter;
};

using p9::tools::CommandError;
using p9::tools::QuoteValue;

int RunStabilityCommand(const StabilityArgs& args) {
  // The output folder is made first, so a bad --out fails before the run, not after it.
  if (const std::string problem = p9::tools::CreateOutputFolder("--out", args.out); !problem.empty()) {
    CommandError("stability", problem);
    return p9::tools::kExitUsage;
  }
  p9::stability::Options options;
  options.inputs_per_case = args.inputs_per_case;
  options.filter = args.filter;
  options.progress = [](std::string_view line) { std::cout << line << std::endl; };
  p9::stability::Report report;
  try {
    report = p9::stability::RunStability(options);
  } catch (const std::exception& e) {
    CommandError("stability", e.what());
    return p9::tools::kExitFailed;
  }
  if (report.cases.empty()) {
    CommandError("stability", "--filter " + QuoteValue(args.filter) + " matches no case");
    return p9::tools::kExitUsage;
  }
  std::string command_line = "parallax9 stability --out " + args.out;
  if (args.inputs_per_case != 16384) command_line += " --inputs-per-case " + std::to_string(args.inputs_per_case);
  if (!args.filter.empty()) command_line += " --filter " + args.filter;
  const std::filesystem::path dir(args.out);
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"report.json", p9::stability::ReportJson(report)},
                                   {"report.md", p9::stability::ReportMarkdown(report, command_line)}}) {
    const std::string error = p9::WriteFileAtomically(dir / name, text);
    if (!error.empty()) {
      CommandError("stability", error);
      return p9::tools::kExitUsage;
    }
  }
  int failed = 0;
  for (const auto& c : report.cases) {
    const bool bad = c.contrast ? c.p99_angle_error_rad <= c.p99_angle_bound
                                : (c.nan_or_inf != 0 || c.max_angle_error_rad > c.max_angle_bound ||
                                   c.p99_angle_error_rad > c.p99_angle_bound || c.p999_angle_error_rad > c.p999_angle_bound ||
                                   c.SpecStatistic() > c.spec_angle_bound);
    if (bad) {
      ++failed;
      CommandError("stability", "case " + QuoteValue(c.name) + ": " +
                                    (c.contrast ? "contrast case is not worse than expected" : "outside its documented bound"));
    }
  }
  std::cout << "stability: " << report.cases.size() << " cases, " << report.total_inputs << " inputs, " << report.total_nan_or_inf
            << " NaN/Inf, " << failed << " failed checks; wrote " << (dir / "report.json").string() << " and "
            << (dir / "report.md").string() << "\n";
  return failed == 0 ? p9::tools::kExitOk : p9::tools::kExitFailed;
}

const bool registered = p9::tools::RegisterCommand({[](CLI::App& app) {
  auto args = std::make_shared<StabilityArgs>();
  auto* sub = app.add_subcommand("stability", "run the parallax-correction shader functions over extreme inputs against the double reference");
  sub->add_option("--out", args->out, "output folder for report.json and report.md")->capture_default_str();
  sub->add_option("--inputs-per-case", args->inputs_per_case, "inputs per case (the default gives > 10^6 in total)")
      ->check(CLI::Range(1, 1 << 22))
      ->capture_default_str();
  sub->add_option("--filter", args->filter, "only cases whose name contains this");
  return [args] { return RunStabilityCommand(*args); };
}});

}  // namespace
