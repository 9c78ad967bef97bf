// CheckExpectedShape: the claims of issue 7's "expected shape" and issue 16's blending claims,
// evaluated on a tradeoff report, so every `parallax9 tradeoff` run says whether they held on this
// machine (the tests check the accuracy claims; frame time is measured here only, never asserted
// by a test).
#include <algorithm>
#include <set>

#include "reference/tradeoff.h"
#include "textformat.h"

namespace p9 {
namespace {

std::string Db(double v) { return Fixed(v, 2) + " dB"; }
std::string Ratio(double v) { return Fixed(v, 2) + "x"; }

struct View {
  std::string scene, view;
  bool operator<(const View& o) const { return scene != o.scene ? scene < o.scene : view < o.view; }
};

std::set<View> Views(const TradeoffReport& report) {
  std::set<View> views;
  for (const TradeoffResult& r : report.results) views.insert({r.scene, r.view});
  return views;
}

// Issue 7's claims compare modes and sizes at one K: the smallest of the run (1 unless --blend
// leaves it out).
int BaseBlend(const TradeoffReport& report) {
  int blend = 1 << 30;
  for (const TradeoffResult& r : report.results) blend = std::min(blend, r.blend);
  return report.results.empty() ? 1 : blend;
}

int LargestBlend(const TradeoffReport& report) {
  int blend = 0;
  for (const TradeoffResult& r : report.results) blend = std::max(blend, r.blend);
  return blend;
}

int LargestSize(const TradeoffReport& report, const View& v) {
  int size = 0;
  for (const TradeoffResult& r : report.results)
    if (r.scene == v.scene && r.view == v.view) size = std::max(size, r.cubemap_size);
  return size;
}

// "better beats worse by at least margin dB" on every view of `scene` in the report.
void Beats(const TradeoffReport& report, const std::string& scene, ParallaxMode better, ParallaxMode worse, double margin,
           std::vector<ShapeCheck>& out) {
  ShapeCheck check;
  check.claim = std::string(ParallaxModeName(better)) + " beats " + std::string(ParallaxModeName(worse)) +
                (margin > 0 ? " by >= " + Db(margin) : "") + " in " + scene;
  for (const View& v : Views(report)) {
    if (v.scene != scene) continue;
    const int size = LargestSize(report, v);
    const TradeoffResult* b = FindResult(report, v.scene, v.view, better, size, BaseBlend(report));
    const TradeoffResult* w = FindResult(report, v.scene, v.view, worse, size, BaseBlend(report));
    if (b == nullptr || w == nullptr) continue;
    const double gain = b->error.psnr_db - w->error.psnr_db;
    check.measured += (check.measured.empty() ? "" : "; ") + v.view + " at " + std::to_string(size) + ": " + Db(b->error.psnr_db) + " vs " +
                      Db(w->error.psnr_db);
    check.holds = check.holds.value_or(true) && gain > margin;
  }
  if (!check.holds) check.measured = "not in this run";
  out.push_back(std::move(check));
}

// The best mode at the largest size has less error at that size than at the smallest.
ShapeCheck ErrorFallsWithSize(const TradeoffReport& report) {
  ShapeCheck check;
  check.claim = "error falls as the cubemap grows (each view's best mode, smallest vs largest size)";
  for (const View& v : Views(report)) {
    int smallest = 1 << 30;
    const int largest = LargestSize(report, v);
    const TradeoffResult* best = nullptr;
    for (const TradeoffResult& r : report.results) {
      if (r.scene != v.scene || r.view != v.view || r.blend != BaseBlend(report)) continue;
      smallest = std::min(smallest, r.cubemap_size);
      if (r.cubemap_size == largest && (best == nullptr || r.error.psnr_db > best->error.psnr_db)) best = &r;
    }
    if (best == nullptr || smallest == largest) continue;
    const TradeoffResult* small = FindResult(report, v.scene, v.view, best->mode, smallest, BaseBlend(report));
    if (small == nullptr) continue;
    check.measured += (check.measured.empty() ? "" : "; ") + v.scene + " " + std::string(ParallaxModeName(best->mode)) + ": " +
                      Db(small->error.psnr_db) + " at " + std::to_string(smallest) + ", " + Db(best->error.psnr_db) + " at " +
                      std::to_string(largest);
    check.holds = check.holds.value_or(true) && best->error.psnr_db > small->error.psnr_db;
  }
  if (!check.holds) check.measured = "needs two or more cubemap sizes";
  return check;
}

// OBB's median frame time over none's, per view at the largest size (with the slot ratio).
ShapeCheck ObbCost(const TradeoffReport& report) {
  ShapeCheck check;
  check.claim = "obb costs <= 1.3x none (median frame time)";
  for (const View& v : Views(report)) {
    const int size = LargestSize(report, v);
    const TradeoffResult* obb = FindResult(report, v.scene, v.view, ParallaxMode::kObb, size, BaseBlend(report));
    const TradeoffResult* none = FindResult(report, v.scene, v.view, ParallaxMode::kNone, size, BaseBlend(report));
    if (obb == nullptr || none == nullptr || none->frame_ms.median <= 0) continue;
    const double ratio = obb->frame_ms.median / none->frame_ms.median;
    check.measured += (check.measured.empty() ? "" : "; ") + v.scene + " " + Ratio(ratio);
    check.holds = check.holds.value_or(true) && ratio <= 1.3;
  }
  const ShaderCost obb = ModeShaderCost(ParallaxMode::kObb), none = ModeShaderCost(ParallaxMode::kNone);
  const std::string slots = none.slots > 0 ? "slots " + std::to_string(obb.slots) + " / " + std::to_string(none.slots) + " = " +
                                                 Ratio(static_cast<double>(obb.slots) / none.slots)
                                           : "no slot estimate";
  check.measured = check.holds ? check.measured + " (" + slots + ")" : "not timed in this run (" + slots + ")";
  return check;
}

bool Blended(const TradeoffReport& report) { return BaseBlend(report) == 1 && LargestBlend(report) > 1; }

// seam_psnr_db at the run's largest K >= at K = 1, per scene/view/size/mode with a seam.
ShapeCheck BlendingRaisesSeamPsnr(const TradeoffReport& report) {
  ShapeCheck check;
  const int k = LargestBlend(report);
  check.claim = "blending raises seam_psnr_db (largest K vs K = 1)";
  if (!Blended(report)) {
    check.measured = "needs K = 1 and some K > 1 (--blend)";
    return check;
  }
  for (const TradeoffResult& one : report.results) {
    if (one.blend != 1 || !one.seam) continue;
    const TradeoffResult* most = FindResult(report, one.scene, one.view, one.mode, one.cubemap_size, k);
    if (most == nullptr || !most->seam) continue;
    check.measured += (check.measured.empty() ? "" : "; ") + one.scene + " " + one.view + " " + std::to_string(one.cubemap_size) + " " +
                      std::string(ParallaxModeName(one.mode)) + ": " + Db(one.seam->psnr_db) + " at 1, " + Db(most->seam->psnr_db) + " at " +
                      std::to_string(k);
    check.holds = check.holds.value_or(true) && most->seam->psnr_db >= one.seam->psnr_db;
  }
  if (!check.holds) check.measured = "no view has a K = 1 sample boundary";
  return check;
}

// Every K = 1 row's reflection, rendered again at K = 1 after the blended rows, bit for bit.
ShapeCheck SingleSampleUnchanged(const TradeoffReport& report) {
  ShapeCheck check;
  check.claim = "at K = 1 the images match the current output (bit for bit after a blended row)";
  if (!Blended(report)) {
    check.measured = "needs K = 1 and some K > 1 (--blend)";
    return check;
  }
  int same = 0, rows = 0;
  std::string differ;
  for (const TradeoffResult& r : report.results) {
    if (!r.rerender_identical) continue;
    ++rows;
    if (*r.rerender_identical) ++same;
    else differ += (differ.empty() ? "; differ: " : ", ") + r.scene + " " + r.view + " " + std::to_string(r.cubemap_size) + " " +
                   std::string(ParallaxModeName(r.mode));
    check.holds = check.holds.value_or(true) && *r.rerender_identical;
  }
  check.measured = check.holds ? std::to_string(same) + " of " + std::to_string(rows) + " K = 1 rows identical" + differ : "not in this run";
  return check;
}

}  // namespace

namespace {

// Issue 27's: at each view's largest size and the run's smallest K, the scene's exact mode (the
// one its compile chose) is within 1 dB of the oracle.
ShapeCheck ExactModeNearOracle(const TradeoffReport& report) {
  ShapeCheck check;
  check.claim = "the exact mode is within 1 dB of the oracle";
  bool all = true, any = false;
  for (const View& v : Views(report)) {
    const auto mode = report.exact_modes.find(v.scene);
    if (mode == report.exact_modes.end()) continue;
    const TradeoffResult* r = FindResult(report, v.scene, v.view, mode->second, LargestSize(report, v), BaseBlend(report));
    if (r == nullptr || !r->oracle_gap_db) continue;
    any = true;
    all = all && *r->oracle_gap_db <= 1.0;
    if (!check.measured.empty()) check.measured += "; ";
    check.measured += v.scene + " " + v.view + " " + std::string(ParallaxModeName(mode->second)) + " " + std::to_string(r->cubemap_size) +
                      ": gap " + Db(*r->oracle_gap_db);
  }
  if (any) check.holds = all;
  return check;
}

}  // namespace

std::vector<ShapeCheck> CheckExpectedShape(const TradeoffReport& report) {
  std::vector<ShapeCheck> checks;
  Beats(report, "box_room", ParallaxMode::kObb, ParallaxMode::kNone, 3.0, checks);
  Beats(report, "rotated_room", ParallaxMode::kObb, ParallaxMode::kNone, 3.0, checks);
  Beats(report, "hex_room", ParallaxMode::kConvex, ParallaxMode::kObb, 0.0, checks);
  Beats(report, "l_room", ParallaxMode::kConcave, ParallaxMode::kConvex, 0.0, checks);
  checks.push_back(ErrorFallsWithSize(report));
  checks.push_back(ObbCost(report));
  checks.push_back(BlendingRaisesSeamPsnr(report));
  checks.push_back(SingleSampleUnchanged(report));
  checks.push_back(ExactModeNearOracle(report));
  return checks;
}

}  // namespace p9
