// Inputs shared by the texturepack tests: a box as six planes or twelve triangles, bit
// comparison of floats, and a per-test output folder.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "texturepack/pack.h"

namespace p9 {
// Test names and failure messages show "rgba32f" rather than the enum's bytes.
inline void PrintTo(GeometryPrecision precision, std::ostream* out) { *out << GeometryPrecisionName(precision); }
}  // namespace p9

namespace p9::test {

// The box [origin + lo, origin + hi] as outward planes (normal, d) in world space.
inline GeometryRowInput BoxPlanes(glm::dvec3 origin, glm::dvec3 lo, glm::dvec3 hi) {
  GeometryRowInput row;
  row.origin = origin;
  row.kind = GeometryKind::kConvexPlanes;
  const glm::dvec3 a = origin + lo, b = origin + hi;
  row.planes = {{1, 0, 0, b.x}, {-1, 0, 0, -a.x}, {0, 1, 0, b.y}, {0, -1, 0, -a.y}, {0, 0, 1, b.z}, {0, 0, -1, -a.z}};
  return row;
}

// The same box as 12 world-space triangles.
inline GeometryRowInput BoxTriangles(glm::dvec3 origin, glm::dvec3 lo, glm::dvec3 hi) {
  GeometryRowInput row;
  row.origin = origin;
  row.kind = GeometryKind::kConcaveTriangles;
  auto corner = [&](int i) { return origin + glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    row.triangles.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
    row.triangles.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
  }
  return row;
}

inline std::uint32_t Bits(float value) { return std::bit_cast<std::uint32_t>(value); }

// build/test-output/texturepack/<suite>.<test>/, emptied.
inline std::filesystem::path OutputDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "test-output" / "texturepack" /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace p9::test
