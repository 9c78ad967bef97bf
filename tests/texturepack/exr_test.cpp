// EXR files: bit-exact round trips in both precisions, the layout attributes, and clear errors for
// files that are not geometry textures.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <functional>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "texturepack/exr.h"
#include "tp_helpers.h"

namespace p9 {
namespace {

GeometryTexture Sample(GeometryPrecision precision) {
  std::vector<GeometryRowInput> rows;
  for (int i = 0; i < 40; ++i) {
    // Awkward values: thirds, tiny and large distances, negative zero from -0.0 origins.
    rows.push_back(test::BoxPlanes({i * 1000.0 / 3.0, -i * 7.1, 0.001 * i}, {-1.0 / 3.0, -5000.7, -1e-5}, {i + 0.1, 2.0 / 7.0, 3e4}));
    rows.push_back(test::BoxTriangles({-i * 123.456, i * 0.3, -0.0}, {-i - 0.7, -1.0 / 9.0, -17.25}, {i * 3.3, 900.01, 1e-4}));
  }
  rows[5].flags = 2047;
  GeometryPackOptions options;
  options.precision = precision;
  auto result = PackGeometry(rows, options);
  EXPECT_TRUE(result.ok());
  return std::move(*result.texture);
}

void ExpectBitEqual(const GeometryTexture& a, const GeometryTexture& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.precision, b.precision);
  ASSERT_EQ(a.texels.size(), b.texels.size());
  for (std::size_t i = 0; i < a.texels.size(); ++i) ASSERT_EQ(test::Bits(a.texels[i]), test::Bits(b.texels[i])) << "value " << i;
}

class GeometryExr : public ::testing::TestWithParam<GeometryPrecision> {};

TEST_P(GeometryExr, RoundTripIsBitExact) {
  const GeometryTexture texture = Sample(GetParam());
  const std::string path = (test::OutputDir() / "geometry.exr").string();
  ASSERT_EQ(WriteGeometryExr(path, texture), "");
  const GeometryReadResult read = ReadGeometryExr(path);
  ASSERT_TRUE(read.ok()) << read.error;
  ExpectBitEqual(texture, *read.texture);

  // The layout is in the header and the channels have the storage type.
  Imf::InputFile file(path.c_str());
  const Imf::Header& h = file.header();
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("p9GeometryVersion").value(), kGeometryLayoutVersion);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("p9GeometryRows").value(), texture.rows);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("p9GeometryWidth").value(), texture.width);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("p9GeometryTexelsPerPlane").value(), 1);
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("p9GeometryTexelsPerTriangle").value(), 3);
  EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("p9GeometryPrecision").value(), GeometryPrecisionName(GetParam()));
  for (const char* c : {"R", "G", "B", "A"})
    EXPECT_EQ(h.channels().findChannel(c)->type, GetParam() == GeometryPrecision::kRGBA16F ? Imf::HALF : Imf::FLOAT);
}

INSTANTIATE_TEST_SUITE_P(Precisions, GeometryExr, ::testing::Values(GeometryPrecision::kRGBA32F, GeometryPrecision::kRGBA16F),
                         [](const auto& p) { return std::string(GeometryPrecisionName(p.param)); });

// A valid 1 x 1 geometry texture's header with attribute `omit` left out and `edit` applied.
// (Leaving out rather than Header::erase, which leaks the attribute in OpenEXR 3.1.5.)
std::string WriteForeign(const std::string& path, const std::function<void(Imf::Header&)>& edit, Imf::PixelType type = Imf::FLOAT,
                         float mode = 4.0f, float count = 0.0f, const std::string& omit = "") {
  Imf::Header header(1, 1);
  for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(c, Imf::Channel(type));
  auto insert = [&](const char* name, const Imf::Attribute& value) {
    if (name != omit) header.insert(name, value);
  };
  insert("p9GeometryVersion", Imf::IntAttribute(kGeometryLayoutVersion));
  insert("p9GeometryRows", Imf::IntAttribute(1));
  insert("p9GeometryWidth", Imf::IntAttribute(1));
  insert("p9GeometryTexelsPerPlane", Imf::IntAttribute(1));
  insert("p9GeometryTexelsPerTriangle", Imf::IntAttribute(3));
  insert("p9GeometryPrecision", Imf::StringAttribute(type == Imf::HALF ? "rgba16f" : "rgba32f"));
  edit(header);
  float pixel[4] = {count, mode, 0, 0};
  Imath::half halves[4] = {pixel[0], pixel[1], pixel[2], pixel[3]};
  char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves) : reinterpret_cast<char*>(pixel);
  const std::size_t size = type == Imf::HALF ? 2 : 4;
  Imf::FrameBuffer frame;
  int c = 0;
  for (const char* name : {"R", "G", "B", "A"}) frame.insert(name, Imf::Slice(type, base + size * static_cast<std::size_t>(c++), 4 * size, 4 * size));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(1);
  return path;
}

std::string ReadError(const std::string& path) {
  const auto result = ReadGeometryExr(path);
  EXPECT_FALSE(result.ok()) << path;
  return result.error;
}

TEST(GeometryExrErrors, NameTheFileAndTheAttribute) {
  const auto dir = test::OutputDir();
  auto path = [&](const char* name) { return (dir / name).string(); };
  const std::string valid = WriteForeign(path("valid.exr"), [](Imf::Header&) {});
  EXPECT_TRUE(ReadGeometryExr(valid).ok()) << ReadGeometryExr(valid).error;

  const std::string missing = WriteForeign(path("missing.exr"), [](Imf::Header&) {}, Imf::FLOAT, 4.0f, 0.0f, "p9GeometryWidth");
  EXPECT_EQ(ReadError(missing), missing + ": missing attribute p9GeometryWidth (not a parallax9 geometry texture?)");
  const std::string foreign = WriteForeign(path("foreign.exr"), [](Imf::Header&) {}, Imf::FLOAT, 4.0f, 0.0f, "p9GeometryVersion");
  EXPECT_EQ(ReadError(foreign), foreign + ": missing attribute p9GeometryVersion (not a parallax9 geometry texture?)");
  const std::string typed = WriteForeign(
      path("typed.exr"), [](Imf::Header& h) { h.insert("p9GeometryRows", Imf::StringAttribute("1")); }, Imf::FLOAT, 4.0f, 0.0f, "p9GeometryRows");
  EXPECT_EQ(ReadError(typed), typed + ": attribute p9GeometryRows has type string, expected int");
  const std::string version = WriteForeign(path("version.exr"), [](Imf::Header& h) { h.insert("p9GeometryVersion", Imf::IntAttribute(7)); });
  EXPECT_EQ(ReadError(version), version + ": attribute p9GeometryVersion is 7; this build reads version " + std::to_string(kGeometryLayoutVersion));
  const std::string rows = WriteForeign(path("rows.exr"), [](Imf::Header& h) { h.insert("p9GeometryRows", Imf::IntAttribute(2)); });
  EXPECT_EQ(ReadError(rows), rows + ": attributes p9GeometryWidth = 1 and p9GeometryRows = 2 do not match the data window (1 x 1)");
  const std::string precision = WriteForeign(path("precision.exr"), [](Imf::Header& h) { h.insert("p9GeometryPrecision", Imf::StringAttribute("rgba8")); });
  EXPECT_EQ(ReadError(precision), precision + ": attribute p9GeometryPrecision is \"rgba8\", expected \"rgba32f\" or \"rgba16f\"");
  const std::string channel = WriteForeign(path("channel.exr"), [](Imf::Header& h) { h.insert("p9GeometryPrecision", Imf::StringAttribute("rgba16f")); });
  EXPECT_EQ(ReadError(channel), channel + ": channel R is not HALF as p9GeometryPrecision \"rgba16f\" requires");
  const std::string mode = WriteForeign(path("mode.exr"), [](Imf::Header&) {}, Imf::FLOAT, 3.0f);
  EXPECT_EQ(ReadError(mode), mode + ": row 0: header mode 3 is neither convex (4) nor concave (5)");
  const std::string count = WriteForeign(path("count.exr"), [](Imf::Header&) {}, Imf::HALF, 5.0f, 1.0f);
  EXPECT_EQ(ReadError(count), count + ": row 0: header count 1 does not fit a row of 1 texels");
}

TEST(GeometryExrErrors, OversizedFilesAreRefusedBeforeAllocating) {
  GeometryTexture wide;
  wide.width = 16385;
  wide.rows = 1;
  wide.texels.assign(16385 * 4, 0.0f);
  wide.texels[1] = 4.0f;  // a valid header: no planes
  const std::string path = (test::OutputDir() / "wide.exr").string();
  ASSERT_EQ(WriteGeometryExr(path, wide), "");
  EXPECT_EQ(ReadError(path), path + ": 16385 x 1 texels; a geometry texture file is at most 16384 in each dimension");
}

TEST(GeometryExrErrors, NonExrAndTruncatedFilesAreErrorsNotCrashes) {
  const auto dir = test::OutputDir();
  const std::string text = (dir / "text.exr").string();
  std::ofstream(text) << "not an EXR file\n";
  EXPECT_EQ(ReadError(text).rfind(text + ": cannot read geometry texture: ", 0), 0u) << ReadError(text);
  EXPECT_EQ(ReadError((dir / "absent.exr").string()).rfind((dir / "absent.exr").string() + ": cannot read", 0), 0u);

  const std::string whole = (dir / "whole.exr").string();
  ASSERT_EQ(WriteGeometryExr(whole, Sample(GeometryPrecision::kRGBA32F)), "");
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t size : {std::size_t{0}, std::size_t{10}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 1}) {
    const std::string cut = (dir / ("cut" + std::to_string(size) + ".exr")).string();
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(size));
    const auto result = ReadGeometryExr(cut);
    EXPECT_FALSE(result.ok()) << "truncated to " << size;
    EXPECT_EQ(result.error.rfind(cut + ": ", 0), 0u) << result.error;
  }
}

TEST(GeometryExrErrors, WriteFailuresAreReportedAndLeaveNoTemporaryFile) {
  const auto dir = test::OutputDir();
  std::ofstream(dir / "afile") << "a file where a folder is needed\n";
  const std::string path = (dir / "afile" / "dir" / "geometry.exr").string();
  const std::string error = WriteGeometryExr(path, Sample(GeometryPrecision::kRGBA32F));
  EXPECT_EQ(error.rfind(path + ": cannot write geometry texture: ", 0), 0u) << error;
  GeometryTexture empty;
  EXPECT_EQ(WriteGeometryExr((dir / "empty.exr").string(), empty), (dir / "empty.exr").string() + ": texture is 0 x 0 with 0 values; not written");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1) << "only afile";
}

// A write that fails part-way (here: past the process's file-size limit, RLIMIT_FSIZE, which stops
// root too, unlike folder permissions) reports the file and leaves the earlier file as it was, with
// no temporary beside it.
TEST(GeometryExrErrors, AWriteThatFailsPartWayLeavesTheEarlierFile) {
  const auto dir = test::OutputDir();
  const std::string path = (dir / "geometry.exr").string();
  const GeometryTexture old = Sample(GeometryPrecision::kRGBA16F);
  ASSERT_EQ(WriteGeometryExr(path, old), "");
  const auto old_size = std::filesystem::file_size(path);

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = static_cast<rlim_t>(old_size / 2);  // the new, larger (float) file cannot be written
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);   // a write past the limit fails with EFBIG instead
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const std::string error = WriteGeometryExr(path, Sample(GeometryPrecision::kRGBA32F));
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, previous);

  EXPECT_EQ(error.rfind(path + ": cannot write geometry texture: ", 0), 0u) << error;
  const GeometryReadResult read = ReadGeometryExr(path);
  ASSERT_TRUE(read.ok()) << read.error;
  ExpectBitEqual(old, *read.texture);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1) << "no temporary left";
}

}  // namespace
}  // namespace p9
