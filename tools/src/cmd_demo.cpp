// `parallax9 demo [--scene MAP.vmf] [--game DIR]... [--camera-entity NAME] [--size WxH] --out DIR`:
// the main job on the default scene — one picture per correction mode the scene allows, side by
// side in a labelled contact sheet (each panel names its mode; the auto panel lists which mode
// each cubemap sample uses).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "bitmap/contactsheet.h"
#include "bitmap/imageio.h"
#include "command.h"
#include "error_style.h"
#include "engine/renderer.h"

namespace p9::tools {
namespace {

struct DemoArgs {
  std::string scene = P9_DEFAULT_SCENE;
  std::vector<std::string> games{P9_DEFAULT_GAME};
  std::string camera_entity = "view_main";
  int width = 640, height = 480;
  std::string out = "out";
};

// The auto panel's caption: each sample's own mode, as the compile chose it (or its key forced it).
std::vector<std::string> AutoCaption(const LoadedMap& map) {
  std::vector<std::string> lines{"auto: each cubemap sample's own mode"};
  constexpr std::size_t kListed = 6;
  for (std::size_t i = 0; i < map.cubemaps.size() && i < kListed; ++i) {
    const VpdData& v = map.cubemaps[i].vpd;
    std::string line = v.name + ": " + std::string(ParallaxModeName(v.mode));
    if (!v.auto_mode) line += " (forced by its key)";
    else if (!v.volume_name.empty()) line += " (volume " + v.volume_name + ")";
    lines.push_back(std::move(line));
  }
  if (map.cubemaps.size() > kListed) lines.push_back("and " + std::to_string(map.cubemaps.size() - kListed) + " more samples");
  if (map.cubemaps.empty()) lines.push_back("(the map has no env_cubemap)");
  return lines;
}

std::vector<std::string> ForcedCaption(ParallaxMode mode, const std::vector<std::string>& kept) {
  const std::string name(ParallaxModeName(mode));
  if (mode == ParallaxMode::kNone) return {"none: no parallax correction"};
  if (kept.empty()) return {name + ": forced on every sample"};
  std::vector<std::string> lines{name + ": forced where the data allows"};
  lines.insert(lines.end(), kept.begin(), kept.end());
  return lines;
}

int RunDemo(const DemoArgs& a) {
  const std::filesystem::path out_dir = a.out;
  if (const std::string problem = CreateOutputFolder("--out", out_dir); !problem.empty()) {
    CommandError("demo", problem);
    return kExitUsage;
  }
  // The sheet's labels need the font: say so before minutes of rendering, not after.
  if (const std::string problem = LabelFontProblem(LabelFontPath()); !problem.empty()) {
    CommandError("demo", problem);
    return kExitUsage;
  }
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
  ContactSheetLayout layout;
  layout.columns = 3;
  layout.text_px = std::clamp(a.width / 32, 12, 20);
  layout.title = stem + " from " + a.camera_entity + " (" + std::to_string(a.width) + "x" + std::to_string(a.height) +
                 "): the same view with each parallax correction mode";
  std::vector<std::string> written, not_applicable;
  const std::optional<ParallaxMode> modes[] = {std::nullopt, ParallaxMode::kNone, ParallaxMode::kSphere, ParallaxMode::kAabb,
                                               ParallaxMode::kObb, ParallaxMode::kConvex, ParallaxMode::kConcave};
  for (const auto& mode : modes) {
    std::vector<std::string> kept;
    RenderedView view = renderer->Render(*camera, mode, false, &kept);
    const std::string name = mode ? std::string(ParallaxModeName(*mode)) : "auto";
    if (mode && kept.size() == renderer->GetScene().Compiled().cubemaps.size() && *mode != ParallaxMode::kNone) {
      std::printf("parallax9 demo: %s does not apply to %s (%s)\n", name.c_str(), stem.c_str(), kept.front().c_str());
      not_applicable.push_back(name);
      continue;
    }
    const std::string path = (out_dir / (stem + "_" + name + ".png")).string();
    view.image = DisplayEncode(view.image, renderer->GetTonemap().scale);  // as `render` writes a PNG (docs/output.md)
    if (const std::string e = WriteImageFile(path, view.image); !e.empty()) {
      CommandError("demo", e);
      return kExitUsage;
    }
    written.push_back(path);
    layout.panels.push_back({std::move(view.image), mode ? ForcedCaption(*mode, kept) : AutoCaption(renderer->GetScene().Compiled())});
  }
  for (const Diagnostic& x : renderer->Messages().All()) std::fprintf(stderr, "%s\n", x.ToString().c_str());
  SheetKey& key = layout.key;
  key.title = "Key";
  key.lines = {"auto: the mode the compile gave each sample: the cheapest exact one for its parallax volume, unless its keys force one.",
               "none: the cubemap looked up without correction.",
               "Other panels: that mode forced on every sample whose data allows it."};
  if (!not_applicable.empty()) {
    std::string list;
    for (const std::string& m : not_applicable) list += (list.empty() ? "" : ", ") + m;
    key.lines.push_back("Not shown: " + list + " (not applicable to " + stem + ").");
  }
  key.lines.push_back("Colour as Source's LDR output: clamped to 0..1, sRGB-encoded.");
  const std::string sheet = (out_dir / (stem + "_modes.png")).string();
  const ContactSheet drawn = RenderContactSheet(layout);
  if (!drawn.error.empty()) {
    CommandError("demo", sheet + ": " + drawn.error);
    return kExitUsage;
  }
  if (const std::string e = WriteImageFile(sheet, drawn.image); !e.empty()) {
    CommandError("demo", e);
    return kExitUsage;
  }
  std::printf("parallax9 demo: %s from %s, one image per mode (auto = each sample's own):\n", stem.c_str(), a.camera_entity.c_str());
  for (const std::string& p : written) std::printf("  %s\n", p.c_str());
  std::printf("  %s  (all of them side by side, labelled)\n", sheet.c_str());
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
  return std::function<int()>([a] { return RunDemo(*a); });
}});

}  // namespace
}  // namespace p9::tools
