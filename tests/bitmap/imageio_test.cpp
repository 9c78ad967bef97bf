// Image files: round trips through PNG and EXR, writes staged with tier1's StagedFiles (the old
// file stays until Commit, nothing is left beside it), and errors that name the path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>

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

// The other formats a texture may be saved as: TGA keeps alpha, JPEG and HDR have none (read back
// as 1); HDR keeps values over 1. The file's kind comes back in ImageFileInfo.
TEST(ImageFiles, TgaJpegAndHdrRoundTrip) {
  const auto dir = Dir("formats");
  Image image = Gradient(16, 8);
  // Black under the alpha: OpenImageIO's readers associate alpha, which leaves black as it is.
  std::fill(image.At(3, 2), image.At(3, 2) + 3, 0.0f);
  image.At(3, 2)[3] = 0.4f;
  Image back;
  ImageFileInfo info;
  ASSERT_EQ(WriteImageFile((dir / "a.tga").string(), image), "");
  ASSERT_EQ(ReadImageFile((dir / "a.tga").string(), back, &info), "");
  EXPECT_LE(CompareImages(back, image, 0.5f / 255.0f + 1e-6f).failing_pixels, 0);
  EXPECT_FALSE(info.is_float);
  ASSERT_EQ(WriteImageFile((dir / "a.JPG").string(), image), "");
  ASSERT_EQ(ReadImageFile((dir / "a.JPG").string(), back), "");
  EXPECT_EQ(back.At(3, 2)[3], 1.0f);
  const Image hdr = Gradient(16, 8, 40.0f);
  ASSERT_EQ(WriteImageFile((dir / "a.hdr").string(), hdr), "");
  ASSERT_EQ(ReadImageFile((dir / "a.hdr").string(), back, &info), "");
  EXPECT_TRUE(info.is_float);
  EXPECT_NEAR(back.At(15, 0)[0], 40.0f, 40.0f / 128.0f);  // RGBE: 8 bits of mantissa
  EXPECT_EQ(back.At(15, 0)[3], 1.0f);
}

// Grey files (one channel, or grey and alpha) sample as grey in red, green and blue, as Source's
// I8 and IA88 formats do; the values are the bytes written here.
TEST(ImageFiles, GreyAndGreyAlphaFillEveryColourChannel) {
  const auto dir = Dir("grey");
  for (const int channels : {1, 2}) {
    const std::string path = (dir / ("g" + std::to_string(channels) + ".png")).string();
    const unsigned char bytes[] = {51, 204, 102, 153};  // 0.2 0.8 / 0.4 0.6
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(channels == 1 ? 4 : 2, 1, channels, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, bytes));
    ASSERT_TRUE(out->close());
    Image back;
    ASSERT_EQ(ReadImageFile(path, back), "");
    const float* p = back.At(1, 0);
    const float grey = channels == 1 ? 0.8f : 0.4f, alpha = channels == 1 ? 1.0f : 0.6f;
    EXPECT_FLOAT_EQ(p[0], grey);
    EXPECT_FLOAT_EQ(p[1], grey);
    EXPECT_FLOAT_EQ(p[2], grey);
    EXPECT_FLOAT_EQ(p[3], alpha);
  }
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
  const std::string gif = (dir / "x.gif").string();
  std::string e = WriteImageFile(gif, Gradient(2, 2));
  EXPECT_NE(e.find(gif), std::string::npos) << e;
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
