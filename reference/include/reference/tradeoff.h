// `parallax9 tradeoff`: every applicable correction mode at every cubemap size on each view, timed
// on llvmpipe, compared with the ray-traced reference, and costed by the DX9 validator (issue 7).
// A static library (it links shadercompile) used by the tool and the tests.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bitmap/contactsheet.h"
#include "reference/reference.h"
#include "tier1/diagnostic.h"

namespace p9 {

// The validator's view of LightmappedGeneric's pixel shader for one mode with ENVMAP=1: the ps_2_b
// source for none..obb, the ps_3_0 source for convex and concave; `profile` is the smallest of
// ps_2_0, ps_2_b, ps_3_0 the combo passes (the source's own profile and up).
struct ShaderCost {
  int slots = 0;        // SlotEstimate::total() under `profile`
  int arithmetic = 0, texture = 0;
  std::string profile;  // "ps_2_b", ... ; empty when no profile fits
  std::string source;   // file name validated
  std::string error;    // why there is no estimate
};
[[nodiscard]] ShaderCost ModeShaderCost(ParallaxMode mode);  // cached per mode; thread-compatible

struct TradeoffOptions {
  std::vector<std::filesystem::path> inputs;      // MAP.vmf, MAP.bsp or compile output folders
  std::vector<std::filesystem::path> games;
  std::vector<std::string> views = {"view_main"};  // camera entity targetnames
  std::vector<int> cubemap_sizes = {16, 32, 64, 128};
  // The reference is shaded from the samples' cubemaps built at this size (0: the largest of
  // cubemap_sizes), the same for every size measured, so that cube resolution counts as error.
  // (Shaded from each size's own cubemap, the resolution would cancel.)
  int reference_size = 0;
  std::vector<ParallaxMode> modes = {ParallaxMode::kNone, ParallaxMode::kSphere, ParallaxMode::kAabb,
                                     ParallaxMode::kObb,  ParallaxMode::kConvex, ParallaxMode::kConcave};
  int width = 320, height = 240;
  int warmup_frames = 2, frames = 10;  // frames >= 1; the median of `frames` timed renders
  bool time_frames = true;             // false: no timing (tests never assert time)
  std::filesystem::path cache;         // each map and size compiles into cache/<map>_<size>
  std::function<void(const std::string&)> progress;
};

struct FrameTimes {
  double min = 0, median = 0, max = 0;  // milliseconds per Renderer::Render (draw + readback)
};

struct TradeoffResult {
  std::string scene, view;  // a BSP's scenes are "<map> (rebuilt)" and "<map> (baked)"
  // Whose cubemaps: "compiled" (a VMF: parallax9's compile and buildcubemaps), "rebuilt" (a BSP
  // drawn with parallax9's buildcubemaps) or "baked" (a BSP's own pakfile cubemaps, at their size).
  std::string cubemaps = "compiled";
  ParallaxMode mode = ParallaxMode::kNone;
  int cubemap_size = 0;
  FrameTimes frame_ms;
  ReflectionError error;
  ShaderCost cost;
  std::vector<std::string> notes;  // samples that kept their own mode
};

// The images of one view at one size, for the contact sheet.
struct TradeoffView {
  std::string scene, view;
  int cubemap_size = 0;
  Image reference, mask;
  std::vector<std::pair<ParallaxMode, Image>> reflections;  // per measured mode
};

struct TradeoffReport {
  int reference_size = 0;
  std::vector<TradeoffResult> results;
  std::vector<TradeoffView> views;  // every scene/view at the largest size
  std::vector<std::string> skipped;  // "l_room: convex not applicable (...)"
};

// The bundled scenes (scenes/*.vmf of the source tree, sorted) and their game directory.
std::vector<std::filesystem::path> BundledScenes();
std::filesystem::path BundledGame();

// Runs everything; problems (a map that does not open, a missing camera) are reported to
// `diagnostics` and that map or view is left out.
TradeoffReport RunTradeoff(const TradeoffOptions& options, Diagnostics& diagnostics);

// The result for (scene, view, mode, size), or nullptr.
const TradeoffResult* FindResult(const TradeoffReport& report, const std::string& scene, const std::string& view, ParallaxMode mode,
                                 int cubemap_size);

// One of issue 7's expected-shape claims, checked on a report's own figures (at each view's largest
// cubemap size): OBB beats none by >= 3 dB in the box rooms, convex beats OBB in the hexagonal
// room, concave beats convex in the L room, the best mode's error falls as the cubemap grows, and
// OBB's median frame time is <= 1.3x none's.
struct ShapeCheck {
  std::string claim;
  std::string measured;       // the figures behind the verdict
  std::optional<bool> holds;  // nullopt: this run cannot tell (scene, mode, size or timing missing)
};
std::vector<ShapeCheck> CheckExpectedShape(const TradeoffReport& report);

nlohmann::json TradeoffJson(const TradeoffReport& report);
std::string TradeoffMarkdown(const TradeoffReport& report, const std::string& command_line, const std::string& sheet_name,
                             const std::string& plot_name);
// Error (RMSE) against cost (median frame time, or slots when untimed), one colour per mode.
std::string TradeoffSvg(const TradeoffReport& report);
// The labelled contact sheet (bitmap's RenderContactSheet draws it): per view a row of the
// reference and each mode's reflection (PSNR and median frame time under each), and below it the
// reflective mask and each mode's error heat map (RMSE and max error); a column per mode measured
// in any view (a mode a view could not use is a "not applicable" cell saying why), row headers with
// scene, view and cubemap size, and a key with the heat map's colour scale.
ContactSheetLayout TradeoffSheetLayout(const TradeoffReport& report);

}  // namespace p9
