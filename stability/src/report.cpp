// report.json and report.md of a stability run.
#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "stability/stability.h"

namespace p9::stability {
namespace {

std::string Sci(double x) {
  if (x == 0.0) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2e", x);
  return buffer;
}

}  // namespace

std::string ReportJson(const Report& report) {
  nlohmann::ordered_json j;
  j["total_inputs"] = report.total_inputs;
  j["total_nan_or_inf"] = report.total_nan_or_inf;
  j["inputs_per_case"] = report.inputs_per_case;
  j["seconds"] = report.seconds;
  j["cases"] = nlohmann::ordered_json::array();
  for (const CaseResult& c : report.cases) {
    nlohmann::ordered_json e;
    e["name"] = c.name;
    e["inputs"] = c.inputs;
    e["nan_or_inf"] = c.nan_or_inf;
    e["max_angle_error_rad"] = c.max_angle_error_rad;
    e["p99_angle_error_rad"] = c.p99_angle_error_rad;
    e["p999_angle_error_rad"] = c.p999_angle_error_rad;
    e["max_ulp"] = c.max_ulp;
    e["compared"] = c.compared;
    e["faded_out"] = c.faded_out;
    e["reference_nan_or_inf"] = c.reference_nan_or_inf;
    e["max_fade_error"] = c.max_fade_error;
    if (c.compared > 0)
      e["worst"] = {{"position", c.worst_position}, {"reflection", c.worst_reflection}, {"origin", c.worst_origin},
                    {"device", c.worst_device}, {"reference", c.worst_reference}};
    e["function"] = c.function;
    e["reference"] = c.reference;
    e["contrast"] = c.contrast;
    if (c.contrast) e["contrast_of"] = c.contrast_of;
    if (c.contrast) e["expected_p99_angle_above_rad"] = c.p99_angle_bound;
    else {
      // Regression bounds (null: the max is not asserted), and the spec bound on its statistic.
      if (c.MaxAsserted()) e["bound_max_angle_rad"] = c.max_angle_bound;
      else e["bound_max_angle_rad"] = nullptr;
      e["bound_p99_angle_rad"] = c.p99_angle_bound;
      e["bound_p999_angle_rad"] = c.p999_angle_bound;
      e["spec"] = {{"statistic", c.spec_statistic}, {"measured_rad", c.SpecStatistic()}, {"bound_rad", c.spec_angle_bound},
                   {"range", c.spec_range}, {"distance", c.spec_distance}};
    }
    e["description"] = c.description;
    j["cases"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

std::string ReportMarkdown(const Report& report, std::string_view command_line) {
  std::ostringstream md;
  md << "# parallax9 stability report\n\n";
  md << "`" << command_line << "`: " << report.cases.size() << " cases, " << report.total_inputs << " inputs ("
     << report.inputs_per_case << " per case), " << report.total_nan_or_inf << " NaN/Inf on the device, "
     << static_cast<long long>(report.seconds + 0.5) << " s.\n\n";
  md << "Each input is one pixel: the GLSL function of `stdshaders/shaders/common/parallax_correct.inc` runs on OSMesa "
        "(llvmpipe) with inputs read from RGBA32F textures and writes (direction, fade) to an RGBA32F target; the "
        "double-precision reference of `mathlib/parallax.h` runs on the same float inputs. *angle* = the angle between "
        "the two directions; *ulp* = the largest component difference in ulps of the reference's largest component "
        "(float-rounded); reference *stored* = the geometry as the device reads it (the function's own arithmetic), "
        "*exact* = the unrounded geometry (storage precision included). Contrast cases are not shipped code. *Regression "
        "bound*: about twice this machine's full-grid figure (`-`: the max is not asserted, its grid holds inputs where "
        "the true answer jumps). *Spec bound*: derived from float precision over the case's range R (largest |q|) and D "
        "(nearest face from the sample origin), on the statistic named (docs/accuracy.md, \"Spec bounds\").\n\n";
  md << "| case | function | ref | inputs | NaN/Inf | max angle (rad) | p99 angle (rad) | p99.9 angle (rad) | max ulp | max fade error | "
        "regression bound (max / p99 / p99.9) | spec bound (statistic: bound; R / D) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseResult& c : report.cases) {
    md << "| `" << c.name << "` | " << c.function << " | " << c.reference << " | " << c.inputs << " | " << c.nan_or_inf << " | "
       << Sci(c.max_angle_error_rad) << " | " << Sci(c.p99_angle_error_rad) << " | " << Sci(c.p999_angle_error_rad) << " | "
       << Sci(c.max_ulp) << " | " << Sci(c.max_fade_error) << " | ";
    if (c.contrast && c.p99_angle_bound > 0.0) md << "contrast: p99 > " << Sci(c.p99_angle_bound) << " and > 5x `" << c.contrast_of << "` | |";
    else if (c.contrast) md << "comparison with `" << c.contrast_of << "` | |";
    else {
      md << (c.MaxAsserted() ? Sci(c.max_angle_bound) : std::string("-")) << " / " << Sci(c.p99_angle_bound) << " / "
         << Sci(c.p999_angle_bound) << " | " << c.spec_statistic << ": " << Sci(c.spec_angle_bound) << "; " << Sci(c.spec_range)
         << " / " << Sci(c.spec_distance) << " |";
    }
    md << "\n";
  }
  md << "\n## Cases\n\n";
  for (const CaseResult& c : report.cases) md << "* `" << c.name << "`: " << c.description << "\n";
  md << "\n## Reading it\n\n"
        "* Shipped functions never produce NaN or Inf here: every denominator is guarded and the distance along the ray "
        "is at most P9_PARALLAX_FAR.\n"
        "* Relative to the sample origin the error does not grow with distance from the world origin (the `_at_` "
        "cases), except OBB: Mapbase's rows carry the world translation in w, which cancels in float.\n"
        "* Stored as RGBA16F, planes move by ~1e-3 of their distance from the sample: the error grows with the volume's "
        "size, not with where it is. Absolute distances make it grow with the distance from the world origin instead "
        "(half keeps 11 bits of 16000: a plane moves by units).\n"
        "* Texel-edge addressing reads the neighbouring texel for some plane indices: whole planes are wrong.\n"
        "* Details and interpretation: docs/accuracy.md, \"Numerical stability\".\n";
  return md.str();
}

}  // namespace p9::stability
