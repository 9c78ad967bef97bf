// Image files: round trips through PNG and EXR, writes staged with tier1's StagedFiles (the old
// file stays until Commit, nothing is left beside it), and errors that name the path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bitmap/imageio.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

std::filesystem::path Dir(const char* name) { return test::ScratchDir("bitmap_tests", name); }

std::size_t FileCount(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) n += entry.is_regular_file() ? 1u : 0u;
  return n;
}

Image Gradient(int w, int h, float scale = 1.0f) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.At(x, y);
      p[0] = scale * static_cast<float>(x) / static_cast<float>(w - 1);
      p[1] = scale * static_cast<float>(y) / static_cast<float>(h - 1);
      p[2] = 0.25f * scale, p[3] = 1.0f;
    }
  return image;
}

TEST(ImageFiles, PngAndExrRoundTrip) {
  const auto dir = Dir("round_trip");
  const Image image = Gradient(16, 8);
  ASSERT_EQ(WriteImageFile((dir / "a.png").string(), image), "");
  Image back;
  ASSERT_EQ(ReadImageFile((dir / "a.png").string(), back), "");
  EXPECT_LE(CompareImages(back, image, 0.5f / 255.0f + 1e-6f).failing_pixels, 0);
  const Image hdr = Gradient(16, 8, 1000.0f);
  ASSERT_EQ(WriteImageFile((dir / "a.exr").string(), hdr), "");
  ASSERT_EQ(ReadImageFile((dir / "a.exr").string(), back), "");
  EXPECT_LT(CompareImages(back, hdr, 1.0f).max_error, 0.5);  // half float
  EXPECT_EQ(FileCount(dir), 2u) << "no temporaries left beside the images";
}

TEST(ImageFiles, StagedImageReplacesTheOldOnlyAtCommit) {
  const auto dir = Dir("staged");
  const auto path = dir / "sheet.png";
  ASSERT_EQ(WriteImageFile(path.string(), Gradient(4, 4)), "");
  {
    StagedFiles files;
    ASSERT_EQ(StageImageFile(files, path, Gradient(8, 2)), "");
    Image before;
    ASSERT_EQ(ReadImageFile(path.string(), before), "");
    EXPECT_EQ(before.width, 4) << "the old image stays until Commit";
    ASSERT_EQ(files.Commit(), "");
  }
  Image after;
  ASSERT_EQ(ReadImageFile(path.string(), after), "");
  EXPECT_EQ(after.width, 8);
  EXPECT_EQ(FileCount(dir), 1u);
  {
    StagedFiles abandoned;
    ASSERT_EQ(StageImageFile(abandoned, path, Gradient(2, 2)), "");
  }
  ASSERT_EQ(ReadImageFile(path.string(), after), "");
  EXPECT_EQ(after.width, 8) << "an uncommitted image changes nothing";
  EXPECT_EQ(FileCount(dir), 1u) << "and leaves no temporary";
}

TEST(ImageFiles, ErrorsNameThePath) {
  const auto dir = Dir("errors");
  const std::string tga = (dir / "x.tga").string();
  std::string e = WriteImageFile(tga, Gradient(2, 2));
  EXPECT_NE(e.find(tga), std::string::npos) << e;
  EXPECT_NE(e.find("unsupported image extension"), std::string::npos) << e;
  e = WriteImageFile((dir / "empty.png").string(), Image());
  EXPECT_NE(e.find("empty.png"), std::string::npos) << e;
  Image image;
  e = ReadImageFile((dir / "missing.png").string(), image);
  EXPECT_NE(e.find("missing.png"), std::string::npos) << e;
  EXPECT_EQ(FileCount(dir), 0u);
}

// The output transform against values worked out by hand from IEC 61966-2-1: 0.1 encodes to
// 1.055 x 0.1^(1/2.4) - 0.055 = 0.349190, 0.002 (the linear segment) to 12.92 x 0.002 = 0.02584;
// the scale applies before the clamp; alpha is clamped, not encoded; NaN and negatives are 0.
TEST(DisplayEncode, ScalesClampsAndEncodesSrgb) {
  Image linear(2, 2);
  const float values[16] = {0.1f, 0.002f, 0.5f, 1.5f, 2.0f, -1.0f, std::nanf(""), 0.25f, 0.21586f, 1.0f, 0.0f, 1.0f, 0.0031308f, 0.04f, 0.9f, 0.5f};
  std::copy(std::begin(values), std::end(values), linear.pixels.begin());
  const Image e = DisplayEncode(linear);
  EXPECT_NEAR(e.pixels[0], 0.349190f, 1e-5f);
  EXPECT_NEAR(e.pixels[1], 0.02584f, 1e-6f);
  EXPECT_NEAR(e.pixels[2], 0.735357f, 1e-5f);
  EXPECT_EQ(e.pixels[3], 1.0f) << "alpha clamped";
  EXPECT_FLOAT_EQ(e.pixels[4], 1.0f) << "over 1 clamps";
  EXPECT_EQ(e.pixels[5], 0.0f);
  EXPECT_EQ(e.pixels[6], 0.0f) << "NaN writes 0";
  EXPECT_EQ(e.pixels[7], 0.25f) << "alpha not encoded";
  EXPECT_NEAR(e.pixels[8] * 255.0f, 128.0f, 0.01f) << "the decode of byte 128 encodes back to it";
  EXPECT_NEAR(e.pixels[12], 0.04045f, 1e-5f) << "the two segments meet";
  const Image half = DisplayEncode(linear, 0.5f);
  EXPECT_NEAR(half.pixels[4], 1.0f, 1e-6f) << "2.0 x 0.5";
  EXPECT_NEAR(half.pixels[2], LinearToSrgb(0.25f), 1e-7f);
  EXPECT_NEAR(half.pixels[3], 1.0f, 1e-7f) << "alpha is not scaled";
  EXPECT_NEAR(SrgbToLinear(LinearToSrgb(0.3f)), 0.3f, 1e-6f);
  EXPECT_NEAR(SrgbToLinear(128.0f / 255.0f), 0.2158605f, 1e-6f);
}

}  // namespace
}  // namespace p9
