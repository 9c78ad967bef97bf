// The speed/accuracy trade: timing, reference comparison and validator cost per mode and size.
#include "reference/tradeoff.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "engine/renderer.h"
#include "shadercompile/validator.h"
#include "textformat.h"

namespace p9 {
namespace {

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

FrameTimes Median(std::vector<double> ms) {
  FrameTimes t;
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  t.min = ms.front();
  t.max = ms.back();
  const std::size_t n = ms.size();
  t.median = n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  return t;
}

std::string SceneName(const std::filesystem::path& input) {
  return std::filesystem::is_directory(input) ? input.filename().string() : input.stem().string();
}

}  // namespace

ShaderCost ModeShaderCost(ParallaxMode mode) {
  static std::mutex mutex;
  static std::map<ParallaxMode, ShaderCost> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(mode); it != cache.end()) return it->second;
  ShaderCost cost;
  const bool ps30 = mode == ParallaxMode::kConvex || mode == ParallaxMode::kConcave;
  cost.source = ps30 ? "lightmappedgeneric_ps30.glsl" : "lightmappedgeneric_ps20b.glsl";
  const std::filesystem::path dir = P9_TRADEOFF_STDSHADERS_DIR;
  const std::string source = ReadText(dir / cost.source);
  if (source.empty()) {
    cost.error = "cannot read " + (dir / cost.source).string();
    return cache[mode] = cost;
  }
  const std::vector<Profile> profiles = ps30 ? std::vector<Profile>{Profile::kPs30}
                                             : std::vector<Profile>{Profile::kPs20, Profile::kPs2b, Profile::kPs30};
  for (Profile profile : profiles) {
    ValidateOptions options;
    options.profile = profile;
    options.file_name = (dir / cost.source).string();
    options.defines = {{"ENVMAP", "1"}, {"MODE", std::to_string(static_cast<int>(mode))}};
    options.include_dirs = {dir.string(), P9_TRADEOFF_TEXTUREPACK_GLSL_DIR};
    const ValidationResult result = ValidateShader(source, options);
    if (!result.ok()) {
      for (const ShaderDiagnostic& d : result.diagnostics)
        if (d.severity == ShaderSeverity::kError && cost.error.empty()) cost.error = std::string(ProfileName(profile)) + ": " + d.message;
      continue;
    }
    cost.profile = ProfileName(profile);
    cost.slots = result.slots.total();
    cost.arithmetic = result.slots.arithmetic;
    cost.texture = result.slots.texture;
    cost.error.clear();
    break;
  }
  return cache[mode] = cost;
}

std::vector<std::filesystem::path> BundledScenes() {
  std::vector<std::filesystem::path> scenes;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(P9_TRADEOFF_SCENES_DIR, ec))
    if (entry.path().extension() == ".vmf") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

std::filesystem::path BundledGame() { return std::filesystem::path(P9_TRADEOFF_SCENES_DIR) / "game"; }

namespace {

// One renderer's rows: every applicable mode of every view against the reference traced with
// `reference_cubes`; `keep_images` keeps the reflections for the contact sheet.
void MeasureScene(Renderer& renderer, const std::string& scene, const std::string& cubemaps, int size, bool keep_images,
                  const std::filesystem::path& reference_cubes, const TradeoffOptions& options, TradeoffReport& report, Diagnostics& diagnostics) {
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  // Which modes apply: ForceMode says which samples keep their own; a mode every sample refuses
  // is not measured.
  std::vector<ParallaxMode> modes;
  std::map<ParallaxMode, std::vector<std::string>> notes;
  const std::size_t samples = renderer.GetScene().Compiled().cubemaps.size();
  for (ParallaxMode mode : options.modes) {
    std::vector<std::string> kept = renderer.GetScene().ForceMode(mode);
    renderer.GetScene().RestoreModes();
    if (samples > 0 && kept.size() >= samples) {
      const std::string skipped = scene + ": " + std::string(ParallaxModeName(mode)) + " not applicable (" + kept.front() + ")";
      if (std::find(report.skipped.begin(), report.skipped.end(), skipped) == report.skipped.end()) report.skipped.push_back(skipped);
      continue;
    }
    modes.push_back(mode);
    notes[mode] = std::move(kept);
  }
  ReferenceTracer tracer(renderer, reference_cubes);
  if (!tracer.Error().empty()) {
    diagnostics.Error({scene, 0, 0}, tracer.Error());
    return;
  }
  for (const std::string& view_name : options.views) {
    std::optional<Camera> camera = CameraFromEntity(renderer.GetScene().Map(), view_name, diagnostics);
    if (!camera) continue;
    camera->width = options.width;
    camera->height = options.height;
    progress(scene + " " + view_name + " cubemap " + std::to_string(size) + ": tracing the reference");
    ReferenceView reference = tracer.Trace(*camera);
    TradeoffView images{scene, view_name, size, reference.reflection, reference.mask, {}};
    for (ParallaxMode mode : modes) {
      TradeoffResult r;
      r.scene = scene;
      r.view = view_name;
      r.cubemaps = cubemaps;
      r.mode = mode;
      r.cubemap_size = size;
      r.notes = notes[mode];
      r.cost = ModeShaderCost(mode);
      const Image raster = renderer.Render(*camera, mode, false, nullptr, RenderOutput::kReflection).image;
      r.error = CompareReflection(raster, reference.reflection, reference.mask);
      if (options.time_frames) {
        std::vector<double> ms;
        for (int i = 0; i < options.warmup_frames + options.frames; ++i) {
          const auto start = std::chrono::steady_clock::now();
          (void)renderer.Render(*camera, mode, false);
          const auto end = std::chrono::steady_clock::now();
          if (i >= options.warmup_frames) ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        }
        r.frame_ms = Median(ms);
      }
      progress(scene + " " + view_name + " cubemap " + std::to_string(size) + " " + std::string(ParallaxModeName(mode)) + ": psnr " +
               Fixed(r.error.psnr_db, 2) + " dB, rmse " + Fixed(r.error.rmse, 4) + ", median " + Fixed(r.frame_ms.median, 2) + " ms");
      report.results.push_back(std::move(r));
      if (keep_images) images.reflections.emplace_back(mode, raster);
    }
    if (keep_images) report.views.push_back(std::move(images));
  }
  renderer.GetScene().RestoreModes();
}

}  // namespace

TradeoffReport RunTradeoff(const TradeoffOptions& options, Diagnostics& diagnostics) {
  TradeoffReport report;
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  const int largest = options.cubemap_sizes.empty() ? 0 : *std::max_element(options.cubemap_sizes.begin(), options.cubemap_sizes.end());
  report.reference_size = options.reference_size > 0 ? options.reference_size : largest;
  for (const std::filesystem::path& input : options.inputs) {
    const std::string name = SceneName(input);
    const bool bsp = IsBspPath(input);
    // A BSP is measured twice, as separate scenes: with parallax9's rebuilt cubemaps at every size,
    // and with the cubemaps VBSP baked into its pakfile at their own size.
    const std::string rebuilt_scene = bsp ? name + " (rebuilt)" : name;
    auto open = [&](int size, bool rebuild) {
      RenderSetup setup;
      setup.input = input;
      setup.games = options.games;
      setup.cache = options.cache / (name + "_" + (rebuild || !bsp ? std::to_string(size) : std::string("baked")));
      setup.cubemap_size = size;
      setup.rebuild_cubemaps = bsp && rebuild;
      setup.progress = [&, size](const std::string& s) { progress(name + " " + std::to_string(size) + ": " + s); };
      return Renderer::Open(setup, diagnostics);
    };
    // The reference cubemaps: built (when stale) before any size is measured.
    std::filesystem::path reference_cubes;
    if (std::unique_ptr<Renderer> r = open(report.reference_size, true)) reference_cubes = r->CompiledDir() / "cubemaps";
    else continue;
    for (int size : options.cubemap_sizes)
      if (std::unique_ptr<Renderer> renderer = open(size, true))
        MeasureScene(*renderer, rebuilt_scene, bsp ? "rebuilt" : "compiled", size, size == largest, reference_cubes, options, report, diagnostics);
    if (!bsp) continue;
    if (std::unique_ptr<Renderer> renderer = open(0, false)) {
      const auto& cubemaps = renderer->GetScene().Compiled().cubemaps;
      const int baked = cubemaps.empty() ? 0 : cubemaps.front().vpd.size;
      MeasureScene(*renderer, name + " (baked)", "baked", baked, true, reference_cubes, options, report, diagnostics);
    }
  }
  return report;
}

const TradeoffResult* FindResult(const TradeoffReport& report, const std::string& scene, const std::string& view, ParallaxMode mode,
                                 int cubemap_size) {
  for (const TradeoffResult& r : report.results)
    if (r.scene == scene && r.view == view && r.mode == mode && r.cubemap_size == cubemap_size) return &r;
  return nullptr;
}

nlohmann::json TradeoffJson(const TradeoffReport& report) {
  nlohmann::json results = nlohmann::json::array();
  for (const TradeoffResult& r : report.results) {
    results.push_back({{"scene", r.scene},
                       {"view", r.view},
                       {"cubemaps", r.cubemaps},
                       {"mode", std::string(ParallaxModeName(r.mode))},
                       {"cubemap_size", r.cubemap_size},
                       {"frame_ms", {{"min", r.frame_ms.min}, {"median", r.frame_ms.median}, {"max", r.frame_ms.max}}},
                       {"rmse", r.error.rmse},
                       {"psnr_db", r.error.psnr_db},
                       {"max_error", r.error.max_error},
                       {"reflective_pixels", r.error.pixels},
                       {"slots", r.cost.slots},
                       {"profile", r.cost.profile},
                       {"notes", r.notes}});
  }
  nlohmann::json shape = nlohmann::json::array();
  for (const ShapeCheck& c : CheckExpectedShape(report))
    shape.push_back({{"claim", c.claim}, {"measured", c.measured}, {"holds", c.holds ? nlohmann::json(*c.holds) : nlohmann::json(nullptr)}});
  return {{"results", results}, {"reference_cubemap_size", report.reference_size}, {"skipped", report.skipped}, {"expected_shape", shape}};
}

std::string TradeoffMarkdown(const TradeoffReport& report, const std::string& command_line, const std::string& sheet_name,
                             const std::string& plot_name) {
  std::ostringstream md;
  md << "# parallax9 tradeoff\n\n`" << command_line << "`\n\n"
     << "Error is over reflective pixels against the ray-traced reference (linear RGB, PSNR with peak 1); frame time is one "
        "`Renderer::Render` on llvmpipe (draw and readback), median of the timed frames with min and max; slots are the DX9 "
        "validator's estimate for LightmappedGeneric's pixel shader with that mode. The reference is shaded from "
     << report.reference_size << "-texel cubemaps at every size.\n\n";
  std::string key;
  for (const TradeoffResult& r : report.results) {
    const std::string k = r.scene + "/" + r.view;
    if (k != key) {
      key = k;
      md << "\n## " << r.scene << " — " << r.view << "\n\n"
         << "| cubemap | mode | median ms | min–max ms | RMSE | PSNR dB | max error | slots | profile |\n"
         << "|---|---|---|---|---|---|---|---|---|\n";
    }
    md << "| " << r.cubemap_size << " | " << ParallaxModeName(r.mode) << " | " << Fixed(r.frame_ms.median, 2) << " | "
       << Fixed(r.frame_ms.min, 2) << "–" << Fixed(r.frame_ms.max, 2) << " | " << Fixed(r.error.rmse, 4) << " | " << Fixed(r.error.psnr_db, 2)
       << " | " << Fixed(r.error.max_error, 3) << " | " << r.cost.slots << " | " << (r.cost.profile.empty() ? "—" : r.cost.profile) << " |\n";
  }
  md << "\n## Expected shape\n\n| claim | holds | measured |\n|---|---|---|\n";
  for (const ShapeCheck& c : CheckExpectedShape(report))
    md << "| " << c.claim << " | " << (c.holds ? (*c.holds ? "yes" : "**no**") : "—") << " | " << c.measured << " |\n";
  if (!report.skipped.empty()) {
    md << "\n## Not applicable\n\n";
    for (const std::string& s : report.skipped) md << "* " << s << "\n";
  }
  md << "\n![contact sheet](" << sheet_name << ")\n\n![error against cost](" << plot_name << ")\n";
  return md.str();
}

std::string TradeoffSvg(const TradeoffReport& report) {
  const double W = 720, H = 480, left = 70, right = 150, top = 30, bottom = 60;
  bool timed = false;
  double xmax = 0, ymax = 0;
  for (const TradeoffResult& r : report.results) timed = timed || r.frame_ms.median > 0;
  auto xof = [&](const TradeoffResult& r) { return timed ? r.frame_ms.median : static_cast<double>(r.cost.slots); };
  for (const TradeoffResult& r : report.results) xmax = std::max(xmax, xof(r)), ymax = std::max(ymax, r.error.rmse);
  xmax = xmax > 0 ? xmax * 1.1 : 1;
  ymax = ymax > 0 ? ymax * 1.1 : 1;
  const char* colours[6] = {"#d62728", "#ff7f0e", "#2ca02c", "#1f77b4", "#9467bd", "#8c564b"};
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<line x1=\"" << left << "\" y1=\"" << H - bottom << "\" x2=\"" << W - right << "\" y2=\"" << H - bottom << "\" stroke=\"black\"/>\n"
      << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << H - bottom << "\" stroke=\"black\"/>\n"
      << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 20 << "\" text-anchor=\"middle\">"
      << (timed ? "median frame time (ms, llvmpipe)" : "pixel shader slots (validator estimate)") << "</text>\n"
      << "<text x=\"15\" y=\"" << (top + H - bottom) / 2 << "\" transform=\"rotate(-90 15 " << (top + H - bottom) / 2
      << ")\" text-anchor=\"middle\">RMSE against the reference</text>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = xmax * i / 4, fy = ymax * i / 4;
    const double px = left + (W - left - right) * i / 4, py = H - bottom - (H - top - bottom) * i / 4;
    svg << "<text x=\"" << px << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">" << Fixed(fx, timed ? 1 : 0) << "</text>\n"
        << "<text x=\"" << left - 6 << "\" y=\"" << py + 4 << "\" text-anchor=\"end\">" << Fixed(fy, 3) << "</text>\n";
  }
  for (const TradeoffResult& r : report.results) {
    const double px = left + (W - left - right) * xof(r) / xmax, py = H - bottom - (H - top - bottom) * r.error.rmse / ymax;
    const double radius = 2.0 + std::log2(std::max(r.cubemap_size, 8)) - 3.0;
    svg << "<circle cx=\"" << Fixed(px, 1) << "\" cy=\"" << Fixed(py, 1) << "\" r=\"" << Fixed(radius, 1) << "\" fill=\""
        << colours[static_cast<int>(r.mode) % 6] << "\" fill-opacity=\"0.7\"><title>" << r.scene << " " << r.view << " "
        << ParallaxModeName(r.mode) << " " << r.cubemap_size << "</title></circle>\n";
  }
  for (int m = 0; m < 6; ++m) {
    const double y = top + 10 + 18 * m;
    svg << "<circle cx=\"" << W - right + 20 << "\" cy=\"" << y << "\" r=\"5\" fill=\"" << colours[m] << "\"/>"
        << "<text x=\"" << W - right + 30 << "\" y=\"" << y + 4 << "\">" << ParallaxModeName(static_cast<ParallaxMode>(m)) << "</text>\n";
  }
  svg << "<text x=\"" << W - right + 12 << "\" y=\"" << top + 130 << "\">larger dot:</text>\n"
      << "<text x=\"" << W - right + 12 << "\" y=\"" << top + 146 << "\">larger cubemap</text>\n</svg>\n";
  return svg.str();
}

ContactSheetLayout TradeoffSheetLayout(const TradeoffReport& report) {
  ContactSheetLayout layout;
  layout.text_px = 14;
  std::vector<ParallaxMode> modes;  // every mode measured in some view, in enum order
  for (const TradeoffView& v : report.views)
    for (const auto& [mode, image] : v.reflections)
      if (std::find(modes.begin(), modes.end(), mode) == modes.end()) modes.push_back(mode);
  std::sort(modes.begin(), modes.end());
  layout.columns = 1 + static_cast<int>(modes.size());
  layout.title = "parallax9 tradeoff: the reflection term of each correction mode against the ray-traced reference (shaded from " +
                 std::to_string(report.reference_size) + "-texel cubemaps at every size)";
  layout.column_headers.push_back("reference (ray traced)");
  for (ParallaxMode m : modes) layout.column_headers.emplace_back(ParallaxModeName(m));
  for (const TradeoffView& v : report.views) {
    const std::string where = v.scene + "\n" + v.view + "\ncubemap " + std::to_string(v.cubemap_size);
    layout.row_headers.push_back(where + "\n\nreflection");
    layout.row_headers.push_back(where + "\n\nerror");
    std::vector<SheetPanel> top{{v.reference, {"ray-traced reference"}}}, bottom{{v.mask, {"reflective pixels (white)"}}};
    for (ParallaxMode m : modes) {
      const std::string name(ParallaxModeName(m));
      const auto it = std::find_if(v.reflections.begin(), v.reflections.end(), [&](const auto& r) { return r.first == m; });
      const TradeoffResult* r = FindResult(report, v.scene, v.view, m, v.cubemap_size);
      if (it == v.reflections.end() || r == nullptr) {
        // RunTradeoff's note "<scene>: <mode> not applicable (<why>)" says why, when there is one.
        std::string why = "not measured in this view";
        const std::string prefix = v.scene + ": " + name + " not applicable (";
        for (const std::string& s : report.skipped)
          if (s.rfind(prefix, 0) == 0 && s.back() == ')') why = s.substr(prefix.size(), s.size() - prefix.size() - 1);
        top.push_back({Image(), {name + ": not applicable", why}});
        bottom.push_back({Image(), {name + ": no error to show"}});
        continue;
      }
      const std::string time = r->frame_ms.median > 0 ? "median " + Fixed(r->frame_ms.median, 2) + " ms" : "frame time not measured";
      top.push_back({it->second, {"PSNR " + Fixed(r->error.psnr_db, 2) + " dB", time}});
      bottom.push_back({ErrorHeatMap(it->second, v.reference, v.mask),
                        {"RMSE " + Fixed(r->error.rmse, 4), "max error " + Fixed(r->error.max_error, 3)}});
    }
    for (auto* row : {&top, &bottom})
      for (SheetPanel& p : *row) layout.panels.push_back(std::move(p));
  }
  SheetKey& key = layout.key;
  key.title = "Error colour scale: the largest channel of |mode - reference| per reflective pixel (linear RGB)";
  for (int i = 0; i <= 6; ++i) key.ramp.push_back(ErrorHeatColour(kErrorHeatFullScale * static_cast<float>(i) / 6.0f));
  key.ramp_ticks = {"0", Fixed(kErrorHeatFullScale / 3.0, 3), Fixed(kErrorHeatFullScale * 2.0 / 3.0, 3),
                    Fixed(kErrorHeatFullScale, 2) + " and more"};
  key.swatches.push_back({{kErrorHeatNotReflective, kErrorHeatNotReflective, kErrorHeatNotReflective}, "reflects no cubemap (not measured)"});
  key.lines = {"PSNR and RMSE over the reflective pixels (peak 1; higher PSNR is better). Frame time: median Renderer::Render on "
               "llvmpipe (draw and readback)."};
  return layout;
}

}  // namespace p9
