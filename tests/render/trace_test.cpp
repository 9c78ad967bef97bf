// Traces follow the data from the VMF to the constants: every reflective brush draw carries its
// sample's origin and unit-box rows (Mapbase's c21..c24); every prop gets its own cubemap and
// parallax data; queued playback gives the same image and trace.
#include <set>

#include "bitmap/imageio.h"
#include "render_fixture.h"

namespace p9 {
namespace {

const TracedConstant* Constant(const DrawRecord& r, int reg) {
  for (const TracedConstant& c : r.constants)
    if (c.stage == "ps" && c.kind == "float" && c.reg == reg) return &c;
  return nullptr;
}

const TracedTexture* Cube(const DrawRecord& r) {
  for (const TracedTexture& t : r.textures)
    if (t.type == "cube") return &t;
  return nullptr;
}

void ExpectRegister(const DrawRecord& r, int reg, const glm::vec4& want, const std::string& what) {
  const TracedConstant* c = Constant(r, reg);
  ASSERT_NE(c, nullptr) << what << ": c" << reg << " not traced";
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(c->value[static_cast<std::size_t>(i)], want[i]) << what << ": c" << reg << "[" << i << "]";
}

TEST(SceneTrace, EveryReflectiveBrushDrawCarriesItsSamplesOriginAndBox) {
  auto renderer = test::OpenScene("rotated_room");
  ASSERT_NE(renderer, nullptr);
  const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "view_main"), std::nullopt, true);
  ASSERT_EQ(view.trace.size(), view.draws.size());
  const LoadedCubemap& sample = renderer->GetScene().Compiled().cubemaps.at(0);
  ASSERT_EQ(sample.vpd.mode, ParallaxMode::kObb);
  int reflective = 0;
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    const DrawRecord& r = view.trace[i];
    if (Cube(r) == nullptr) continue;
    ++reflective;
    const std::string what = "draw " + std::to_string(i) + " (" + view.draws[i].material + ")";
    EXPECT_EQ(Cube(r)->name, "maps/rotated_room/" + sample.vpd.name) << what;
    EXPECT_EQ(view.draws[i].shader, "LightmappedGeneric") << what;
    EXPECT_EQ(Constant(r, 21)->name, "g_EnvmapOrigin") << what;
    EXPECT_EQ(Constant(r, 22)->name, "g_EnvmapParallaxObb[0]") << what;
    ExpectRegister(r, 21, glm::vec4(glm::vec3(sample.vpd.origin), 1), what);
    for (int row = 0; row < 3; ++row) ExpectRegister(r, 22 + row, glm::vec4(sample.vpd.obb_rows[static_cast<std::size_t>(row)]), what);
    ExpectRegister(r, 25, glm::vec4(0, 0, 0, 1), what);
  }
  EXPECT_GE(reflective, 1) << "the mirror floor";
}

TEST(SceneTrace, EachPropGetsItsOwnCubemapAndParallaxDataQueuedOrNot) {
  for (bool queued : {false, true}) {
    auto renderer = test::OpenScene("props_room", queued);
    ASSERT_NE(renderer, nullptr);
    const Scene& scene = renderer->GetScene();
    const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "view_main"), std::nullopt, true);
    std::set<std::string> cubemaps_used;
    int prop_draws = 0;
    for (std::size_t i = 0; i < view.trace.size(); ++i) {
      if (view.draws[i].entity.classname.rfind("prop_", 0) != 0) continue;
      ++prop_draws;
      const DrawRecord& r = view.trace[i];
      ASSERT_NE(Cube(r), nullptr) << "prop draw " << i;
      // The cubemap bound is the one whose origin the parallax registers carry.
      const TracedConstant* origin = Constant(r, 21);
      ASSERT_NE(origin, nullptr);
      bool matched = false;
      for (const LoadedCubemap& c : scene.Compiled().cubemaps)
        if ("maps/props_room/" + c.vpd.name == Cube(r)->name) {
          matched = true;
          EXPECT_FLOAT_EQ(origin->value[0], static_cast<float>(c.vpd.origin.x)) << Cube(r)->name;
          EXPECT_FLOAT_EQ(origin->value[1], static_cast<float>(c.vpd.origin.y)) << Cube(r)->name;
          EXPECT_EQ(r.ps_dynamic, static_cast<int>(c.vpd.mode)) << "the per-instance command picks the mode's dynamic combo";
        }
      EXPECT_TRUE(matched) << Cube(r)->name;
      cubemaps_used.insert(Cube(r)->name);
    }
    EXPECT_GE(prop_draws, 2) << (queued ? "queued" : "immediate");
    EXPECT_EQ(cubemaps_used.size(), 2u) << "props in the two rooms use the two rooms' cubemaps";
  }
}

TEST(SceneTrace, QueuedPlaybackGivesTheSameImageAndTrace) {
  auto immediate = test::OpenScene("props_room");
  auto queued = test::OpenScene("props_room", true);
  ASSERT_TRUE(immediate && queued);
  const RenderedView a = immediate->Render(test::SceneCamera(*immediate, "view_main"), std::nullopt, true);
  const RenderedView b = queued->Render(test::SceneCamera(*queued, "view_main"), std::nullopt, true);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].constants, b.trace[i].constants) << "draw " << i;
    EXPECT_EQ(a.trace[i].pixel_shader, b.trace[i].pixel_shader) << "draw " << i;
    EXPECT_EQ(a.trace[i].ps_dynamic, b.trace[i].ps_dynamic) << "draw " << i;
  }
  const ImageDifference diff = CompareImages(a.image, b.image, 1.0f / 255.0f);
  EXPECT_EQ(diff.failing_pixels, 0) << "max " << diff.max_error;
}

}  // namespace
}  // namespace p9

namespace p9 {
namespace {

TEST(SceneOutputs, AnalysisBuffersMarkTheReflectiveFloorWithItsPositionNormalAndSample) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  const Camera camera = test::SceneCamera(*renderer, "view_main");
  const Image position = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const Image normal = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldNormal).image;
  const Image origin = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
  const Image reflection = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kReflection).image;
  const glm::dvec3 sample = renderer->GetScene().Compiled().cubemaps.at(0).vpd.origin;
  int reflective = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      if (position.At(x, y)[3] < 0.5f) continue;
      ++reflective;
      ASSERT_NEAR(position.At(x, y)[2], 0.0f, 0.05f) << "the mirror floor is at z = 0";
      ASSERT_NEAR(normal.At(x, y)[2], 1.0f, 1e-3f);
      ASSERT_FLOAT_EQ(origin.At(x, y)[0], static_cast<float>(sample.x));
      ASSERT_GT(reflection.At(x, y)[3], 0.5f);
    }
  EXPECT_GT(reflective, camera.width * camera.height / 4) << "the floor fills the lower part of view_main";
  EXPECT_LT(position.At(camera.width / 2, 2)[3], 0.5f) << "the top rows show walls, which do not reflect";
}

// "Model only what the scene requires": the ps_3_0 loop bound (spec constant 1 = planes,
// 2 = triangles) is the sample's own count, also when convex runs on a concave volume's hull.
TEST(SceneTrace, LoopBoundsAreTheSamplesOwnGeometryCounts) {
  auto renderer = test::OpenScene("l_room");
  ASSERT_NE(renderer, nullptr);
  const LoadedCubemap& sample = renderer->GetScene().Compiled().cubemaps.at(0);
  ASSERT_EQ(sample.vpd.mode, ParallaxMode::kConcave);
  ASSERT_GT(sample.vpd.geometry_count, 0);
  ASSERT_GT(sample.vpd.hull_count, 3);
  auto bound = [](const DrawRecord& r, std::uint32_t id) -> std::optional<std::uint32_t> {
    for (const TracedSpecConstant& c : r.ps_spec_constants)
      if (c.id == id) return c.value;
    return std::nullopt;
  };
  for (const auto& [mode, id, want] : {std::tuple{ParallaxMode::kConcave, 2u, sample.vpd.geometry_count},
                                       std::tuple{ParallaxMode::kConvex, 1u, sample.vpd.hull_count}}) {
    const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "view_main"), mode, true);
    int reflective = 0;
    for (const DrawRecord& r : view.trace) {
      if (Cube(r) == nullptr) continue;
      ++reflective;
      EXPECT_EQ(bound(r, id), std::optional<std::uint32_t>(static_cast<std::uint32_t>(want))) << ParallaxModeName(mode) << " " << r.pixel_shader;
    }
    EXPECT_GE(reflective, 1) << ParallaxModeName(mode);
  }
}

}  // namespace
}  // namespace p9
