// Image files: round trips through PNG and EXR, writes staged with tier1's StagedFiles (the old
// file stays until Commit, nothing is left beside it), and errors that name the path.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace p9
