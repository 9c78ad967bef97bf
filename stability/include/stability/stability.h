// Numerical stability of the parallax-correction shader functions: the GLSL of
// stdshaders/shaders/common/parallax_correct.inc run on the device (OSMesa) over grids of extreme
// inputs, compared per input with the double-precision reference of mathlib/parallax.h.
// Cases, metrics and measured figures: docs/accuracy.md, "Numerical stability".
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace p9::stability {

struct CaseResult {
  std::string name;
  std::string description;
  std::string function;   // the GLSL function run on the device
  std::string reference;  // "stored": the reference reads the values the device reads; "exact": the unrounded geometry
  bool contrast = false;  // a deliberately wrong variant (not shipped), kept to show what the shipped choice avoids
  std::string contrast_of;  // contrast cases: the shipped case it is compared with
  std::int64_t inputs = 0;
  std::int64_t nan_or_inf = 0;            // device outputs with a NaN or Inf component (direction or fade)
  std::int64_t reference_nan_or_inf = 0;  // the same for the reference
  std::int64_t compared = 0;              // inputs whose angle is measured (|reflection| in [1e-6, 1e18], not faded out)
  std::int64_t faded_out = 0;             // inputs with fade 0 on both sides (black whatever the direction): fade compared, angle not
  double max_angle_error_rad = 0.0;       // angle between device and reference directions
  double p99_angle_error_rad = 0.0;
  double p999_angle_error_rad = 0.0;  // the 99.9th percentile
  // Largest |device_i - float(reference_i)| over the three components, in ulps of the largest
  // reference component |float(reference)|_inf (a per-component ulp would count the rounding of a
  // component that is ~0 as millions of ulps).
  double max_ulp = 0.0;
  double max_fade_error = 0.0;
  // The input with the largest angle, to reproduce it: position, reflection, sample origin (as
  // the device read them), and both answers (direction xyz, fade w).
  std::array<double, 3> worst_position{}, worst_reflection{}, worst_origin{};
  std::array<double, 4> worst_device{}, worst_reference{};
  // The documented bounds (docs/accuracy.md), asserted by tests/stability for shipped cases. For
  // contrast cases: p99_angle_bound is the floor their p99 must exceed (0: shown for comparison only).
  // Regression bounds: about twice the full grid's figure on llvmpipe, rounded up to 1-2-5.
  // max_angle_bound >= pi: the max is not asserted (its grid holds inputs where the true answer
  // jumps; p99.9 is asserted instead).
  double max_angle_bound = 0.0;
  double p99_angle_bound = 0.0;
  double p999_angle_bound = 0.0;
  // The spec bound: derived from float precision over the case's coordinate range (SpecBound,
  // docs/accuracy.md "Spec bounds"), on the statistic it holds for ("max" or "p99.9"), with its
  // geometry: R = spec_range, D = spec_distance.
  std::string spec_statistic;
  double spec_angle_bound = 0.0;
  double spec_range = 0.0, spec_distance = 0.0;
  // The measured value of spec_statistic.
  double SpecStatistic() const { return spec_statistic == "p99.9" ? p999_angle_error_rad : max_angle_error_rad; }
  bool MaxAsserted() const { return max_angle_bound < 3.141592653589793; }
};

struct Report {
  std::vector<CaseResult> cases;
  std::int64_t total_inputs = 0;
  std::int64_t total_nan_or_inf = 0;  // over shipped and contrast cases
  double seconds = 0.0;
  int inputs_per_case = 0;
};

struct Options {
  // Inputs per case (one draw of 1024 x inputs/1024 pixels). The default gives > 10^6 in total.
  int inputs_per_case = 16384;
  // Only cases whose name contains this (empty: all).
  std::string filter;
  // Called with one line per case as it finishes (and at start).
  std::function<void(std::string_view)> progress;
};

// Runs every case on a new OSMesa device. Throws std::runtime_error when the device cannot be
// created, a shader does not compile or the device reports an error.
Report RunStability(const Options& options = {});

// The names of all cases, in run order.
std::vector<std::string> CaseNames();

// report.json: {"total_inputs", "total_nan_or_inf", "inputs_per_case", "seconds", "cases": [{"name",
// "inputs", "nan_or_inf", "max_angle_error_rad", "p99_angle_error_rad", "max_ulp", ...}]}.
std::string ReportJson(const Report& report);
// report.md: the table per case and a short interpretation.
std::string ReportMarkdown(const Report& report, std::string_view command_line);

}  // namespace p9::stability
