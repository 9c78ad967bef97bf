// The speed/accuracy trade: timing, reference comparison and validator cost per mode and size.
#include "reference/tradeoff.h"
#include "reference/tradeoffjobs.h"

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
#include "tradeofforacle.h"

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

using Progress = std::function<void(const std::string&)>;

// One row: `mode` at the scene's current K against the view's reference, its seams and frame
// time; `raster` receives the reflection measured.
TradeoffResult MeasureRow(Renderer& renderer, const Camera& camera, ParallaxMode mode, const ReferenceView& reference, const SeamBand& band,
                          const TradeoffOptions& options, Image& raster) {
  TradeoffResult r;
  r.mode = mode;
  r.blend = renderer.GetScene().Blend();
  r.cost = ModeShaderCost(mode);
  raster = renderer.Render(camera, mode, false, nullptr, RenderOutput::kReflection).image;
  r.error = CompareReflection(raster, reference.reflection, reference.mask);
  r.seam = MeasureSeams(raster, reference.reflection, band);
  if (options.time_frames) {
    std::vector<double> ms;
    for (int i = 0; i < options.warmup_frames + options.frames; ++i) {
      const auto start = std::chrono::steady_clock::now();
      (void)renderer.Render(camera, mode, false);
      const auto end = std::chrono::steady_clock::now();
      if (i >= options.warmup_frames) ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    r.frame_ms = Median(ms);
  }
  return r;
}

std::string SeamText(const std::optional<SeamError>& seam) {
  if (!seam) return "no seam";
  return "seam psnr " + Fixed(seam->psnr_db, 2) + " dB, jump " + (seam->jump ? Fixed(*seam->jump, 2) : std::string("-"));
}

// The prop's pixels in a kWorldPosition render: reflective, and inside its bounds shrunk by
// kPropBoundsShrink (so the floor it stands on does not count).
Image PropPixels(const Image& position, const std::pair<glm::vec3, glm::vec3>& bounds, int& count) {
  Image mask(position.width, position.height);
  const glm::vec3 lo = bounds.first + kPropBoundsShrink, hi = bounds.second - kPropBoundsShrink;
  count = 0;
  for (int y = 0; y < position.height; ++y)
    for (int x = 0; x < position.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f || p[0] < lo.x || p[0] > hi.x || p[1] < lo.y || p[1] > hi.y || p[2] < lo.z || p[2] > hi.z) continue;
      std::fill_n(mask.At(x, y), 4, 1.0f);
      ++count;
    }
  return mask;
}

// The prop along `path` at the scene's current K, the camera keeping its offset from the prop.
PropPathResult MeasurePropPath(Renderer& renderer, const Camera& camera, const PropPath& path) {
  Scene& scene = renderer.GetScene();
  PropPathResult result;
  result.blend = scene.Blend();
  result.steps = path.steps;
  Image last_reflection, last_mask;
  double sum = 0;
  int defined = 0;
  for (int i = 0; i < path.steps; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(path.steps - 1);
    const glm::vec3 at = path.from + (path.to - path.from) * t;
    (void)scene.MoveProp(path.prop, at);  // RunTradeoff checked the prop exists
    Camera moved = camera;
    moved.origin += glm::dvec3(at - path.from);
    int pixels = 0;
    const Image position = renderer.Render(moved, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
    Image mask = PropPixels(position, scene.PropBounds(path.prop).value_or(std::pair<glm::vec3, glm::vec3>{}), pixels);
    Image reflection = renderer.Render(moved, std::nullopt, false, nullptr, RenderOutput::kReflection).image;
    result.prop_pixels.push_back(pixels);
    if (i > 0) {
      Image both(mask.width, mask.height);
      bool any = false;
      for (std::size_t k = 0; k < both.pixels.size(); ++k) {
        both.pixels[k] = std::min(mask.pixels[k], last_mask.pixels[k]);
        any = any || both.pixels[k] > 0.5f;
      }
      std::optional<double> step;
      if (any) step = CompareReflection(reflection, last_reflection, both).rmse;
      result.step_rmse.push_back(step);
      if (step) {
        sum += *step;
        ++defined;
        if (!result.max_step || *step > *result.max_step) result.max_step = *step, result.max_at = i;
      }
    }
    last_reflection = std::move(reflection);
    last_mask = std::move(mask);
  }
  if (defined > 0) result.mean_step = sum / defined;
  return result;
}

// The prop path on every view, at K = 1 and at each K > 1 of `blends`; the prop goes back where it
// was.
void MeasurePropPaths(Renderer& renderer, const std::string& scene_name, int size, const std::vector<Camera>& cameras,
                      const std::vector<std::string>& views, const TradeoffOptions& options, TradeoffReport& report, const Progress& progress) {
  const PropPath& path = *options.prop_path;
  Scene& scene = renderer.GetScene();
  const std::optional<std::pair<glm::vec3, glm::vec3>> rest = scene.PropBounds(path.prop);
  if (!rest) return;
  std::vector<int> blends{1};
  for (int k : options.blends)
    if (k > 1) blends.push_back(k);
  const int previous = scene.Blend();
  for (std::size_t v = 0; v < cameras.size(); ++v)
    for (int k : blends) {
      scene.SetBlend(k);
      progress(scene_name + " " + views[v] + " cubemap " + std::to_string(size) + " blend " + std::to_string(k) + ": moving " + path.prop +
               " in " + std::to_string(path.steps) + " steps");
      PropPathResult r = MeasurePropPath(renderer, cameras[v], path);
      r.scene = scene_name;
      r.view = views[v];
      r.cubemap_size = size;
      progress(scene_name + " " + views[v] + " blend " + std::to_string(k) + ": " +
               (r.max_step ? "prop step max " + Fixed(*r.max_step, 4) + " (step " + std::to_string(r.max_at) + "), mean " + Fixed(*r.mean_step, 4)
                           : path.prop + " is never in view in two frames running"));
      report.prop_path_results.push_back(std::move(r));
    }
  // Back to its own origin: MoveProp translates, so the bounds moved by as much as the origin.
  (void)scene.MoveProp(path.prop, path.from);
  if (const auto at_from = scene.PropBounds(path.prop)) (void)scene.MoveProp(path.prop, path.from + (rest->first - at_from->first));
  scene.SetBlend(previous);
}

// Where the sample changes, in every sample's own mode (the same pixels for every mode and K of a
// view): the draw's sample at K = 1 and the strongest slot at kSeamBlend. Leaves K = 1 set.
std::vector<Image> SampleOrigins(Renderer& renderer, const Camera& camera) {
  std::vector<Image> origins;
  for (int k : {1, kSeamBlend}) {
    renderer.GetScene().SetBlend(k);
    origins.push_back(renderer.Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image);
  }
  renderer.GetScene().SetBlend(1);
  return origins;
}

// Every K of one mode on one view; K = 1 rendered once more after the blended rows (the colour
// frame and the reflection), to check bit for bit that blending leaves nothing behind.
void MeasureMode(Renderer& renderer, const Camera& camera, ParallaxMode mode, const ReferenceView& reference, const SeamBand& band,
                 const TradeoffOptions& options, const TradeoffResult& row, TradeoffReport& report, TradeoffView* images, const Progress& progress) {
  Scene& scene = renderer.GetScene();
  std::optional<std::size_t> k1_row;
  Image k1_raster, k1_colour;
  bool blended = false;
  for (int k : options.blends) {
    scene.SetBlend(k);
    Image raster;
    TradeoffResult r = MeasureRow(renderer, camera, mode, reference, band, options, raster);
    r.scene = row.scene, r.view = row.view, r.cubemaps = row.cubemaps, r.cubemap_size = row.cubemap_size, r.notes = row.notes;
    progress(r.scene + " " + r.view + " cubemap " + std::to_string(r.cubemap_size) + " " + std::string(ParallaxModeName(mode)) + " blend " +
             std::to_string(k) + ": psnr " + Fixed(r.error.psnr_db, 2) + " dB, rmse " + Fixed(r.error.rmse, 4) + ", " + SeamText(r.seam) +
             ", median " + Fixed(r.frame_ms.median, 2) + " ms");
    if (k == 1 && !k1_row) {
      k1_row = report.results.size(), k1_raster = raster;
      k1_colour = renderer.Render(camera, mode, false).image;
    }
    blended = blended || k > 1;
    report.results.push_back(std::move(r));
    if (images != nullptr && k == options.blends.front()) images->reflections.emplace_back(mode, std::move(raster));
  }
  if (!k1_row || !blended) return;
  scene.SetBlend(1);
  const Image again = renderer.Render(camera, mode, false, nullptr, RenderOutput::kReflection).image;
  const Image colour = renderer.Render(camera, mode, false).image;
  report.results[*k1_row].rerender_identical = again.pixels == k1_raster.pixels && colour.pixels == k1_colour.pixels;
}

// One renderer's rows: every applicable mode of every view at every K against the reference traced
// with `reference_cubes`; `keep_images` keeps the reflections for the contact sheet and runs the
// prop path.
void MeasureScene(Renderer& renderer, const std::string& scene, const std::string& cubemaps, int size, bool keep_images,
                  const std::filesystem::path& reference_cubes, const TradeoffOptions& options, TradeoffReport& report, Diagnostics& diagnostics) {
  const Progress progress = [&](const std::string& s) {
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
  std::map<ParallaxMode, int> chosen;
  for (const LoadedCubemap& c : renderer.GetScene().Compiled().cubemaps) ++chosen[c.vpd.mode];
  if (!chosen.empty())
    report.exact_modes[scene] =
        std::max_element(chosen.begin(), chosen.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
  std::string cube_error;
  const std::vector<std::optional<CubeMips>> cubes = ReadCubeMips(renderer, renderer.CompiledDir() / "cubemaps", cube_error);
  const std::vector<std::optional<CubeMips>> reference_mips = ReadCubeMips(renderer, reference_cubes, cube_error);
  // A BSP's baked cubes are VTFs in its pakfile, not EXRs: such a scene has no oracle columns.
  const bool oracle = cube_error.empty();
  // The note names no cache path, so a sweep's merged report reads as the in-process one.
  if (!oracle)
    report.skipped.push_back(scene + ": no oracle (" +
                             (cubemaps == "baked" ? std::string("its cubemaps are the map's baked VTFs, which the oracle does not read") : cube_error) + ")");
  const int previous_blend = renderer.GetScene().Blend();
  std::vector<Camera> cameras;
  std::vector<std::string> views;
  for (const std::string& view_name : options.views) {
    std::optional<Camera> camera = CameraFromEntity(renderer.GetScene().Map(), view_name, diagnostics);
    if (!camera) continue;
    camera->width = options.width;
    camera->height = options.height;
    cameras.push_back(*camera);
    views.push_back(view_name);
    progress(scene + " " + view_name + " cubemap " + std::to_string(size) + ": tracing the reference");
    renderer.GetScene().SetBlend(1);
    ReferenceView reference = tracer.Trace(*camera);
    const SeamBand band = FindSeamBand(SampleOrigins(renderer, *camera), reference.mask);
    TradeoffView images{scene, view_name, size, reference.reflection, reference.mask, {}, {}};
    const std::map<int, ViewOracle> oracles =
        oracle ? MeasureOracles(renderer, *camera, reference, cubes, reference_mips, options.blends) : std::map<int, ViewOracle>{};
    if (const auto it = oracles.find(report.sheet_blend); it != oracles.end()) images.oracle = it->second.reflection;
    for (ParallaxMode mode : modes) {
      TradeoffResult row;
      row.scene = scene, row.view = view_name, row.cubemaps = cubemaps, row.cubemap_size = size, row.notes = notes[mode];
      const std::size_t first = report.results.size();
      MeasureMode(renderer, *camera, mode, reference, band, options, row, report, keep_images ? &images : nullptr, progress);
      AttachOracle(report.results, first, oracles);
    }
    if (keep_images) report.views.push_back(std::move(images));
  }
  renderer.GetScene().SetBlend(previous_blend);
  renderer.GetScene().RestoreModes();
  if (keep_images && options.prop_path) MeasurePropPaths(renderer, scene, size, cameras, views, options, report, progress);
}

// Like with like: each sample's cube rebuilt at its baked size against the baked VTF, one
// rebuild per size the map's samples have.
template <typename Open, typename Forward>
void CompareCaptures(const std::filesystem::path& input, Open& open, Forward& forward, TradeoffReport& report) {
  Diagnostics read;  // the map opened above; its messages were reported then
  const std::optional<BspMap> map = ReadBspMap(input, read);
  if (!map) return;
  std::map<int, std::vector<const BspCubemapSample*>> by_size;
  for (const BspCubemapSample& s : map->cubemaps) by_size[s.size].push_back(&s);
  for (const auto& [size, samples] : by_size) {
    std::unique_ptr<Renderer> renderer = open(size, true);
    if (!renderer) continue;
    for (const BspCubemapSample* s : samples)
      report.captures.push_back(
          CompareCapture(*map, *s, renderer->CompiledDir() / "cubemaps" / (std::filesystem::path(s->texture).filename().string() + ".exr")));
    forward(*renderer);
  }
}

}  // namespace

TradeoffReport RunTradeoffMap(const TradeoffOptions& map_options, const TradeoffMapViews& job, Diagnostics& diagnostics) {
  TradeoffOptions options = map_options;
  options.views = job.views;
  const std::filesystem::path& input = job.input;
  TradeoffReport report;
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  const int largest = options.cubemap_sizes.empty() ? 0 : *std::max_element(options.cubemap_sizes.begin(), options.cubemap_sizes.end());
  report.reference_size = options.reference_size > 0 ? options.reference_size : largest;
  report.sheet_blend = options.blends.empty() ? 1 : options.blends.front();
  report.prop_path = options.prop_path;
  {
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
    if (std::unique_ptr<Renderer> r = open(report.reference_size, true)) {
      reference_cubes = r->CompiledDir() / "cubemaps";
      // A prop path naming no prop fails here, before minutes of measuring.
      if (options.prop_path && !r->GetScene().PropBounds(options.prop_path->prop)) {
        diagnostics.Error({input.string(), 0, 0}, "--prop-path: no prop has the targetname '" + options.prop_path->prop + "'");
        return report;
      }
    } else {
      return report;
    }
    // What a renderer reports while it draws joins the run's diagnostics.
    auto forward = [&](const Renderer& r) {
      for (const Diagnostic& x : r.Messages().All()) diagnostics.Report(x.severity, x.where, x.message);
    };
    for (int size : options.cubemap_sizes)
      if (std::unique_ptr<Renderer> renderer = open(size, true)) {
        MeasureScene(*renderer, rebuilt_scene, bsp ? "rebuilt" : "compiled", size, size == largest, reference_cubes, options, report, diagnostics);
        forward(*renderer);
      }
    if (!bsp) return report;
    if (std::unique_ptr<Renderer> renderer = open(0, false)) {
      const auto& cubemaps = renderer->GetScene().Compiled().cubemaps;
      const int baked = cubemaps.empty() ? 0 : cubemaps.front().vpd.size;
      MeasureScene(*renderer, name + " (baked)", "baked", baked, true, reference_cubes, options, report, diagnostics);
      forward(*renderer);
    }
    if (job.captures) CompareCaptures(input, open, forward, report);
  }
  return report;
}

TradeoffReport RunTradeoff(const TradeoffOptions& options, Diagnostics& diagnostics) {
  std::vector<TradeoffReport> parts;
  const std::vector<TradeoffMapViews> jobs = ResolveTradeoffViews(options, diagnostics);
  for (const TradeoffMapViews& job : jobs) parts.push_back(RunTradeoffMap(options, job, diagnostics));
  return MergeTradeoffParts(options, jobs, std::move(parts));
}

const TradeoffResult* FindResult(const TradeoffReport& report, const std::string& scene, const std::string& view, ParallaxMode mode,
                                 int cubemap_size, int blend) {
  for (const TradeoffResult& r : report.results)
    if (r.scene == scene && r.view == view && r.mode == mode && r.cubemap_size == cubemap_size && r.blend == blend) return &r;
  return nullptr;
}

namespace {

nlohmann::json Optional(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json CaptureJson(const TradeoffReport& report) {
  static const char* const kFaces[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  nlohmann::json out = nlohmann::json::array();
  for (const CaptureComparison& c : report.captures) {
    nlohmann::json faces = nlohmann::json::array();
    for (std::size_t f = 0; f < 6 && c.problem.empty(); ++f)
      faces.push_back({{"face", kFaces[f]}, {"rmse", c.faces[f].rmse}, {"psnr_db", c.faces[f].psnr_db}, {"max_error", c.faces[f].max_error}});
    nlohmann::json entry = {{"sample", c.sample}, {"size", c.size}, {"baked", c.baked}, {"faces", faces}};
    if (c.problem.empty()) {
      entry["rmse"] = c.overall.rmse, entry["psnr_db"] = c.overall.psnr_db, entry["max_error"] = c.overall.max_error;
    } else {
      entry["rmse"] = nullptr, entry["psnr_db"] = nullptr, entry["max_error"] = nullptr, entry["problem"] = c.problem;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json PropPathJson(const TradeoffReport& report) {
  nlohmann::json out = nlohmann::json::array();
  for (const PropPathResult& p : report.prop_path_results) {
    nlohmann::json steps = nlohmann::json::array();
    for (const std::optional<double>& s : p.step_rmse) steps.push_back(Optional(s));
    out.push_back({{"scene", p.scene},
                   {"view", p.view},
                   {"cubemap_size", p.cubemap_size},
                   {"prop", report.prop_path ? report.prop_path->prop : std::string()},
                   {"blend", p.blend},
                   {"steps", p.steps},
                   {"max_step", Optional(p.max_step)},
                   {"max_step_at", p.max_step ? nlohmann::json(p.max_at) : nlohmann::json(nullptr)},
                   {"mean_step", Optional(p.mean_step)},
                   {"step_rmse", steps},
                   {"prop_pixels", p.prop_pixels}});
  }
  return out;
}

// The gaps table: each row's PSNR against its oracle's, and the floor's two parts.
void OracleGapsMarkdown(const TradeoffReport& report, std::ostringstream& md) {
  md << "\n## Gap to the oracle\n\nThe oracle looks each reflective pixel's exact hit up in its own sample's cube at the row's size, "
        "sampled as the shader samples it (mips, trilinear): the best any correction can do with that cube. Gap = oracle PSNR - "
        "PSNR. The oracle at the reference size ("
     << report.reference_size
     << ") leaves what the sample cannot see (visibility) and the shader's filtering at that size; resolution is the dB the "
        "oracle loses at the row's size. At K > 1 the oracle is the strongest slot's cube alone.\n\n"
     << "| scene | view | cubemap | mode | blend | PSNR dB | oracle PSNR dB | gap dB | visibility floor dB | resolution dB |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto dB = [](const std::optional<double>& v) { return v ? Fixed(*v, 2) : std::string("-"); };
  for (const TradeoffResult& r : report.results)
    md << "| " << r.scene << " | " << r.view << " | " << r.cubemap_size << " | " << ParallaxModeName(r.mode) << " | " << r.blend << " | "
       << Fixed(r.error.psnr_db, 2) << " | " << dB(r.oracle_psnr_db) << " | " << dB(r.oracle_gap_db) << " | "
       << dB(r.oracle_reference_size_psnr_db) << " | " << dB(r.resolution_loss_db) << " |\n";
}

}  // namespace

nlohmann::json TradeoffRowJson(const TradeoffResult& r) {
  const std::optional<bool>& same = r.rerender_identical;
  return {{"scene", r.scene},
          {"view", r.view},
          {"cubemaps", r.cubemaps},
          {"mode", std::string(ParallaxModeName(r.mode))},
          {"cubemap_size", r.cubemap_size},
          {"blend", r.blend},
          {"frame_ms", {{"min", r.frame_ms.min}, {"median", r.frame_ms.median}, {"max", r.frame_ms.max}}},
          {"rmse", r.error.rmse},
          {"psnr_db", r.error.psnr_db},
          {"max_error", r.error.max_error},
          {"reflective_pixels", r.error.pixels},
          {"seam_psnr_db", r.seam ? nlohmann::json(r.seam->psnr_db) : nlohmann::json(nullptr)},
          {"seam_jump", r.seam ? Optional(r.seam->jump) : nlohmann::json(nullptr)},
          {"seam_pixels", r.seam ? r.seam->pixels : 0},
          {"seam_pairs", r.seam ? r.seam->pairs : 0},
          {"rerender_identical", same ? nlohmann::json(*same) : nlohmann::json(nullptr)},
          {"oracle_psnr_db", Optional(r.oracle_psnr_db)},
          {"oracle_gap_db", Optional(r.oracle_gap_db)},
          {"oracle_reference_size_psnr_db", Optional(r.oracle_reference_size_psnr_db)},
          {"resolution_loss_db", Optional(r.resolution_loss_db)},
          {"slots", r.cost.slots},
          {"profile", r.cost.profile},
          {"notes", r.notes}};
}

// The reader of TradeoffRowJson's rows: every field the writer writes, so a row read back writes
// the same JSON (`sweep merge` joins shards through these two; a field added to one belongs in both).
TradeoffResult TradeoffRowFromJson(const nlohmann::json& j) {
  TradeoffResult r;
  j.at("scene").get_to(r.scene), j.at("view").get_to(r.view), j.at("cubemaps").get_to(r.cubemaps);
  const std::optional<ParallaxMode> mode = ParseParallaxMode(j.at("mode").get<std::string>());
  if (!mode) throw std::invalid_argument("\"mode\": " + j.at("mode").dump() + " is not a correction mode");
  r.mode = *mode;
  j.at("cubemap_size").get_to(r.cubemap_size), j.at("blend").get_to(r.blend);
  const nlohmann::json& ms = j.at("frame_ms");
  ms.at("min").get_to(r.frame_ms.min), ms.at("median").get_to(r.frame_ms.median), ms.at("max").get_to(r.frame_ms.max);
  j.at("rmse").get_to(r.error.rmse), j.at("psnr_db").get_to(r.error.psnr_db), j.at("max_error").get_to(r.error.max_error);
  j.at("reflective_pixels").get_to(r.error.pixels);
  if (!j.at("seam_psnr_db").is_null()) {
    SeamError seam;
    seam.psnr_db = j.at("seam_psnr_db").get<double>();
    if (!j.at("seam_jump").is_null()) seam.jump = j.at("seam_jump").get<double>();
    j.at("seam_pixels").get_to(seam.pixels), j.at("seam_pairs").get_to(seam.pairs);
    r.seam = seam;
  }
  if (!j.at("rerender_identical").is_null()) r.rerender_identical = j.at("rerender_identical").get<bool>();
  for (auto [key, field] : {std::pair{"oracle_psnr_db", &r.oracle_psnr_db}, {"oracle_gap_db", &r.oracle_gap_db},
                            {"oracle_reference_size_psnr_db", &r.oracle_reference_size_psnr_db}, {"resolution_loss_db", &r.resolution_loss_db}})
    if (!j.at(key).is_null()) *field = j.at(key).get<double>();
  j.at("slots").get_to(r.cost.slots), j.at("profile").get_to(r.cost.profile), j.at("notes").get_to(r.notes);
  return r;
}

nlohmann::json TradeoffJson(const TradeoffReport& report) {
  nlohmann::json results = nlohmann::json::array();
  for (const TradeoffResult& r : report.results) results.push_back(TradeoffRowJson(r));
  nlohmann::json shape = nlohmann::json::array();
  for (const ShapeCheck& c : CheckExpectedShape(report))
    shape.push_back({{"claim", c.claim}, {"measured", c.measured}, {"holds", c.holds ? nlohmann::json(*c.holds) : nlohmann::json(nullptr)}});
  nlohmann::json out = {{"results", results}, {"reference_cubemap_size", report.reference_size}, {"skipped", report.skipped},
                        {"expected_shape", shape}, {"seam_band_half_width_px", kSeamBandHalfWidth}};
  if (report.prop_path) out["prop_path"] = PropPathJson(report);
  if (!report.captures.empty()) out["capture"] = CaptureJson(report);
  nlohmann::json exact = nlohmann::json::object();  // each scene's own mode (the expected-shape oracle claim)
  for (const auto& [scene, mode] : report.exact_modes) exact[scene] = std::string(ParallaxModeName(mode));
  out["exact_modes"] = exact;
  return out;
}

namespace {

std::optional<double> OptionalFromJson(const nlohmann::json& j) { return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>()); }

PropPathResult PropPathFromJson(const nlohmann::json& j) {
  PropPathResult p;
  j.at("scene").get_to(p.scene), j.at("view").get_to(p.view), j.at("cubemap_size").get_to(p.cubemap_size);
  j.at("blend").get_to(p.blend), j.at("steps").get_to(p.steps);
  p.max_step = OptionalFromJson(j.at("max_step"));
  if (p.max_step) j.at("max_step_at").get_to(p.max_at);
  p.mean_step = OptionalFromJson(j.at("mean_step"));
  for (const nlohmann::json& step : j.at("step_rmse")) p.step_rmse.push_back(OptionalFromJson(step));
  j.at("prop_pixels").get_to(p.prop_pixels);
  return p;
}

ReflectionError ErrorFromJson(const nlohmann::json& j) {
  ReflectionError e;
  j.at("rmse").get_to(e.rmse), j.at("psnr_db").get_to(e.psnr_db), j.at("max_error").get_to(e.max_error);
  return e;
}

CaptureComparison CaptureFromJson(const nlohmann::json& j) {
  CaptureComparison c;
  j.at("sample").get_to(c.sample), j.at("size").get_to(c.size), j.at("baked").get_to(c.baked);
  if (j.contains("problem")) {
    j.at("problem").get_to(c.problem);
    return c;
  }
  const nlohmann::json& faces = j.at("faces");
  if (faces.size() != 6) throw std::invalid_argument("\"faces\" has " + std::to_string(faces.size()) + " entries, not 6");
  for (std::size_t f = 0; f < 6; ++f) c.faces[f] = ErrorFromJson(faces[f]);
  c.overall = ErrorFromJson(j);
  return c;
}

}  // namespace

TradeoffReport TradeoffReportFromJson(const nlohmann::json& j) {
  TradeoffReport report;
  for (const nlohmann::json& row : j.at("results")) report.results.push_back(TradeoffRowFromJson(row));
  j.at("reference_cubemap_size").get_to(report.reference_size);
  j.at("skipped").get_to(report.skipped);
  if (j.contains("prop_path"))
    for (const nlohmann::json& p : j.at("prop_path")) report.prop_path_results.push_back(PropPathFromJson(p));
  if (j.contains("capture"))
    for (const nlohmann::json& c : j.at("capture")) report.captures.push_back(CaptureFromJson(c));
  for (const auto& [scene, mode] : j.at("exact_modes").items()) {
    const std::optional<ParallaxMode> parsed = ParseParallaxMode(mode.get<std::string>());
    if (!parsed) throw std::invalid_argument("\"exact_modes\": " + mode.dump() + " is not a correction mode");
    report.exact_modes[scene] = *parsed;
  }
  return report;
}

std::string TradeoffMarkdown(const TradeoffReport& report, const std::string& command_line, const std::string& sheet_name,
                             const std::string& plot_name) {
  std::ostringstream md;
  md << "# parallax9 tradeoff\n\n`" << command_line << "`\n\n"
     << "Error is over reflective pixels against the ray-traced reference (linear RGB, PSNR with peak 1); frame time is one "
        "`Renderer::Render` on llvmpipe (draw and readback), median of the timed frames with min and max; slots are the DX9 "
        "validator's estimate for LightmappedGeneric's pixel shader with that mode. The reference is shaded from "
     << report.reference_size << "-texel cubemaps at every size. Blend is the most samples blended per pixel (1: one per draw); "
        "seam PSNR is over the pixels within "
     << kSeamBandHalfWidth
     << " px of where the K = 1 sample changes, seam jump the reflection's change across that boundary over the reference's "
        "(1: as smooth as the reference; - : no such boundary in the view).\n\n";
  std::string key;
  for (const TradeoffResult& r : report.results) {
    const std::string k = r.scene + "/" + r.view;
    if (k != key) {
      key = k;
      md << "\n## " << r.scene << " — " << r.view << "\n\n"
         << "| cubemap | mode | blend | median ms | min–max ms | RMSE | PSNR dB | max error | seam PSNR dB | seam jump | slots | profile |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    md << "| " << r.cubemap_size << " | " << ParallaxModeName(r.mode) << " | " << r.blend << " | " << Fixed(r.frame_ms.median, 2) << " | "
       << Fixed(r.frame_ms.min, 2) << "–" << Fixed(r.frame_ms.max, 2) << " | " << Fixed(r.error.rmse, 4) << " | " << Fixed(r.error.psnr_db, 2)
       << " | " << Fixed(r.error.max_error, 3) << " | " << (r.seam ? Fixed(r.seam->psnr_db, 2) : "-") << " | "
       << (r.seam && r.seam->jump ? Fixed(*r.seam->jump, 2) : "-") << " | " << r.cost.slots << " | "
       << (r.cost.profile.empty() ? "—" : r.cost.profile) << " |\n";
  }
  OracleGapsMarkdown(report, md);
  if (report.prop_path) {
    const PropPath& p = *report.prop_path;
    md << "\n## Prop path\n\n`" << p.prop << "` from (" << Fixed(p.from.x, 1) << ", " << Fixed(p.from.y, 1) << ", " << Fixed(p.from.z, 1)
       << ") to (" << Fixed(p.to.x, 1) << ", " << Fixed(p.to.y, 1) << ", " << Fixed(p.to.z, 1) << ") in " << p.steps
       << " positions, the camera moving with it; a step is the RMSE of the prop's reflection between consecutive frames over the pixels "
          "that are the prop's in both.\n\n"
       << "| scene | view | cubemap | blend | max step | at step | mean step |\n|---|---|---|---|---|---|---|\n";
    for (const PropPathResult& r : report.prop_path_results)
      md << "| " << r.scene << " | " << r.view << " | " << r.cubemap_size << " | " << r.blend << " | "
         << (r.max_step ? Fixed(*r.max_step, 4) + " | " + std::to_string(r.max_at) + " | " + Fixed(*r.mean_step, 4) : "- | - | -") << " |\n";
  }
  if (!report.captures.empty()) {
    md << "\n## Rebuilt against baked captures\n\nEach sample's cube as parallax9 rebuilds it, at the baked one's size, against the VTF "
          "the engine baked into the pakfile (HDR where the map has it): how closely the emulated pipeline reproduces the engine's own "
          "capture. Without the game's content, missing textures draw as the error texture and lower it (docs/accuracy.md).\n\n"
       << "| sample | size | baked | PSNR dB | RMSE | worst face PSNR dB |\n|---|---|---|---|---|---|\n";
    for (const CaptureComparison& c : report.captures) {
      if (!c.problem.empty()) {
        md << "| " << c.sample << " | " << c.size << " | " << c.baked << " | - | - | " << c.problem << " |\n";
        continue;
      }
      double worst = 1e30;
      for (const ReflectionError& f : c.faces) worst = std::min(worst, f.psnr_db);
      md << "| " << c.sample << " | " << c.size << " | " << c.baked << " | " << Fixed(c.overall.psnr_db, 2) << " | " << Fixed(c.overall.rmse, 4)
         << " | " << Fixed(worst, 2) << " |\n";
    }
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
        << ParallaxModeName(r.mode) << " " << r.cubemap_size << " blend " << r.blend << "</title></circle>\n";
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
  layout.columns = 2 + static_cast<int>(modes.size());
  layout.title = "parallax9 tradeoff: the reflection term of each correction mode against the ray-traced reference (shaded from " +
                 std::to_string(report.reference_size) + "-texel cubemaps at every size)";
  layout.column_headers.push_back("reference (ray traced)");
  layout.column_headers.push_back("oracle (exact hits, this cube)");
  for (ParallaxMode m : modes) layout.column_headers.emplace_back(ParallaxModeName(m));
  for (const TradeoffView& v : report.views) {
    const std::string where = v.scene + "\n" + v.view + "\ncubemap " + std::to_string(v.cubemap_size) +
                              (report.sheet_blend != 1 ? "\nblend " + std::to_string(report.sheet_blend) : std::string());
    layout.row_headers.push_back(where + "\n\nreflection");
    layout.row_headers.push_back(where + "\n\nerror");
    std::vector<SheetPanel> top{{v.reference, {"ray-traced reference"}}}, bottom{{v.mask, {"reflective pixels (white)"}}};
    if (v.oracle.width > 0) {
      const ReflectionError e = CompareReflection(v.oracle, v.reference, v.mask);
      top.push_back({v.oracle, {"PSNR " + Fixed(e.psnr_db, 2) + " dB", "the capture floor"}});
      bottom.push_back({ErrorHeatMap(v.oracle, v.reference, v.mask), {"RMSE " + Fixed(e.rmse, 4), "max error " + Fixed(e.max_error, 3)}});
    } else {
      top.push_back({Image(), {"oracle: not measured"}});
      bottom.push_back({Image(), {"oracle: no error to show"}});
    }
    for (ParallaxMode m : modes) {
      const std::string name(ParallaxModeName(m));
      const auto it = std::find_if(v.reflections.begin(), v.reflections.end(), [&](const auto& r) { return r.first == m; });
      const TradeoffResult* r = FindResult(report, v.scene, v.view, m, v.cubemap_size, report.sheet_blend);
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
