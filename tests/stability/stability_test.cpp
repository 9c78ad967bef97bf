// The shipped parallax-correction functions over every stability case on the command's full grids
// (16384 inputs per case: the p99.9 needs them; about 2 s): zero NaN/Inf, every shipped case within
// its regression bounds and its spec bound (docs/accuracy.md), every contrast case worse than its
// shipped counterpart.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "stability/stability.h"

namespace p9::stability {
namespace {

TEST(Stability, ShippedFunctionsStayWithinTheirBoundsAndContrastCasesAreWorse) {
  Options options;
  options.inputs_per_case = 16384;
  options.progress = [](std::string_view line) { std::cout << line << "\n"; };
  const Report report = RunStability(options);
  ASSERT_EQ(report.cases.size(), CaseNames().size());
  std::map<std::string, const CaseResult*> by_name;
  for (const CaseResult& c : report.cases) by_name[c.name] = &c;
  int shipped = 0, contrast = 0, must_be_worse = 0;
  for (const CaseResult& c : report.cases) {
    EXPECT_EQ(c.inputs, 16384) << c.name;
    EXPECT_GT(c.compared + c.faded_out, c.inputs / 2) << c.name;
    EXPECT_EQ(c.reference_nan_or_inf, 0) << c.name;
    if (!c.contrast) {
      ++shipped;
      EXPECT_EQ(c.nan_or_inf, 0) << c.name;
      // Regression bounds (the max only where it is not dominated by inputs where the answer jumps).
      if (c.MaxAsserted()) {
        EXPECT_LE(c.max_angle_error_rad, c.max_angle_bound) << c.name;
      }
      EXPECT_LE(c.p99_angle_error_rad, c.p99_angle_bound) << c.name;
      EXPECT_LE(c.p999_angle_error_rad, c.p999_angle_bound) << c.name;
      // The spec bound, derived from float precision, on its statistic.
      ASSERT_TRUE(c.spec_statistic == "max" || c.spec_statistic == "p99.9") << c.name;
      EXPECT_LE(c.SpecStatistic(), c.spec_angle_bound) << c.name << " (" << c.spec_statistic << ")";
      EXPECT_GT(c.spec_range, 0.0) << c.name;
      if (c.function != "p9ParallaxNone") {
        EXPECT_GT(c.spec_angle_bound, 0.0) << c.name;
      }
      continue;
    }
    ++contrast;
    if (c.p99_angle_bound <= 0.0) continue;  // shown for comparison only (e.g. absolute distances in RGBA32F)
    ++must_be_worse;
    // Worse than its documented floor and than the shipped function on the same kind of inputs.
    EXPECT_GT(c.p99_angle_error_rad, c.p99_angle_bound) << c.name;
    ASSERT_TRUE(by_name.count(c.contrast_of)) << c.name << ": " << c.contrast_of;
    const CaseResult& good = *by_name[c.contrast_of];
    EXPECT_FALSE(good.contrast);
    EXPECT_GT(c.p99_angle_error_rad, 5.0 * good.p99_angle_error_rad) << c.name << " vs " << good.name;
    EXPECT_GT(c.max_angle_error_rad, good.max_angle_error_rad) << c.name << " vs " << good.name;
  }
  EXPECT_GE(shipped, 50);
  EXPECT_GE(contrast, 8);
  EXPECT_EQ(must_be_worse, 4);
}

TEST(Stability, ReportsHaveTheIssuesFields) {
  Options options;
  options.inputs_per_case = 1500;  // not a multiple of the 1024-pixel draw width
  options.filter = "aabb_faces";
  const Report report = RunStability(options);
  ASSERT_EQ(report.cases.size(), 1u);
  const auto json = nlohmann::json::parse(ReportJson(report));
  EXPECT_EQ(json["total_inputs"], 1500);
  EXPECT_EQ(json["total_nan_or_inf"], 0);
  ASSERT_EQ(json["cases"].size(), 1u);
  for (const char* key : {"name", "inputs", "nan_or_inf", "max_angle_error_rad", "p99_angle_error_rad", "p999_angle_error_rad",
                          "max_ulp", "worst", "bound_max_angle_rad", "bound_p99_angle_rad", "bound_p999_angle_rad", "spec"})
    EXPECT_TRUE(json["cases"][0].contains(key)) << key;
  for (const char* key : {"statistic", "measured_rad", "bound_rad", "range", "distance"})
    EXPECT_TRUE(json["cases"][0]["spec"].contains(key)) << key;
  EXPECT_EQ(json["cases"][0]["name"], "aabb_faces_edges_corners");
  const std::string md = ReportMarkdown(report, "parallax9 stability --out x");
  EXPECT_NE(md.find("| `aabb_faces_edges_corners` |"), std::string::npos);
}

}  // namespace
}  // namespace p9::stability
