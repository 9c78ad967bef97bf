// Frame cost against llvmpipe's fill floor (issue: "within 2x of llvmpipe's own fill floor").
//
//   floor   one trivial full-screen quad (a constant colour) into the same render-target format
//           as Renderer::Render's colour output, with the same readback (ReadRenderTarget);
//   SCENE   Renderer::Render of a bundled scene (its first camera entity) in each mode, and the
//           generated `large_map` (10,000 faces, 200 materials, 64 samples; large_map.h).
//
// Each case runs with Google Benchmark (5 repetitions of a fixed number of frames; the median of
// the repetitions' mean frame); the run ends with one line per scene, mode and size,
// `ratio SCENE MODE WxH R`, R = the case's median / the floor's median at that size.
// Options (before Google Benchmark's own): --scenes a,b (default: every bundled scene and
// large_map), --sizes WxH,... (default 640x480,1280x720), --modes m,... (default all six).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/renderer.h"
#include "large_map.h"
#include "shaderapi/fullscreenquad.h"
#include "shadercompile/shaderloader.h"

namespace p9 {
namespace {

struct Size {
  int width = 0, height = 0;
  std::string Name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The renderers, opened once per scene (compile and cubemaps into the build tree's bench-cache),
// and closed before main returns: a device torn down by static destructors after Mesa's own
// exit handlers crashes.
std::map<std::string, std::unique_ptr<Renderer>>& Renderers() {
  static std::map<std::string, std::unique_ptr<Renderer>> renderers;
  return renderers;
}

struct Floor;
std::unique_ptr<Floor>& FloorSlot();

Renderer* OpenScene(const std::string& scene) {
  auto& slot = Renderers()[scene];
  if (slot) return slot.get();
  RenderSetup setup;
  const std::filesystem::path cache = std::filesystem::path(P9_BINARY_DIR) / "bench-cache" / "frame";
  if (scene == "large_map") {
    const std::string error = WriteLargeMap(cache / "large_map_src");
    if (!error.empty()) {
      std::fprintf(stderr, "frame_bench: large_map: %s\n", error.c_str());
      return nullptr;
    }
    setup.input = cache / "large_map_src" / "large_map.vmf";
    setup.games = {cache / "large_map_src" / "game", std::filesystem::path(P9_SOURCE_DIR) / "scenes" / "game"};
    setup.cubemap_size = 16;
  } else {
    setup.input = std::filesystem::path(P9_SOURCE_DIR) / "scenes" / (scene + ".vmf");
    setup.games = {std::filesystem::path(P9_SOURCE_DIR) / "scenes" / "game"};
  }
  setup.cache = cache / scene;
  setup.progress = [&](const std::string& line) { std::fprintf(stderr, "frame_bench: %s: %s\n", scene.c_str(), line.c_str()); };
  Diagnostics d;
  slot = Renderer::Open(setup, d);
  if (!slot) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  return slot.get();
}

std::optional<Camera> FirstCamera(Renderer& r) {
  for (std::string_view cls : kCameraClassnames) {
    Diagnostics quiet;
    if (auto camera = CameraFromEntity(r.GetScene().Map(), cls, quiet)) return camera;
  }
  return std::nullopt;
}

// The floor: a constant-colour full-screen quad, drawn and read back as Renderer::Render draws
// and reads its colour target.
struct Floor {
  IShaderAPI& api;
  ShaderHandle vs, ps;
  MeshHandle quad;
  explicit Floor(IShaderAPI& device)
      : api(device),
        vs(CreateShaderFromGlsl(api, "floor_vs", ShaderStage::kVertex,
                                "#version 450\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p.xy, 0.5, 1.0); }\n")),
        ps(CreateShaderFromGlsl(api, "floor_ps", ShaderStage::kPixel,
                                "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(0.25, 0.5, 0.75, 1.0); }\n")),
        quad(CreateFullscreenQuad(api)) {}
};

std::unique_ptr<Floor>& FloorSlot() {
  static std::unique_ptr<Floor> floor;
  return floor;
}

void BM_Floor(benchmark::State& state, Size size) {
  Renderer* r = OpenScene("box_room");  // any device: the floor draws nothing of the scene
  if (r == nullptr) return state.SkipWithError("no device");
  std::unique_ptr<Floor>& floor = FloorSlot();
  if (!floor) floor = std::make_unique<Floor>(r->Device());
  IShaderAPI& api = floor->api;
  const ImageFormat format = ColorTargetFormat(RenderOutput::kColor);
  const auto color = api.CreateTexture({"_rt_floor", TextureType::k2D, format, size.width, size.height, 1, true});
  const auto depth = api.CreateTexture({"_rt_floor_depth", TextureType::k2D, ImageFormat::kDepth24, size.width, size.height, 1, true});
  ShadowState shadow;
  shadow.depth_test = false;
  auto frame = [&] {
    api.SetRenderTarget(color, 0, depth);
    api.SetViewport(0, 0, size.width, size.height);
    const float clear[4] = {0, 0, 0, 1};
    api.ClearBuffers(true, true, clear, 1.0f);
    api.SetShadowState(shadow);
    api.SetVertexShader(floor->vs);
    api.SetPixelShader(floor->ps);
    api.Draw(floor->quad);
    return api.ReadRenderTarget(color);
  };
  frame();  // warm-up: the program links on first use
  for (auto _ : state) benchmark::DoNotOptimize(frame().pixels.data());
  api.SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  api.DeleteTexture(color);
  api.DeleteTexture(depth);
}

void BM_Scene(benchmark::State& state, const std::string& scene, ParallaxMode mode, Size size) {
  Renderer* r = OpenScene(scene);
  if (r == nullptr) return state.SkipWithError("the scene did not open");
  std::optional<Camera> camera = FirstCamera(*r);
  if (!camera) return state.SkipWithError("no camera entity");
  camera->width = size.width, camera->height = size.height;
  r->Render(*camera, mode, false);  // warm-up: snapshots, programs
  for (auto _ : state) benchmark::DoNotOptimize(r->Render(*camera, mode, false).image.pixels.data());
  state.counters["draws"] = static_cast<double>(r->Render(*camera, mode, false).draws.size());
}

// Keeps each case's median (of the repetitions) and prints the ratio lines at the end.
class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") medians_[run.run_name.function_name] = run.GetAdjustedRealTime();
  }
  void PrintRatios(const std::vector<std::tuple<std::string, std::string, std::string, Size>>& cases) const {
    for (const auto& [name, scene, mode, size] : cases) {
      const auto it = medians_.find(name), floor = medians_.find("floor/" + size.Name());
      if (it == medians_.end() || floor == medians_.end() || floor->second <= 0) continue;
      std::printf("ratio %s %s %s %.2f\n", scene.c_str(), mode.c_str(), size.Name().c_str(), it->second / floor->second);
    }
  }

 private:
  std::map<std::string, double> medians_;
};

std::string TakeOption(std::vector<char*>& args, const std::string& name, const std::string& fallback) {
  for (std::size_t i = 1; i + 1 < args.size(); ++i)
    if (name == args[i]) {
      std::string value = args[i + 1];
      args.erase(args.begin() + static_cast<std::ptrdiff_t>(i), args.begin() + static_cast<std::ptrdiff_t>(i) + 2);
      return value;
    }
  return fallback;
}

int Main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  const auto scenes = Split(TakeOption(args, "--scenes", "box_room,rotated_room,hex_room,l_room,curved_corridor,props_room,two_rooms,large_map"));
  const auto size_names = Split(TakeOption(args, "--sizes", "640x480,1280x720"));
  const auto mode_names = Split(TakeOption(args, "--modes", "none,sphere,aabb,obb,convex,concave"));
  std::vector<Size> sizes;
  for (const std::string& s : size_names) {
    Size size;
    char x = 0;
    std::istringstream in(s);
    if (!(in >> size.width >> x >> size.height) || x != 'x' || size.width <= 0 || size.height <= 0) {
      std::fprintf(stderr, "frame_bench: --sizes: '%s' is not WxH\n", s.c_str());
      return 2;
    }
    sizes.push_back(size);
  }
  std::vector<ParallaxMode> modes;
  for (const std::string& m : mode_names) {
    const auto mode = ParseParallaxMode(m);
    if (!mode) {
      std::fprintf(stderr, "frame_bench: --modes: '%s' is not a parallax mode\n", m.c_str());
      return 2;
    }
    modes.push_back(*mode);
  }
  std::vector<std::tuple<std::string, std::string, std::string, Size>> cases;
  auto configure = [](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(8)->Repetitions(5)->ReportAggregatesOnly(true);
  };
  for (const Size& size : sizes) configure(benchmark::RegisterBenchmark(("floor/" + size.Name()).c_str(), BM_Floor, size));
  for (const std::string& scene : scenes)
    for (const ParallaxMode mode : modes)
      for (const Size& size : sizes) {
        const std::string name = scene + "/" + std::string(ParallaxModeName(mode)) + "/" + size.Name();
        configure(benchmark::RegisterBenchmark(name.c_str(), BM_Scene, scene, mode, size));
        cases.emplace_back(name, scene, std::string(ParallaxModeName(mode)), size);
      }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios(cases);
  benchmark::Shutdown();
  FloorSlot().reset();
  Renderers().clear();
  return 0;
}

}  // namespace
}  // namespace p9

int main(int argc, char** argv) { return p9::Main(argc, argv); }
