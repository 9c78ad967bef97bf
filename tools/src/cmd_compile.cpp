// `parallax9 compile MAP.vmf [--game DIR]... -o OUTDIR [--precision rgba32f|rgba16f]`: the vbsp
// step — brushes, cubemap samples and their modes, VPD files, the geometry texture, patched
// materials and the manifest map load reads (vbsp/mapcompile.h), replaced together at the end.
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "engine/renderer.h"  // IsBspPath
#include "error_style.h"
#include "vbsp/mapcompile.h"

namespace p9::tools {
namespace {

struct CompileArgs {
  std::string map;
  std::vector<std::string> games;
  std::string out = "out";
  std::string precision = "rgba32f";
};

int RunCompile(const CompileArgs& args) {
  if (IsBspPath(args.map)) {  // VBSP's output: nothing to compile (render, inspect and tradeoff read it as it is)
    CommandError("compile", QuoteValue(args.map) + " is a compiled map (.bsp); compile takes a Hammer map (.vmf). Render, inspect or compare the BSP directly");
    return kExitUsage;
  }
  Diagnostics diagnostics;
  const auto map = LoadVmf(args.map, diagnostics);
  if (!map) {
    for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
    return kExitFailed;
  }
  CompileOptions options;
  options.games.assign(args.games.begin(), args.games.end());
  options.precision = args.precision == "rgba16f" ? GeometryPrecision::kRGBA16F : GeometryPrecision::kRGBA32F;
  const CompiledMap compiled = CompileMap(*map, options, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  std::printf("parallax9 compile: %s: %zu brushes, %zu cubemap samples, %zu geometry rows, %zu patched materials\n", args.map.c_str(),
              compiled.brushes.size(), compiled.samples.size(), static_cast<std::size_t>(compiled.geometry.rows), compiled.materials.size());
  const std::size_t total = compiled.vpds.size() + compiled.materials.size() + (compiled.geometry.rows > 0 ? 1 : 0) + 1;
  std::size_t done = 0;
  const std::string error = WriteCompiledMap(compiled, args.out, [&](const std::string& file) {
    std::printf("  [%zu/%zu] %s\n", ++done, total, file.c_str());
  });
  if (!error.empty()) {
    CommandError("compile", "cannot write the output to --out " + QuoteValue(args.out) + ": " + error + " (nothing under it was changed)");
    return kExitUsage;
  }
  for (std::size_t i = 0; i < compiled.vpds.size(); ++i)
    std::printf("  %s: %s%s\n", compiled.vpds[i].name.c_str(), std::string(ParallaxModeName(compiled.vpds[i].mode)).c_str(),
                compiled.vpds[i].auto_mode ? "" : " (forced)");
  if (diagnostics.HasErrors())
    std::printf("parallax9 compile: done with %zu errors: the solids, sides or keys named above were skipped\n", diagnostics.ErrorCount());
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("compile", "Compile a VMF: cubemap samples, VPD files, geometry texture, patched materials");
  auto args = std::make_shared<CompileArgs>();
  sub->add_option("map", args->map, "Hammer map (.vmf)")->required();
  sub->add_option("--game", args->games, "Game directory holding materials/ (repeatable; earlier ones win)")->check(CLI::ExistingDirectory);
  sub->add_option("-o,--out", args->out, "Output folder (cubemaps/, materials/maps/<map>/, maps/<map>.json)")->capture_default_str();
  sub->add_option("--precision", args->precision, "Geometry texture format")->check(CLI::IsMember({"rgba32f", "rgba16f"}))->capture_default_str();
  return std::function<int()>([args] { return RunCompile(*args); });
}});

}  // namespace
}  // namespace p9::tools
