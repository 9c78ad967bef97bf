// `parallax9 sweep plan|run|merge` (docs/sweep.md): a tradeoff study split into one job per (map,
// view), run by whatever runs jobs (xargs, Slurm job arrays, Kubernetes Indexed Jobs), and joined
// back into the report `parallax9 tradeoff` writes.
//   sweep plan MAP.vmf|MAP.bsp|DIR... [tradeoff options] -o PLAN.jsonl
//   sweep run PLAN.jsonl [--index I] --out DIR [--force]   (I: $SLURM_ARRAY_TASK_ID, $JOB_COMPLETION_INDEX)
//   sweep merge PLAN.jsonl --out DIR
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "bitmap/contactsheet.h"
#include "command.h"
#include "error_style.h"
#include "reference/tradeoffjobs.h"
#include "sweep_files.h"
#include "tier1/atomicfile.h"

namespace p9::tools {
namespace {

struct SweepArgs : TradeoffArgs {
  std::string plan_out, plan, out, index;
  bool force = false;
};

void PrintDiagnostics(const Diagnostics& d) {
  for (const Diagnostic& e : d.All()) std::fprintf(stderr, "%s\n", e.ToString().c_str());
}

// The work of the plan, for the person about to run it: rows and frames (BSPs add a baked block).
void PrintEstimate(const std::vector<SweepJob>& jobs, std::size_t maps, const TradeoffOptions& o, const std::string& plan) {
  const std::size_t per_view_rows = o.cubemap_sizes.size() * o.modes.size() * o.blends.size();
  const std::size_t frames_per_row = static_cast<std::size_t>(o.warmup_frames + o.frames) + 2;
  const std::size_t rows = jobs.size() * per_view_rows, frames = rows * frames_per_row;
  const double mpixels = static_cast<double>(frames) * o.width * o.height / 1e6;
  std::printf("parallax9 sweep plan: wrote %zu jobs (%zu maps) to %s\n", jobs.size(), maps, plan.c_str());
  std::printf("parallax9 sweep plan: each job up to %zu rows (%zu cubemap sizes x %zu modes x %zu blends), %zu reference images "
              "ray-traced and about %zu frames of %dx%d rasterised; a BSP adds a block for its baked cubemaps\n",
              per_view_rows, o.cubemap_sizes.size(), o.modes.size(), o.blends.size(), o.cubemap_sizes.size(), per_view_rows * frames_per_row,
              o.width, o.height);
  std::printf("parallax9 sweep plan: in all up to %zu rows, %zu frames (%.1f Mpixel); run with scripts/sweep-local or scripts/sweep-slurm\n",
              rows, frames, mpixels);
}

int Plan(SweepArgs a) {
  if (a.inputs.empty()) {  // the bundled scenes, recorded by name so each job reads the same files
    for (const auto& s : BundledScenes()) a.inputs.push_back(s.string());
    a.games.insert(a.games.begin(), BundledGame().string());
  }
  TradeoffOptions options;
  if (const std::string problem = ParseTradeoffArgs(a, {}, options); !problem.empty()) {
    CommandError("sweep plan", problem);
    return kExitUsage;
  }
  Diagnostics d;
  const std::vector<TradeoffMapViews> maps = ResolveTradeoffViews(options, d);
  PrintDiagnostics(d);
  if (d.HasErrors() || maps.empty()) {
    CommandError("sweep plan", "no plan written");
    return kExitFailed;
  }
  std::vector<SweepJob> jobs;
  std::string text;
  for (const TradeoffMapViews& m : maps)
    for (std::size_t v = 0; v < m.views.size(); ++v) {
      SweepJob job;
      job.index = static_cast<int>(jobs.size());
      std::error_code ec;
      job.map = std::filesystem::absolute(m.input, ec).lexically_normal().string();
      job.view = m.views[v];
      job.captures = v == 0;
      job.options = TradeoffArgsJson(a);
      text += SweepJobJson(job).dump() + "\n";
      jobs.push_back(std::move(job));
    }
  if (const std::string e = WriteFileAtomically(a.plan_out, text); !e.empty()) {
    CommandError("sweep plan", e);
    return kExitUsage;
  }
  PrintEstimate(jobs, maps.size(), options, a.plan_out);
  return kExitOk;
}

// --index, else $SLURM_ARRAY_TASK_ID, else $JOB_COMPLETION_INDEX: the job number, or -1 with the
// problem printed.
int JobIndex(const std::string& given, std::size_t jobs, const std::string& plan) {
  std::string from = "--index", text = given;
  for (const char* var : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"})
    if (text.empty())
      if (const char* v = std::getenv(var)) from = std::string("$") + var, text = v;
  if (text.empty()) {
    CommandError("sweep run", "no job index: give --index I, or run under a Slurm job array ($SLURM_ARRAY_TASK_ID) or a Kubernetes "
                              "Indexed Job ($JOB_COMPLETION_INDEX)");
    return -1;
  }
  std::size_t used = 0;
  long n = -1;
  try {
    n = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || n < 0 || static_cast<std::size_t>(n) >= jobs) {
    CommandError("sweep run", from + " " + QuoteValue(text) + " is not a job of " + QuoteValue(plan) + " (0.." + std::to_string(jobs - 1) + ")");
    return -1;
  }
  return static_cast<int>(n);
}

int Run(const SweepArgs& a) {
  Diagnostics read;
  const auto jobs = ReadSweepPlan(a.plan, read);
  PrintDiagnostics(read);
  if (!jobs) return kExitFailed;
  const int index = JobIndex(a.index, jobs->size(), a.plan);
  if (index < 0) return kExitUsage;
  const SweepJob& job = (*jobs)[static_cast<std::size_t>(index)];
  const std::filesystem::path out = a.out, shard = ShardDir(out, index);
  std::string problem;
  const std::optional<ShardStatus> done = ReadShardStatus(shard, problem);
  if (!problem.empty()) std::fprintf(stderr, "parallax9 sweep run: warning: %s; the job runs again\n", problem.c_str());
  if (done && done->status == "ok" && !a.force) {
    std::printf("parallax9 sweep run: job %d (%s %s) is complete in %s; skipped (--force runs it again)\n", index, job.map.c_str(),
                job.view.c_str(), shard.string().c_str());
    return kExitOk;
  }
  // What an earlier attempt left (a failed shard, a killed job's temporaries) goes first, so the
  // new shard holds nothing but this run's files.
  std::error_code ec;
  std::filesystem::remove_all(shard, ec);
  TradeoffOptions options;
  if (const std::string e = SweepJobOptions(job, out, options); !e.empty()) {
    CommandError("sweep run", e);
    return kExitUsage;
  }
  std::string log;
  options.progress = [&log, index](const std::string& s) {
    std::printf("parallax9 sweep run %d: %s\n", index, s.c_str());
    std::fflush(stdout);
    log += s + "\n";
  };
  const auto start = std::chrono::steady_clock::now();
  Diagnostics d;
  const TradeoffReport part = RunTradeoffMap(options, TradeoffMapViews{job.map, {job.view}, job.captures}, d);
  std::vector<std::string> errors;
  for (const Diagnostic& e : d.All()) {
    log += e.ToString() + "\n";
    if (e.severity == Severity::Error) errors.push_back(e.ToString());
  }
  if (errors.empty() && part.results.empty()) errors.push_back(job.map + ": error: nothing was measured");
  PrintDiagnostics(d);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (const std::string e = WriteShard(shard, job, part, errors, log, seconds); !e.empty()) {
    CommandError("sweep run", e);
    return kExitUsage;
  }
  std::printf("parallax9 sweep run: job %d (%s %s) %s in %.1f s: %s\n", index, job.map.c_str(), job.view.c_str(),
              errors.empty() ? "done" : "FAILED", seconds, shard.string().c_str());
  return errors.empty() ? kExitOk : kExitFailed;
}

int Merge(const SweepArgs& a) {
  Diagnostics read;
  const auto jobs = ReadSweepPlan(a.plan, read);
  PrintDiagnostics(read);
  if (!jobs) return kExitFailed;
  const std::filesystem::path out = a.out;
  std::vector<TradeoffReport> parts;
  std::vector<TradeoffMapViews> maps;
  std::vector<std::string> missing;
  for (const SweepJob& job : *jobs) {
    const std::filesystem::path shard = ShardDir(out, job.index);
    const std::string which = "job " + std::to_string(job.index) + " (" + job.map + " " + job.view + ")";
    std::string problem;
    const std::optional<ShardStatus> status = ReadShardStatus(shard, problem);
    TradeoffReport part;
    if (!status) {
      missing.push_back(which + ": " + (problem.empty() ? "no complete shard in " + shard.string() : problem));
    } else if (status->status != "ok") {
      missing.push_back(which + ": failed: " + (status->errors.empty() ? std::string("(no error recorded)") : status->errors.front()));
    } else if (const std::string e = ReadShard(shard, part); !e.empty()) {
      missing.push_back(which + ": " + e);
    }
    parts.push_back(std::move(part));
    maps.push_back({job.map, {job.view}, job.captures});
  }
  if (!missing.empty()) {
    CommandError("sweep merge", std::to_string(missing.size()) + " of " + std::to_string(jobs->size()) + " jobs have no usable shard; nothing written");
    for (const std::string& m : missing) std::fprintf(stderr, "  %s\n", m.c_str());
    return kExitFailed;
  }
  TradeoffOptions options;
  if (const std::string e = SweepJobOptions(jobs->front(), out, options); !e.empty()) {
    CommandError("sweep merge", e);
    return kExitUsage;
  }
  const TradeoffReport report = MergeTradeoffParts(options, maps, std::move(parts));
  // The tradeoff command that measures the same study in one process.
  TradeoffArgs same = jobs->front().args;
  same.inputs.clear(), same.views.clear();
  for (const SweepJob& job : *jobs) {
    if (std::find(same.inputs.begin(), same.inputs.end(), job.map) == same.inputs.end()) same.inputs.push_back(job.map);
    if (std::find(same.views.begin(), same.views.end(), job.view) == same.views.end()) same.views.push_back(job.view);
  }
  if (const std::string e = WriteTradeoffOutputs(report, out, TradeoffCommandLine(same, a.out)); !e.empty()) {
    CommandError("sweep merge", e);
    return kExitUsage;
  }
  std::printf("parallax9 sweep merge: %zu shards into %s/report.json, report.md, contact_sheet.png, error_vs_cost.svg (%zu results)\n",
              jobs->size(), out.string().c_str(), report.results.size());
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sweep = app.add_subcommand("sweep", "A tradeoff study as independent jobs: plan them, run one, merge the shards");
  sweep->require_subcommand(1);
  auto a = std::make_shared<SweepArgs>();
  auto* plan = sweep->add_subcommand("plan", "Write one job per (map, view) of a tradeoff study, one JSON line each");
  AddTradeoffOptions(*plan, *a);
  plan->add_option("-o,--plan", a->plan_out, "The plan file (PLAN.jsonl)")->required();
  auto* run = sweep->add_subcommand("run", "Run one job of a plan into DIR/shards/<index>/ (skipped when complete)");
  run->add_option("plan", a->plan, "The plan file")->required()->check(CLI::ExistingFile);
  run->add_option("--index", a->index, "The job (default $SLURM_ARRAY_TASK_ID, then $JOB_COMPLETION_INDEX)");
  run->add_option("--out", a->out, "The sweep's folder")->required();
  run->add_flag("--force", a->force, "Run the job even when its shard is complete");
  auto* merge = sweep->add_subcommand("merge", "Join a plan's shards into tradeoff's report");
  merge->add_option("plan", a->plan, "The plan file")->required()->check(CLI::ExistingFile);
  merge->add_option("--out", a->out, "The sweep's folder")->required();
  return std::function<int()>([a, plan, run, merge] {
    if (plan->parsed()) return Plan(*a);
    if (run->parsed()) return Run(*a);
    if (merge->parsed()) {
      if (const std::string problem = LabelFontProblem(LabelFontPath()); !problem.empty()) {
        CommandError("sweep merge", problem);
        return kExitUsage;
      }
      return Merge(*a);
    }
    return kExitUsage;
  });
}});

}  // namespace
}  // namespace p9::tools
