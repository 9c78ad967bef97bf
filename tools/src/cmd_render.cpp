// `parallax9 render MAP.vmf|MAP.bsp|OUTDIR [--game DIR]... [--camera X,Y,Z --angles P,Y,R | --camera-entity
// NAME] [--fov DEG] [--size WxH] [--mode auto|none|sphere|aabb|obb|convex|concave] [--cubemap-size N]
// [--blend K] [--queued] [--rebuild-cubemaps] -o OUT.png|OUT.exr [--trace TRACE.json]`: one view of a map (PNG sRGB-encoded, EXR linear: docs/output.md),
// compiling it and building its cubemaps into a cache first when they are stale; a BSP is drawn as
// VBSP compiled it, with its pakfile's cubemaps and patched materials.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bitmap/imageio.h"
#include "command.h"
#include "error_style.h"
#include "engine/renderer.h"
#include "engine/rendertrace.h"
#include "tier1/atomicfile.h"
#include "tier1/strtools.h"

namespace p9::tools {
namespace {

struct RenderArgs {
  std::string input, out, trace, camera, angles = "0,0,0", camera_entity, size = "640x480", mode = "auto", cache;
  std::vector<std::string> games;
  double fov = 90;
  int cubemap_size = 0;
  int blend = 1;
  bool queued = false;
  bool rebuild_cubemaps = false;
};

std::string FormatScale(float scale) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(scale));
  return text;
}

bool ParseSize(const std::string& text, int& w, int& h) {
  char x = 0;
  std::istringstream in(text);
  return static_cast<bool>(in >> w >> x >> h) && x == 'x' && in.peek() == EOF && w > 0 && h > 0 && w <= 8192 && h <= 8192;
}

// --camera and --angles, checked before the map is compiled: nullopt without --camera; `error`
// says what is wrong with them.
std::optional<Camera> CameraFromOptions(const RenderArgs& a, std::string& error) {
  if (a.camera.empty()) return std::nullopt;
  const auto origin = ParseCameraOrigin(a.camera, error);
  const auto angles = origin ? ParseCameraAngles(a.angles, error) : std::nullopt;
  if (!angles) return std::nullopt;
  Camera camera{*origin, *angles};
  camera.fov_x_degrees = a.fov;
  return camera;
}

// The view's camera: --camera-entity, else --camera/--angles (`given`), else the map's default view
// (DefaultCameraOf: a BSP starts where a player spawns). `used` names where it came from.
std::optional<Camera> ChooseCamera(const RenderArgs& a, const std::optional<Camera>& given, const VmfMap& map, Diagnostics& d, std::string& used) {
  if (!a.camera_entity.empty()) {
    used = "--camera-entity " + QuoteValue(a.camera_entity);
    return CameraFromEntity(map, a.camera_entity, d);
  }
  if (given) {
    used = "--camera";
    return given;
  }
  auto chosen = DefaultCameraOf(map, IsBspPath(a.input), d);
  if (!chosen) return std::nullopt;
  used = chosen->entity;
  return chosen->camera;
}

int RunRender(const RenderArgs& a) {
  int w = 0, h = 0;
  if (!ParseSize(a.size, w, h)) {
    CommandError("render", "--size " + QuoteValue(a.size) + " is not WxH (e.g. 1280x720)");
    return kExitUsage;
  }
  std::string camera_error;
  const std::optional<Camera> given_camera = CameraFromOptions(a, camera_error);
  if (!camera_error.empty()) {
    CommandError("render", camera_error);
    return kExitUsage;
  }
  if (const std::string problem = InputProblem(a.input, true); !problem.empty()) {
    std::fprintf(stderr, "%s: error: cannot read the map (%s)\n", a.input.c_str(), problem.c_str());
    return kExitFailed;
  }
  std::optional<ParallaxMode> mode;
  if (a.mode != "auto") mode = ParseParallaxMode(a.mode);
  RenderSetup setup;
  setup.input = a.input;
  setup.games.assign(a.games.begin(), a.games.end());
  setup.cache = a.cache.empty() ? std::filesystem::path(a.out).parent_path() / ".p9cache" / std::filesystem::path(a.input).stem() : std::filesystem::path(a.cache);
  std::string problem = CreateOutputFolder("--out", std::filesystem::path(a.out).parent_path());
  if (problem.empty() && !a.cache.empty()) problem = CreateOutputFolder("--cache", a.cache);
  if (problem.empty() && !a.trace.empty()) problem = CreateOutputFolder("--trace", std::filesystem::path(a.trace).parent_path());
  if (!problem.empty()) {
    CommandError("render", problem);
    return kExitUsage;
  }
  setup.cubemap_size = a.cubemap_size;
  setup.queued = a.queued;
  if (a.rebuild_cubemaps && !IsBspPath(a.input)) {
    CommandError("render", "--rebuild-cubemaps is for compiled maps (.bsp); a VMF's cubemaps are always parallax9's own");
    return kExitUsage;
  }
  setup.rebuild_cubemaps = a.rebuild_cubemaps;
  setup.progress = [](const std::string& s) { std::printf("parallax9 render: %s\n", s.c_str()); };
  Diagnostics d;
  std::unique_ptr<Renderer> renderer = Renderer::Open(setup, d);
  std::string camera_used;
  std::optional<Camera> camera = renderer ? ChooseCamera(a, given_camera, renderer->GetScene().Map(), d, camera_used) : std::nullopt;
  for (const Diagnostic& x : d.All()) std::fprintf(stderr, "%s\n", x.ToString().c_str());
  if (!camera) return kExitFailed;
  renderer->GetScene().SetBlend(a.blend);
  camera->width = w;
  camera->height = h;
  if (a.camera_entity.empty() && a.camera.empty()) camera->fov_x_degrees = a.fov;
  if (const std::string camera_problem = CameraProblem(*camera); !camera_problem.empty()) {
    CommandError("render", camera_problem);
    return kExitUsage;
  }
  std::vector<std::string> notes;
  const RenderedView view = renderer->Render(*camera, mode, !a.trace.empty(), &notes);
  for (const std::string& n : notes) std::printf("parallax9 render: note: %s\n", n.c_str());
  for (const Diagnostic& x : renderer->Messages().All()) std::fprintf(stderr, "%s\n", x.ToString().c_str());
  // PNG: what Source's LDR output shows (tonemap scale, clamp, sRGB); EXR: the linear buffer (docs/output.md).
  const Tonemap tonemap = renderer->GetTonemap();
  const bool png = EqualsIgnoreCase(std::filesystem::path(a.out).extension().string(), ".png");
  if (const std::string e = WriteImageFile(a.out, png ? DisplayEncode(view.image, tonemap.scale) : view.image); !e.empty()) {
    CommandError("render", "cannot write --out " + QuoteValue(a.out) + ": " + e);
    return kExitUsage;
  }
  std::printf("parallax9 render: wrote %s (%dx%d, %zu draws, camera %s, %s)\n", a.out.c_str(), w, h, view.draws.size(), camera_used.c_str(),
              png ? ("sRGB, tonemap scale " + FormatScale(tonemap.scale) + " (" + tonemap.source + ")").c_str() : "linear");
  if (!a.trace.empty()) {
    if (const std::string e = WriteFileAtomically(a.trace, RenderTraceJson(view).dump(1) + "\n"); !e.empty()) {
      CommandError("render", "cannot write --trace " + QuoteValue(a.trace) + ": " + e);
      return kExitUsage;
    }
    std::printf("parallax9 render: wrote %s\n", a.trace.c_str());
  }
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("render", "Render a view of a map (compiling it and building its cubemaps first when stale)");
  auto a = std::make_shared<RenderArgs>();
  sub->add_option("input", a->input, "Hammer map (.vmf), compiled map (.bsp) or a `parallax9 compile` output folder")->required();
  sub->add_option("--game", a->games, "Game directory: its gameinfo.txt SearchPaths (loose folders and VPKs), else the folder itself (repeatable)")
      ->check(CLI::ExistingDirectory);
  auto* camera = sub->add_option("--camera", a->camera, "Camera position X,Y,Z (Source units, Z up); without it or --camera-entity, a BSP starts at its player spawn, a VMF at its point_camera (docs/entities.md)");
  sub->add_option("--angles", a->angles, "Camera angles P,Y,R in degrees (positive pitch looks down)")->needs(camera)->capture_default_str();
  sub->add_option("--camera-entity", a->camera_entity, "Use the point_camera/info_player_start/info_observer_point/info_target with this targetname")
      ->excludes(camera);
  sub->add_option("--fov", a->fov, "Horizontal field of view in degrees")->check(CLI::Range(1.0, 179.0))->capture_default_str();
  sub->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  sub->add_option("--mode", a->mode, "Force one correction mode (auto: each sample's own)")
      ->check(CLI::IsMember({"auto", "none", "sphere", "aabb", "obb", "convex", "concave"}))->capture_default_str();
  sub->add_option("--cubemap-size", a->cubemap_size, "Cubemap face size for every sample (0: each sample's cubemapsize)")->check(CLI::Range(0, 2048));
  sub->add_option("--blend", a->blend, "Most cubemap samples blended per pixel: 1 = one per draw (Source), 2 = ps_2_b, up to 4 = ps_3_0 (docs/blending.md)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  sub->add_option("--cache", a->cache, "Where a VMF is compiled and its cubemaps built (default: next to -o, .p9cache/<map>)");
  sub->add_flag("--queued", a->queued, "Draw through the queued shader API (a render thread)");
  sub->add_flag("--rebuild-cubemaps", a->rebuild_cubemaps, "MAP.bsp: build the cubemaps with parallax9's buildcubemaps instead of the baked ones");
  sub->add_option("-o,--out", a->out, "Image to write: .png as Source's LDR output shows it (tonemap scale, clamp, sRGB), .exr the linear half-float buffer (docs/output.md)")->required();
  sub->add_option("--trace", a->trace, "Write the per-draw trace (JSON) here");
  return std::function<int()>([a] { return RunRender(*a); });
}});

}  // namespace
}  // namespace p9::tools
