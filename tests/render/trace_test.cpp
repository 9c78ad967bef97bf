// Traces follow the data from the VMF to the constants: every reflective brush draw carries its
// sample's origin and unit-box rows (Mapbase's c21..c24); every prop gets its own cubemap and
// parallax data; queued playback gives the same image and trace; so does a warm cache against a
// cold one.
#include <algorithm>
#include <set>

#include "bitmap/imageio.h"
#include "engine/rendertrace.h"
#include "render_fixture.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

const TracedConstant* Constant(const DrawRecord& r, int reg) { return test::PixelConstant(r, reg); }
const TracedTexture* Cube(const DrawRecord& r) { return test::CubeTexture(r); }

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

std::string Values(const std::array<float, 4>& v) {
  return "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + ", " + std::to_string(v[3]) + ")";
}

// What differs between two records of one draw, for a failure message ("" when they are equal).
std::string Difference(const DrawRecord& a, const DrawRecord& b) {
  std::string out;
  if (a.constants.size() != b.constants.size()) out += " constants: " + std::to_string(a.constants.size()) + " vs " + std::to_string(b.constants.size());
  for (std::size_t k = 0; k < std::min(a.constants.size(), b.constants.size()); ++k)
    if (a.constants[k] != b.constants[k])
      out += " " + a.constants[k].stage + " " + a.constants[k].kind + " " + std::to_string(a.constants[k].reg) + " " + a.constants[k].name + " " +
             Values(a.constants[k].value) + " vs " + Values(b.constants[k].value) + ";";
  for (std::size_t k = 0; k < std::min(a.textures.size(), b.textures.size()); ++k)
    if (a.textures[k] != b.textures[k])
      out += " sampler " + a.textures[k].stage + " " + std::to_string(a.textures[k].sampler) + " " + a.textures[k].name + " vs " + b.textures[k].name + ";";
  if (out.empty() && a != b) out = " shaders, combos, shadow state or primitives";
  return out;
}

bool Mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& line : lines)
    if (line.find(what) != std::string::npos) return true;
  return false;
}

// "A trace is a function of the command": a view rendered by the process that compiled the map and
// built its cubemaps (cold: the device has just drawn every cubemap face) and by one that found the
// cache up to date (warm: the device has drawn nothing) gives the same trace and the same image. A
// register or sampler a view's draws declare but the view never wrote must not show what the
// cubemap draws left there.
TEST(SceneTrace, ColdAndWarmCachesGiveTheSameTraceAndImage) {
  for (const char* scene : {"box_room", "rotated_room", "hex_room", "l_room", "curved_corridor", "props_room"}) {
    for (bool queued : {false, true}) {
      const std::string what = std::string(scene) + (queued ? " queued" : " immediate");
      std::vector<std::string> cold_progress, warm_progress;
      RenderedView cold, warm;
      if (auto renderer = test::OpenScene(scene, queued, test::Cache::kFresh, &cold_progress)) {
        cold = renderer->Render(test::SceneCamera(*renderer, "view_main"), std::nullopt, true);
      }
      if (auto renderer = test::OpenScene(scene, queued, test::Cache::kReuse, &warm_progress)) {
        warm = renderer->Render(test::SceneCamera(*renderer, "view_main"), std::nullopt, true);
      }
      ASSERT_TRUE(Mentions(cold_progress, "building cubemaps")) << what << ": the first open builds the cubemaps";
      ASSERT_FALSE(Mentions(warm_progress, "building cubemaps")) << what << ": the second open finds the cache up to date";
      ASSERT_FALSE(cold.trace.empty()) << what;
      ASSERT_EQ(cold.trace.size(), warm.trace.size()) << what;
      ASSERT_EQ(cold.draws.size(), warm.draws.size()) << what;
      for (std::size_t i = 0; i < cold.trace.size(); ++i) {
        EXPECT_TRUE(cold.trace[i] == warm.trace[i]) << what << ": draw " << i << " (" << cold.draws[i].material << "), cold vs warm:"
                                                    << Difference(cold.trace[i], warm.trace[i]);
        EXPECT_EQ(cold.draws[i].material, warm.draws[i].material) << what << ": draw " << i;
      }
      EXPECT_EQ(RenderTraceJson(cold).dump(1), RenderTraceJson(warm).dump(1)) << what << ": the --trace file";
      const ImageDifference diff = CompareImages(cold.image, warm.image, 0.0f);
      EXPECT_FALSE(diff.size_mismatch) << what;
      EXPECT_EQ(diff.failing_pixels, 0) << what << ": max " << diff.max_error;
    }
  }
}

// One schema: each draw of the render trace is the shader API's record (DrawRecordJson) with the
// engine's fields (material, shader, entity) added after "draw", and nothing else changed.
TEST(SceneTrace, RenderTraceIsTheShaderApiTraceWithTheEngineFields) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "view_main"), std::nullopt, true);
  const nlohmann::ordered_json trace = RenderTraceJson(view);
  EXPECT_EQ(trace["version"], 2);
  EXPECT_EQ(trace["version"], TraceJson(view.trace)["version"]);
  ASSERT_EQ(trace["draws"].size(), view.trace.size());
  ASSERT_FALSE(view.trace.empty());
  bool floor = false;
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    nlohmann::ordered_json draw = trace["draws"][i];
    std::vector<std::string> keys;
    for (const auto& item : draw.items()) keys.push_back(item.key());
    ASSERT_GE(keys.size(), 4u);
    EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + 4), (std::vector<std::string>{"draw", "material", "shader", "entity"}));
    EXPECT_EQ(draw["draw"], i);
    EXPECT_EQ(draw["material"], view.draws[i].material);
    EXPECT_EQ(draw["shader"], view.draws[i].shader);
    EXPECT_EQ(draw["entity"]["classname"], view.draws[i].entity.classname);
    EXPECT_EQ(draw["entity"]["targetname"], view.draws[i].entity.targetname);
    EXPECT_EQ(draw["entity"]["id"], view.draws[i].entity.id);
    for (const char* engine_field : {"material", "shader", "entity"}) draw.erase(engine_field);
    EXPECT_EQ(draw, DrawRecordJson(view.trace[i])) << "draw " << i << ": the rest is the shader API's record, field for field";
    if (view.draws[i].material == "maps/box_room/parallax9/floor_mirror_-128_64_64") {
      floor = true;
      bool origin = false;
      for (const auto& c : draw["constants"])
        if (c["stage"] == "ps" && c["register"] == 21) origin = c["name"] == "g_EnvmapOrigin" && c["value"] == nlohmann::ordered_json::array({-128, 64, 64, 1});
      EXPECT_TRUE(origin) << "the mirror floor's c21 is its sample's origin";
    }
  }
  EXPECT_TRUE(floor);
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

namespace p9 {
namespace {

// What the device reports after Renderer::Open goes to the renderer's own list: the fixture's
// Diagnostics is gone by now (it lived only through the open), and writing to it was a
// use-after-scope that ASan catches.
TEST(RendererMessages, DeviceErrorsAfterTheOpenAreTheRenderersOwn) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  const std::size_t before = renderer->Messages().All().size();
  const float value[4] = {1, 2, 3, 4};
  renderer->Device().SetPixelShaderConstant(100000, value, 1);  // out of range: reported, ignored
  ASSERT_EQ(renderer->Messages().All().size(), before + 1);
  EXPECT_NE(renderer->Messages().All().back().message.find("SetPixelShaderConstant"), std::string::npos)
      << renderer->Messages().ToString();
}

}  // namespace
}  // namespace p9
