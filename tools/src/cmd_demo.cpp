// `parallax9 demo [--scene MAP.vmf] [--game DIR]... [--camera-entity NAME] [--size WxH] --out DIR`:
// the main job on the default scene — one picture per correction mode the scene allows, side by
// side in a contact sheet — plus the shader API's test scene with `--testscene`.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "error_style.h"
#include "engine/renderer.h"
#include "testscene/imageio.h"
#include "testscene/testscene.h"

namespace p9::tools {
namespace {

struct DemoArgs {
  std::string scene = P9_DEFAULT_SCENE;
  std::vector<std::string> games{P9_DEFAULT_GAME};
  std::string camera_entity = "view_main";
  int width = 640, height = 480;
  std::string out = "out";
  bool testscene = false;
};

// Images side by side in rows of `columns`, clamped to 0..1 (a PNG shows 0..1).
Image ContactSheet(const std::vector<Image>& images, int columns) {
  if (images.empty()) return {};
  const int w = images[0].width, h = images[0].height;
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  Image sheet(w * std::min(columns, static_cast<int>(images.size())), h * rows);
  for (std::size_t i = 0; i < images.size(); ++i)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* p = images[i].At(x, y);
        float* q = sheet.At(static_cast<int>(i) % columns * w + x, static_cast<int>(i) / columns * h + y);
        for (int c = 0; c < 4; ++c) q[c] = std::clamp(p[c], 0.0f, 1.0f);
      }
  return sheet;
}

int RunTestScene(const std::filesystem::path& out_dir) {
  auto api = CreateShaderAPIOSMesa();
  for (const auto& rendered : testscene::RenderTestScene(*api, 256)) {
    if (rendered.hdr) continue;
    const std::string png = (out_dir / "testscene" / (rendered.name + ".png")).string();
    if (const std::string e = WriteImageFile(png, rendered.image); !e.empty()) {
      CommandError("demo", e);
      return kExitUsage;
    }
    std::printf("  %s\n", png.c_str());
  }
  return api->ErrorCount() == 0 ? kExitOk : kExitFailed;
}

int RunDemo(const DemoArgs& a) {
  const std::filesystem::path out_dir = a.out;
  if (const std::string problem = CreateOutputFolder("--out", out_dir); !problem.empty()) {
    CommandError("demo", problem);
    return kExitUsage;
  }
  if (a.testscene) return RunTestScene(out_dir);
  if (const std::string problem = InputProblem(a.scene, false); !problem.empty()) {
    std::fprintf(stderr, "%s: error: cannot read the map (%s)\n", a.scene.c_str(), problem.c_str());
    return kExitFailed;
  }
  RenderSetup setup;
  setup.input = a.scene;
  setup.games.assign(a.games.begin(), a.games.end());
  setup.cache = out_dir / ".p9cache" / std::filesystem::path(a.scene).stem();
  setup.progress = [](const std::string& s) { std::printf("parallax9 demo: %s\n", s.c_str()); };
  Diagnostics d;
  auto renderer = Renderer::Open(setup, d);
  for (const Diagnostic& x : d.All()) std::fprintf(stderr, "%s\n", x.ToString().c_str());
  if (!renderer) return kExitFailed;
  Diagnostics camera_d;
  std::optional<Camera> camera = CameraFromEntity(renderer->GetScene().Map(), a.camera_entity, camera_d);
  if (!camera) {
    for (const Diagnostic& x : camera_d.All()) std::fprintf(stderr, "%s\n", x.ToString().c_str());
    return kExitFailed;
  }
  camera->width = a.width;
  camera->height = a.height;
  const std::string stem = std::filesystem::path(a.scene).stem().string();
  std::vector<Image> images;
  std::vector<std::string> written;
  const std::optional<ParallaxMode> modes[] = {std::nullopt, ParallaxMode::kNone, ParallaxMode::kSphere, ParallaxMode::kAabb,
                                               ParallaxMode::kObb, ParallaxMode::kConvex, ParallaxMode::kConcave};
  for (const auto& mode : modes) {
    std::vector<std::string> kept;
    RenderedView view = renderer->Render(*camera, mode, false, &kept);
    const std::string name = mode ? std::string(ParallaxModeName(*mode)) : "auto";
    if (mode && kept.size() == renderer->GetScene().Compiled().cubemaps.size() && *mode != ParallaxMode::kNone) {
      std::printf("parallax9 demo: %s does not apply to %s (%s)\n", name.c_str(), stem.c_str(), kept.front().c_str());
      continue;
    }
    const std::string path = (out_dir / (stem + "_" + name + ".png")).string();
    if (const std::string e = WriteImageFile(path, view.image); !e.empty()) {
      CommandError("demo", e);
      return kExitUsage;
    }
    written.push_back(path);
    images.push_back(std::move(view.image));
  }
  const std::string sheet = (out_dir / (stem + "_modes.png")).string();
  if (const std::string e = WriteImageFile(sheet, ContactSheet(images, 3)); !e.empty()) {
    CommandError("demo", e);
    return kExitUsage;
  }
  std::printf("parallax9 demo: %s from %s, one image per mode (auto = each sample's own):\n", stem.c_str(), a.camera_entity.c_str());
  for (const std::string& p : written) std::printf("  %s\n", p.c_str());
  std::printf("  %s  (all of them side by side)\n", sheet.c_str());
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("demo", "Render the default scene in every correction mode it allows (the main job)");
  auto a = std::make_shared<DemoArgs>();
  sub->add_option("--scene", a->scene, "Map to render")->capture_default_str();
  sub->add_option("--game", a->games, "Game directories (default: the scenes' own)")->capture_default_str()->check(CLI::ExistingDirectory);
  sub->add_option("--camera-entity", a->camera_entity, "Camera entity's targetname")->capture_default_str();
  sub->add_option("--width", a->width, "Image width")->check(CLI::Range(8, 4096))->capture_default_str();
  sub->add_option("--height", a->height, "Image height")->check(CLI::Range(8, 4096))->capture_default_str();
  sub->add_option("--out", a->out, "Output folder")->capture_default_str();
  sub->add_flag("--testscene", a->testscene, "Render the shader API's built-in test scene instead (OUT/testscene/)");
  return std::function<int()>([a] { return RunDemo(*a); });
}});

}  // namespace
}  // namespace p9::tools
