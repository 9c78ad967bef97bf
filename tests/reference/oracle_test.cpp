// The oracle (reference/oracle.h) on an analytic case: the box room (convex, no props, one sample)
// with a cube too coarse for the view to minify it, so the oracle reads mip 0 as the reference
// does and equals it; its lookup direction is checked against the ray-box hit computed here from
// the room's walls (scenes/README.md), sharing nothing with the tracer. And the mips: a one-colour
// cube face per level checks the level of detail and the trilinear mix by hand.
#include <cmath>

#include "reference/oracle.h"
#include "reference_fixture.h"

namespace p9 {
namespace {

// box_room's interior and sample (scenes/generate.py: rect(-256, -192, 256, 192), 256 high).
const glm::dvec3 kLo(-256, -192, 0), kHi(256, 192, 256), kSample(-128, 64, 64);

// Where the ray from p along r (p inside the box) leaves it: the slab method.
glm::dvec3 LeaveBox(const glm::dvec3& p, const glm::dvec3& r) {
  double t = 1e30;
  for (int i = 0; i < 3; ++i)
    if (r[i] != 0) t = std::min(t, ((r[i] > 0 ? kHi[i] : kLo[i]) - p[i]) / r[i]);
  return p + r * t;
}

TEST(Oracle, BoxRoomEqualsTheReferenceAndLooksUpTheExactDirection) {
  auto renderer = test::OpenScene("box_room", 16);
  ASSERT_NE(renderer, nullptr);
  Camera camera = test::SceneCamera(*renderer, "view_main");
  camera.width = 320, camera.height = 240;  // 16-texel faces: every pixel magnifies (lod <= 0)
  ReferenceTracer tracer(*renderer);
  const ReferenceView reference = tracer.Trace(camera);
  ASSERT_EQ(reference.error, "");
  std::string error;
  const std::vector<std::optional<CubeMips>> cubes = ReadCubeMips(*renderer, renderer->CompiledDir() / "cubemaps", error);
  ASSERT_EQ(error, "");
  const Image sample_origin = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
  const Image position = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const OracleView oracle = OracleReflection(reference.hits, sample_origin, {glm::vec3(kSample)}, cubes);
  EXPECT_EQ(oracle.unmatched_origin, 0);
  const ReflectionError e = CompareReflection(oracle.reflection, reference.reflection, reference.mask);
  EXPECT_EQ(e.pixels, reference.reflective_pixels);
  EXPECT_GT(e.psnr_db, 100.0) << "rmse " << e.rmse;  // equal: both bilinear at mip 0 along the same direction
  const glm::dvec3 eye = camera.origin;
  int checked = 0;
  double worst = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f) continue;
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x);
      EXPECT_LE(oracle.lods[at], 0.0f);
      // The mirror floor (z = 0, normal +z): the eye ray's z flips.
      const glm::dvec3 P(p[0], p[1], 0.0), d = P - eye;
      const glm::dvec3 hit = LeaveBox(P, glm::dvec3(d.x, d.y, -d.z));
      const glm::dvec3 expected = glm::normalize(hit - kSample), got = glm::normalize(oracle.directions[at]);
      worst = std::max(worst, std::acos(std::clamp(glm::dot(expected, got), -1.0, 1.0)));
      ++checked;
    }
  EXPECT_GT(checked, camera.width * camera.height / 5);
  EXPECT_LT(worst, 1e-3) << "radians between the oracle's direction and the ray-box hit's";
}

// The mip chain on a cube with one bright texel: each level is the 2x2 mean (the texel's value
// quarters), the trilinear mix is linear in the level, and Lod() is log2 of the face-coordinate
// step in texels.
TEST(Oracle, MipsAreBoxMeansAndTheLevelIsTheTexelStep) {
  Image strip(8, 48);
  for (float& v : strip.pixels) v = 0.0f;
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) strip.At(x, face * 8 + y)[3] = 1.0f;
  strip.At(0, 0)[0] = 16.0f;  // +X face, texel (0, 0)
  const std::optional<CubeImage> cube = CubeImage::FromStrip(strip);
  ASSERT_TRUE(cube.has_value());
  const CubeMips mips(*cube);
  ASSERT_EQ(mips.Levels(), 4);  // 8, 4, 2, 1
  // The +X face's texel (0, 0) centre: s = t = -1 + 1/8 at level 0; direction (1, -t, -s).
  const glm::dvec3 corner(1, 1 - 0.125, 1 - 0.125);
  EXPECT_FLOAT_EQ(mips.Sample(corner, 0.0).r, 16.0f);
  // Level 1's texel (0, 0) averages four level-0 texels: 4; at that level's texel centre.
  EXPECT_FLOAT_EQ(mips.Sample(glm::dvec3(1, 1 - 0.25, 1 - 0.25), 1.0).r, 4.0f);
  // Halfway between levels 0 and 1 at level 0's corner texel: level 1 reads its corner texel
  // alone there (a quarter texel outside its centre, clamped at the face edge), so 16 and 4 mixed.
  EXPECT_NEAR(mips.Sample(corner, 0.5).r, 0.5 * 16.0 + 0.5 * 4.0, 1e-5);
  // A step of two texels along s (face coordinates span 2 over 8 texels: 0.5 per two texels): lod 1.
  const glm::dvec3 d(1, 0, 0), dx(1, 0, -0.5), dy(1, -0.25, 0);
  EXPECT_NEAR(mips.Lod(d, dx, dy), 1.0, 1e-12);
}

}  // namespace
}  // namespace p9
