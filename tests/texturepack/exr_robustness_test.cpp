// Corrupt geometry EXR headers found by fuzz/fuzz_exr.cpp: OpenEXR 3.1 allocates what a header
// claims before reading it, so a few hundred bytes could ask for gigabytes. ReadGeometryExr now
// refuses such headers before OpenEXR sees them.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "texturepack/exr.h"
#include "tp_helpers.h"

namespace p9 {
namespace {

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void PutI32(std::string& bytes, std::size_t at, std::int32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((static_cast<std::uint32_t>(value) >> (8 * i)) & 0xFF);
}

// A valid one-row file's bytes.
std::string ValidFile(const std::filesystem::path& dir) {
  const std::vector<GeometryRowInput> rows = {test::BoxPlanes({0, 0, 48}, {-64, -64, -48}, {64, 64, 48})};
  const GeometryPackResult packed = PackGeometry(rows);
  EXPECT_TRUE(packed.ok());
  const auto path = dir / "valid.exr";
  EXPECT_EQ(WriteGeometryExr(path.string(), *packed.texture), "");
  EXPECT_TRUE(ReadGeometryExr(path.string()).ok());
  return ReadBytes(path);
}

// Offset of the 4-byte size that follows attribute `name` of type `type`.
std::size_t SizeOffset(const std::string& bytes, const std::string& name, const std::string& type) {
  const std::string key = name + '\0' + type + '\0';
  const std::size_t at = bytes.find(key);
  EXPECT_NE(at, std::string::npos) << name;
  return at + key.size();
}

TEST(ExrRobustness, AttributeSizePastTheEndOfTheFileIsRefused) {
  const auto dir = test::OutputDir();
  std::string bytes = ValidFile(dir);
  PutI32(bytes, SizeOffset(bytes, "p9GeometryPrecision", "string"), 0x7FFFFFF0);
  WriteBytes(dir / "huge_attribute.exr", bytes);
  const GeometryReadResult result = ReadGeometryExr((dir / "huge_attribute.exr").string());
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error.find("p9GeometryPrecision claims 2147483632 bytes"), std::string::npos) << result.error;
}

TEST(ExrRobustness, HugeDataWindowIsRefusedBeforeOpenExrSizesItsTables) {
  const auto dir = test::OutputDir();
  std::string bytes = ValidFile(dir);
  const std::size_t box = SizeOffset(bytes, "dataWindow", "box2i") + 4;
  PutI32(bytes, box + 12, 0x7FFFFFF0);  // max.y
  WriteBytes(dir / "huge_window.exr", bytes);
  const GeometryReadResult result = ReadGeometryExr((dir / "huge_window.exr").string());
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error.find("2147483633 texels; a geometry texture file is at most 16384"), std::string::npos) << result.error;
}

TEST(ExrRobustness, TruncatedHeadersAndNonExrFilesAreErrors) {
  const auto dir = test::OutputDir();
  const std::string bytes = ValidFile(dir);
  for (std::size_t n : {std::size_t{0}, std::size_t{3}, std::size_t{8}, std::size_t{40}, bytes.size() / 2}) {
    WriteBytes(dir / "cut.exr", bytes.substr(0, n));
    const GeometryReadResult result = ReadGeometryExr((dir / "cut.exr").string());
    EXPECT_FALSE(result.ok()) << n;
    EXPECT_FALSE(result.error.empty()) << n;
  }
}

}  // namespace
}  // namespace p9
