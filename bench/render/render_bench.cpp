// One frame of scenes/box_room.vmf at 1280x720 from view_main, per correction mode (the cubemaps
// are built once, 128 px). Each iteration draws the scene and reads the image back, which waits
// for llvmpipe to finish. Reported as ratios to `none` in docs/performance.md.
#include <benchmark/benchmark.h>

#include <memory>

#include "engine/renderer.h"

namespace p9 {
namespace {

Renderer& SharedRenderer() {
  static std::unique_ptr<Renderer> renderer = [] {
    RenderSetup setup;
    setup.input = std::filesystem::path(P9_SOURCE_DIR) / "scenes" / "box_room.vmf";
    setup.games = {std::filesystem::path(P9_SOURCE_DIR) / "scenes" / "game"};
    setup.cache = std::filesystem::path(P9_BINARY_DIR) / "bench-cache" / "box_room";
    Diagnostics d;
    auto r = Renderer::Open(setup, d);
    if (!r) std::fprintf(stderr, "%s\n", d.ToString().c_str());
    return r;
  }();
  return *renderer;
}

void BM_Frame(benchmark::State& state) {
  Renderer& renderer = SharedRenderer();
  Diagnostics d;
  Camera camera = *CameraFromEntity(renderer.GetScene().Map(), "view_main", d);
  camera.width = 1280;
  camera.height = 720;
  const auto mode = static_cast<ParallaxMode>(state.range(0));
  renderer.Render(camera, mode, false);  // warm-up: snapshots, programs
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(camera, mode, false).image.pixels.data());
  state.SetLabel(std::string(ParallaxModeName(mode)));
}
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace
}  // namespace p9

BENCHMARK_MAIN();
