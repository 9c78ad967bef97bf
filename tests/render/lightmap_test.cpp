// The baked lightmap against the per-pixel lighting (engine/lightmap.h): every bundled scene drawn
// both ways on the device. The per-pixel path is the GLSL light loop
// (stdshaders/shaders/common/lighting.inc), the baked one the C++ bake, filtered by llvmpipe's
// bilinear sampler; they share only the formula. They see the same light only in the scenes with
// at most two point lights (ps_2_b's per-pixel limit), no light_environment (the bake's sun and sky
// ambient are shadowed by the room's ceiling, the per-pixel ones are not) and convex rooms (no
// shadows): rotated_room and hex_room, compared; the others must only differ. On failure both
// images and an 8x diff go to build/test-output/lightmap/.
#include <algorithm>
#include <cmath>

#include "bitmap/imageio.h"
#include "render_fixture.h"
#include "shaderapi/trace.h"

namespace p9 {
namespace {

struct LightmapCase {
  const char* scene;
  const char* camera;
  bool same_light;  // the two paths see the same light (above)
};

class LightmapTest : public ::testing::TestWithParam<LightmapCase> {};

// Worst and 99.9th-percentile channel error, relative to the per-pixel value where it exceeds 1
// (lighting is HDR: a lit wall may read 3), absolute below.
struct Error {
  double max = 0, p999 = 0, brighter = 0;  // brighter: the most the baked exceeds the per-pixel
};

Error CompareLighting(const Image& baked, const Image& per_pixel) {
  std::vector<double> errors;
  double brighter = 0;
  for (std::size_t i = 0; i < baked.pixels.size(); ++i) {
    if (i % 4 == 3) continue;
    const double reference = per_pixel.pixels[i];
    errors.push_back(std::abs(baked.pixels[i] - reference) / std::max(1.0, std::abs(reference)));
    brighter = std::max(brighter, (baked.pixels[i] - reference) / std::max(1.0, std::abs(reference)));
  }
  std::sort(errors.begin(), errors.end());
  return {errors.back(), errors[static_cast<std::size_t>(0.999 * static_cast<double>(errors.size() - 1))], brighter};
}

TEST_P(LightmapTest, BakedLightingMatchesPerPixelLighting) {
  const LightmapCase& c = GetParam();
  auto renderer = test::OpenScene(c.scene);
  ASSERT_NE(renderer, nullptr);
  Scene& scene = renderer->GetScene();
  ASSERT_TRUE(scene.Lightmapped()) << "the bundled scenes' lightmaps fit their page";
  Camera camera = test::SceneCamera(*renderer, c.camera);
  camera.width = 320, camera.height = 240;
  const RenderedView baked = renderer->Render(camera, std::nullopt, true);
  scene.SetLightmapped(false);
  const RenderedView per_pixel = renderer->Render(camera, std::nullopt, true);
  scene.SetLightmapped(true);

  // The two paths really differ: the world's brush draws bind the page at s1 only when baked.
  auto binds_lightmap = [](const std::vector<DrawRecord>& trace) {
    return std::count_if(trace.begin(), trace.end(), [](const DrawRecord& d) {
      return std::any_of(d.textures.begin(), d.textures.end(), [](const TracedTexture& t) { return t.sampler == 1 && t.name.find("/lightmap") != std::string::npos; });
    });
  };
  EXPECT_GT(binds_lightmap(baked.trace), 0);
  EXPECT_EQ(binds_lightmap(per_pixel.trace), 0);

  const Error error = CompareLighting(baked.image, per_pixel.image);
  // Same light: 2/255 everywhere but a thousandth of the channels; the worst, up to 16/255, is where
  // two faces meet, the luxels there traced from just in front of the other face (kShadowBias); the
  // bake never brighter than the per-pixel path by more than 4/255 (the goldens' tolerance).
  // Otherwise they differ somewhere by more than 16/255.
  const bool ok = c.same_light ? error.p999 <= 2.0 / 255.0 && error.max <= 16.0 / 255.0 && error.brighter <= 4.0 / 255.0 : error.max > 16.0 / 255.0;
  EXPECT_TRUE(ok) << c.scene << ": 99.9th percentile " << error.p999 * 255.0 << "/255, worst " << error.max * 255.0 << "/255, brighter by " << error.brighter * 255.0
                  << "/255";
  if (!ok) {
    const auto out = test::BinaryDir() / "test-output" / "lightmap";
    EXPECT_EQ(WriteImageFile((out / (std::string(c.scene) + ".baked.exr")).string(), baked.image), "");
    EXPECT_EQ(WriteImageFile((out / (std::string(c.scene) + ".per_pixel.exr")).string(), per_pixel.image), "");
    EXPECT_EQ(WriteImageFile((out / (std::string(c.scene) + ".diff.png")).string(), DifferenceImage(baked.image, per_pixel.image)), "");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, LightmapTest,
                         ::testing::Values(LightmapCase{"box_room", "view_main", false}, LightmapCase{"rotated_room", "view_main", true},
                                           LightmapCase{"hex_room", "view_main", true}, LightmapCase{"l_room", "view_main", false},
                                           LightmapCase{"curved_corridor", "view_main", false}, LightmapCase{"props_room", "view_main", false},
                                           LightmapCase{"two_rooms", "two_rooms_camera", false}),
                         [](const auto& param_info) { return std::string(param_info.param.scene); });

}  // namespace
}  // namespace p9
