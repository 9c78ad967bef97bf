// Golden images of the shader API test scene. Tolerance: 2/255 per channel. On failure the
// actual image and an 8x diff are written to build/test-output/golden/. P9_UPDATE_GOLDEN=1 (see
// scripts/rebaseline) rewrites the goldens instead.
#include <cstdlib>
#include <filesystem>

#include "bitmap/imageio.h"
#include "gl_fixture.h"

namespace p9 {
namespace {

constexpr int kGoldenSize = 64;
constexpr float kTolerance = 2.0f / 255.0f;

std::filesystem::path SourceDir() {
  const char* dir = std::getenv("P9_SOURCE_DIR");
  return dir ? dir : P9_TEST_SOURCE_DIR;
}
std::filesystem::path OutputDir() {
  const char* dir = std::getenv("P9_BINARY_DIR");
  return std::filesystem::path(dir ? dir : P9_TEST_BINARY_DIR) / "test-output" / "golden";
}

TEST_F(GlTest, TestSceneMatchesGoldenImages) {
  const bool update = std::getenv("P9_UPDATE_GOLDEN") != nullptr;
  const auto images = testscene::RenderTestScene(*api, kGoldenSize);
  ASSERT_TRUE(errors.empty()) << errors.front();
  for (const auto& rendered : images) {
    if (rendered.hdr) continue;  // the float target is checked value by value (conventions_test)
    const auto golden = SourceDir() / "tests" / "golden" / "testscene" / (rendered.name + ".png");
    if (update) {
      ASSERT_EQ(WriteImageFile(golden.string(), rendered.image), "");
      continue;
    }
    Image expected;
    ASSERT_EQ(ReadImageFile(golden.string(), expected), "") << "missing golden; run scripts/rebaseline";
    const ImageDifference diff = CompareImages(rendered.image, expected, kTolerance);
    if (diff.size_mismatch || diff.failing_pixels > 0) {
      const auto actual_path = OutputDir() / (rendered.name + ".actual.png");
      EXPECT_EQ(WriteImageFile(actual_path.string(), rendered.image), "");
      EXPECT_EQ(WriteImageFile((OutputDir() / (rendered.name + ".diff.png")).string(), DifferenceImage(rendered.image, expected)), "");
      ADD_FAILURE() << rendered.name << ": " << diff.failing_pixels << " pixels differ by more than " << kTolerance
                    << " (max " << diff.max_error << "); actual and diff written next to " << actual_path;
    }
  }
}

TEST(GoldenCompare, DetectsAChangedPixelAndWritesNothingWhenEqual) {
  Image a(4, 4), b(4, 4);
  EXPECT_EQ(CompareImages(a, b, kTolerance).failing_pixels, 0);
  b.At(2, 1)[1] = 0.5f;
  const ImageDifference diff = CompareImages(a, b, kTolerance);
  EXPECT_EQ(diff.failing_pixels, 1);
  EXPECT_NEAR(diff.max_error, 0.5, 1e-6);
  EXPECT_TRUE(CompareImages(a, Image(4, 5), kTolerance).size_mismatch);
  EXPECT_FLOAT_EQ(DifferenceImage(b, a).At(2, 1)[1], 1.0f);
}

}  // namespace
}  // namespace p9
