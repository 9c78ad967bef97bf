// `parallax9 tradeoff`: every applicable correction mode at every cubemap size on each view, timed
// on llvmpipe, compared with the ray-traced reference, and costed by the DX9 validator (issue 7).
// A static library (it links shadercompile) used by the tool and the tests.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include <nlohmann/json.hpp>

#include "bitmap/contactsheet.h"
#include "reference/capture.h"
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

// Seams (issue 16): the pixels where the sample choice changes. A boundary pair is two 4-neighbour
// pixels, both reflective, whose sample origins (RenderOutput::kSampleOrigin) are more than half a
// unit apart in any of the origin images given: tradeoff gives the draw's sample at K = 1 and the
// strongest slot at K = 4 (where a blend crosses over from one sample to the next), so a floor
// that K = 1 draws with one sample still has its seam where the rooms meet. The pair's pixels are
// boundary pixels. The band is every reflective pixel within kSeamBandHalfWidth pixels of a
// boundary: the boundary pixels dilated by a square of half-width kSeamBandHalfWidth - 1, so a
// straight boundary gets kSeamBandHalfWidth pixels on each side.
inline constexpr int kSeamBandHalfWidth = 3;
// The K whose strongest slot marks where blending crosses over (Scene::SetBlend's largest).
inline constexpr int kSeamBlend = 4;

struct SeamBand {
  int width = 0, height = 0;
  std::vector<std::pair<int, int>> pairs;  // pixel indices (y * width + x) of each boundary pair
  Image mask;                              // 1 in the band (all channels), 0 elsewhere
  int pixels = 0;                          // band pixels
};
// `origins`: kSampleOrigin renders of one view (alpha 1 where a surface reflects); `mask`: the
// reference's reflective pixels. No pairs when the view has no boundary.
SeamBand FindSeamBand(const std::vector<Image>& origins, const Image& mask, int half_width = kSeamBandHalfWidth);

struct SeamError {
  double psnr_db = 0;          // CompareReflection over the band
  std::optional<double> jump;  // raster's mean |change| across the pairs / the reference's (nullopt: the reference has none)
  int pixels = 0, pairs = 0;
};
// nullopt when the band has no boundary. The change across a pair is the mean over RGB of
// |a(p) - a(q)|, averaged over the pairs.
[[nodiscard]] std::optional<SeamError> MeasureSeams(const Image& raster, const Image& reference, const SeamBand& band);

// `--prop-path NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS`: the prop moved along the line in `steps` positions
// (both ends included), the camera moved with it.
struct PropPath {
  std::string prop;
  glm::vec3 from{0.0f}, to{0.0f};
  int steps = 0;  // >= 2
};
// nullopt and `error` naming the bad part, quoting the value.
[[nodiscard]] std::optional<PropPath> ParsePropPath(std::string_view text, std::string& error);
// Props' pixels are those whose world position lies in the prop's bounds shrunk by this much (so
// the floor under the prop does not count).
inline constexpr float kPropBoundsShrink = 0.5f;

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
  // Most samples blended per pixel (Scene::SetBlend): every mode is measured at each K, in order.
  std::vector<int> blends = {1};
  std::optional<PropPath> prop_path;  // measured on each view at the largest size, at K = 1 and each K > 1 of `blends`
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
  int blend = 1;  // Scene::SetBlend
  FrameTimes frame_ms;
  ReflectionError error;
  std::optional<SeamError> seam;  // nullopt: the view has no K = 1 sample boundary
  // K = 1 rows followed by a blended row: whether the colour frame and the reflection rendered
  // again at K = 1 after the blended rows are bit for bit the row's own (nullopt: no blended row
  // followed).
  std::optional<bool> rerender_identical;
  ShaderCost cost;
  std::vector<std::string> notes;  // samples that kept their own mode
  // The oracle (reference/oracle.h) at this K: the exact hits looked up in this size's cubes, the
  // best any correction can do with them (the capture floor), against the reference; the gap is
  // oracle - psnr_db. The floor splits into resolution (the oracle at the reference size minus at
  // this size) and visibility (the oracle at the reference size: what no sample origin sees).
  std::optional<double> oracle_psnr_db, oracle_gap_db, oracle_reference_size_psnr_db, resolution_loss_db;
};

// The prop path at one K: the RMSE between the prop's reflection in consecutive frames, over the
// pixels that are the prop's in both.
struct PropPathResult {
  std::string scene, view;
  int cubemap_size = 0;
  int blend = 1;
  int steps = 0;
  std::vector<std::optional<double>> step_rmse;  // steps - 1 entries; nullopt: no pixel the prop's in both frames
  std::vector<int> prop_pixels;                  // per frame
  std::optional<double> max_step, mean_step;     // over the defined steps; nullopt: the prop never in view in two frames running
  int max_at = 0;                                // max_step's step: frames max_at - 1 -> max_at (0-based)
};

// The images of one view at one size, for the contact sheet.
struct TradeoffView {
  std::string scene, view;
  int cubemap_size = 0;
  Image reference, mask;
  std::vector<std::pair<ParallaxMode, Image>> reflections;  // per measured mode
  Image oracle;  // at the sheet's K (empty: not measured)
};

struct TradeoffReport {
  int reference_size = 0;
  std::vector<TradeoffResult> results;
  std::vector<TradeoffView> views;  // every scene/view at the largest size, at `sheet_blend`
  int sheet_blend = 1;              // the K the views' reflections were rendered at (the first of blends)
  std::optional<PropPath> prop_path;
  std::vector<PropPathResult> prop_path_results;
  std::vector<std::string> skipped;  // "l_room: convex not applicable (...)"
  // BSP inputs: each sample's rebuilt cube against the engine's baked one (reference/capture.h).
  std::vector<CaptureComparison> captures;
  // Per scene, the mode most of its samples' compile chose (their exact mode), for issue 27's claim.
  std::map<std::string, ParallaxMode> exact_modes;
};

// The bundled scenes (scenes/*.vmf of the source tree, sorted) and their game directory.
std::vector<std::filesystem::path> BundledScenes();
std::filesystem::path BundledGame();

// Runs everything; problems (a map that does not open, a missing camera) are reported to
// `diagnostics` and that map or view is left out.
TradeoffReport RunTradeoff(const TradeoffOptions& options, Diagnostics& diagnostics);

// The result for (scene, view, mode, size, blend), or nullptr.
const TradeoffResult* FindResult(const TradeoffReport& report, const std::string& scene, const std::string& view, ParallaxMode mode,
                                 int cubemap_size, int blend = 1);

// One of the expected-shape claims, checked on a report's own figures. Issue 7's, at each view's
// largest cubemap size and the run's smallest K: OBB beats none by >= 3 dB in the box rooms, convex
// beats OBB in the hexagonal room, concave beats convex in the L room, the best mode's error falls
// as the cubemap grows, and OBB's median frame time is <= 1.3x none's. Issue 16's, only when the
// run has K = 1 and some K > 1: blending raises seam_psnr_db (largest K >= K = 1 for every
// scene/view/size/mode with a seam), and K = 1 renders the same image after a blended row.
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
