// Inputs the fuzz targets of issue 8 (fuzz/fuzz_obj.cpp, fuzz_vpd.cpp, fuzz_manifest.cpp) showed
// mishandled, kept as regression tests (docs/robustness.md "What it found").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/props.h"

namespace p9 {
namespace {

std::filesystem::path WriteObj(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "limits_tests" / "fuzz_regression";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// fuzz_obj: "vt 1e39 0" is a finite double, so the line check passed it, but tinyobjloader stores
// floats and the mesh got an infinite texture coordinate. Values beyond float range are now refused
// at their line, like non-finite ones.
TEST(FuzzRegression, ObjValuesBeyondFloatRangeAreRefusedAtTheirLine) {
  for (const std::string& line : {std::string("vt 1e39 0"), std::string("vn 0 0 -3.5e38"), std::string("v 0 1e39 0")}) {
    const auto path = WriteObj("float_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + line + "\nusemtl x\nf 1 2 3\n");
    Diagnostics d;
    const std::optional<ModelMesh> mesh = LoadObjModel(path, d);
    EXPECT_FALSE(mesh) << line;
    const std::string value = line.substr(line.rfind(' ', line.find('e')) + 1, line.find(' ', line.find('e')) - line.rfind(' ', line.find('e')) - 1);
    EXPECT_NE(d.ToString().find(path.string() + ":4:0: error: "), std::string::npos) << d.ToString();
    EXPECT_NE(d.ToString().find("'" + value + "' is not a finite number"), std::string::npos) << d.ToString();
  }
  // The largest float still loads.
  const auto path = WriteObj("float_max.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 3.4e38 0\nusemtl x\nf 1/1 2/1 3/1\n");
  Diagnostics d;
  const std::optional<ModelMesh> mesh = LoadObjModel(path, d);
  ASSERT_TRUE(mesh) << d.ToString();
  for (const ModelVertex& v : mesh->vertices) EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
}

}  // namespace
}  // namespace p9
