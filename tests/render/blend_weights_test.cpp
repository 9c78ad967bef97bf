// The blend weights on the device at K = 2 and K = 4 (docs/blending.md, "The weights"): a long room
// with four sphere samples in a row whose influences all overlap in the middle and whose sphere
// volumes leave gaps between them on the floor. Each sample's cube is a flat colour, so a floor
// pixel's reflection is the shader's own weights; they are checked against the documented formula
// evaluated here from the samples' placement, for summing to 1, and for having no jump along the
// room's centre line (across the volumes and the gaps between them).
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "../compare/compare_fixture.h"
#include "render_fixture.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

// Four samples at z = 64 along y = 128, 160 apart; sphere volumes of radius 96 (on the floor they
// reach 71.6 units either side, leaving 17-unit gaps) and influences grown by 192 (on the floor
// 280.7 either side: all four cover x = 480..640).
constexpr double kRadius = 96, kBlend = 192, kFade = 8;
const double kX[4] = {320, 480, 640, 800};
glm::dvec3 Origin(int k) { return {kX[k], 128, 64}; }

std::filesystem::path WriteRoom(const std::filesystem::path& dir) {
  int id = 2;
  const std::string wall = "parallax9/wall_1", nodraw = "tools/toolsnodraw";
  std::string t = "world\n{\n\t\"id\" \"1\"\n\t\"classname\" \"worldspawn\"\n\t\"skyname\" \"sky_day01_01\"\n";
  t += test::VmfBox(id, {-16, -16, -16}, {1136, 272, 0}, "parallax9/floor_mirror", nodraw);
  t += test::VmfBox(id, {-16, -16, 256}, {1136, 272, 272}, nodraw, "parallax9/ceiling");
  t += test::VmfBox(id, {-16, 0, 0}, {0, 256, 256}, wall, wall);
  t += test::VmfBox(id, {1120, 0, 0}, {1136, 256, 256}, wall, wall);
  t += test::VmfBox(id, {-16, -16, 0}, {1136, 0, 256}, wall, wall);
  t += test::VmfBox(id, {-16, 256, 0}, {1136, 272, 256}, wall, wall);
  t += "}\n";
  for (int k = 0; k < 4; ++k)
    t += "entity\n{\n\t\"id\" \"" + std::to_string(id++) + "\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"" +
         std::to_string(static_cast<int>(kX[k])) + " 128 64\"\n\t\"cubemapsize\" \"5\"\n\t\"parallaxradius\" \"96\"\n" +
         "\t\"blenddistance\" \"192\"\n}\n";
  const auto path = dir / "four_spheres.vmf";
  std::ofstream(path) << t;
  return path;
}

void FillCube(const std::filesystem::path& exr, float r, float g, float b) {
  OIIO::ImageBuf image(exr.string());
  ASSERT_TRUE(image.read(0, 0, true)) << image.geterror();
  const float colour[4] = {r, g, b, 1.0f};
  ASSERT_TRUE(OIIO::ImageBufAlgo::fill(image, colour));
  ASSERT_TRUE(image.write(exr.string())) << image.geterror();
}

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// The documented weights at q of `slots` (sample indices in blending order: equal priority and
// equal influences, so by index), the rest going to `base` with its edge fade. Element k is what
// sample k contributes; `sum` gets sum w_k + rest (1 by the formula).
std::array<double, 4> Weights(const glm::dvec3& q, const std::vector<int>& slots, int base, double& sum) {
  std::array<double, 4> out{};
  std::map<int, double> f, e;
  for (int k : slots) {
    const double d = glm::length(q - Origin(k));
    f[k] = Clamp01((kRadius + kBlend - d) / kBlend);
    e[k] = f[k] * Clamp01(1 - std::max(d - kRadius, 0.0) / kFade);
  }
  double left = 1;  // the exact pass
  for (int k : slots) out[static_cast<std::size_t>(k)] = e[k] * left, left *= 1 - e[k];
  double reached = 1;  // the influence pass shares what the exact pass left
  for (int k : slots) out[static_cast<std::size_t>(k)] += left * f[k] * reached, reached *= 1 - f[k];
  const double rest = left * reached;
  sum = rest;
  for (double w : out) sum += w;
  out[static_cast<std::size_t>(base)] += rest * Clamp01(1 - std::max(glm::length(q - Origin(base)) - kRadius, 0.0) / kFade);
  return out;
}

class BlendWeights : public ::testing::TestWithParam<int> {};

TEST_P(BlendWeights, FollowTheFormulaSumToOneAndHaveNoJumpAlongThePath) {
  const int blend = GetParam();
  const auto dir = test::ScratchDir("render_tests", "BlendWeights_" + std::to_string(blend));
  RenderSetup setup;
  setup.input = WriteRoom(dir);
  setup.games = {test::SourceDir() / "scenes" / "game"};
  setup.cache = dir / "cache";
  setup.cubemap_size = 16;
  Diagnostics d;
  auto renderer = Renderer::Open(setup, d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  Scene& scene = renderer->GetScene();
  const auto& samples = scene.Compiled().cubemaps;
  ASSERT_EQ(samples.size(), 4u);
  std::array<int, 4> index{};  // sample k (by kX) -> its place in the compile's order
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (glm::length(glm::dvec3(samples[i].vpd.origin) - Origin(k)) < 0.5) index[static_cast<std::size_t>(k)] = static_cast<int>(i);
  for (int k = 1; k < 4; ++k) ASSERT_GT(index[static_cast<std::size_t>(k)], index[static_cast<std::size_t>(k - 1)]) << "samples in kX order";
  Camera camera{{560, 128, 300}, {89.9, 0, 0}};  // straight down: x 260..860 of the floor
  camera.width = 256, camera.height = 256;
  const Image position = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const Image origin = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
  // The floor is one face: its K = 1 sample is the base.
  int base = -1;
  for (int k = 0; k < 4; ++k)
    if (glm::length(glm::dvec3(origin.At(128, 128)[0], origin.At(128, 128)[1], origin.At(128, 128)[2]) - Origin(k)) < 0.5) base = k;
  ASSERT_GE(base, 0);
  // The slots: the base and, in blending order, the others while fewer than K (all four meet the floor).
  std::vector<int> slots{base};
  for (int k = 0; k < 4; ++k)
    if (k != base && static_cast<int>(slots.size()) < blend) slots.push_back(k);
  std::sort(slots.begin(), slots.end());
  // Two renders read the four weights: samples 0..2 red, green, blue, then sample 3 red alone.
  scene.SetBlend(blend);
  std::vector<Image> reads;
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < 4; ++k) {
      const LoadedCubemap& sample = samples[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])];
      const std::filesystem::path exr = renderer->CompiledDir() / "cubemaps" / (sample.vpd.name + ".exr");
      const bool lit = pass == 0 ? k < 3 : k == 3;
      FillCube(exr, lit && (k == 0 || k == 3) ? 1.0f : 0.0f, lit && k == 1 ? 1.0f : 0.0f, lit && k == 2 ? 1.0f : 0.0f);
    }
    scene.ReloadCubemaps(d);
    ASSERT_FALSE(d.HasErrors()) << d.ToString();
    reads.push_back(renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kReflection).image);
  }
  int floor = 0, four = 0, gap = 0;
  std::vector<std::pair<double, std::array<double, 4>>> path;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f || std::abs(p[2]) > 0.05f) continue;
      const glm::dvec3 q(p[0], p[1], 0);
      double sum = 0;
      const std::array<double, 4> want = Weights(q, slots, base, sum);
      const std::array<double, 4> got{reads[0].At(x, y)[0], reads[0].At(x, y)[1], reads[0].At(x, y)[2], reads[1].At(x, y)[0]};
      ++floor;
      for (std::size_t k = 0; k < 4; ++k)
        ASSERT_NEAR(got[k], want[k], 0.01) << "sample " << k << " at (" << q.x << ", " << q.y << "), K = " << blend;
      EXPECT_NEAR(sum, 1.0, 1e-12);
      // On the device the weights and the rest add to 1 wherever the base's fade is 1 (inside its volume).
      if (glm::length(q - Origin(base)) < kRadius) {
        EXPECT_NEAR(got[0] + got[1] + got[2] + got[3], 1.0, 0.01);
      }
      int covering = 0;
      for (int k = 0; k < 4; ++k) covering += glm::length(q - Origin(k)) < kRadius + kBlend;
      four += covering == 4;
      bool in_volume = false;
      for (int k = 0; k < 4; ++k) in_volume = in_volume || glm::length(q - Origin(k)) < kRadius;
      gap += !in_volume && q.x > kX[0] && q.x < kX[3];
      if (std::abs(q.y - 128) < 1.5) path.push_back({q.x, got});
    }
  EXPECT_GT(floor, 25000);
  EXPECT_GT(four, 2000) << "floor pixels under all four influences";
  EXPECT_GT(gap, 500) << "floor pixels in the gaps between the volumes";
  // Along y = 128 from x = 260 to 860: no weight jumps between neighbouring pixels (about 2.3 units
  // apart; the steepest ramp, the exactness over 8 units, moves a weight by at most ~0.3 there).
  std::sort(path.begin(), path.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  ASSERT_GT(path.size(), 150u);
  double largest = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k) largest = std::max(largest, std::abs(path[i].second[k] - path[i - 1].second[k]));
  EXPECT_LT(largest, 0.35) << "the largest step of a weight between neighbouring pixels on the path";
}

INSTANTIATE_TEST_SUITE_P(K, BlendWeights, ::testing::Values(2, 4));

}  // namespace
}  // namespace p9
