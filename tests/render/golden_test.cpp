// Golden images of every bundled scene in its own mode and without correction, and of the default
// scene in every mode its volume allows. Tolerance: 4/255 per channel on all but 0.5% of the pixels
// (llvmpipe's rasterisation is deterministic for one Mesa build, but its vector width follows the
// CPU). On failure the actual image and an 8x diff go to build/test-output/golden/render/;
// P9_UPDATE_GOLDEN=1 (scripts/rebaseline) rewrites the goldens instead.
#include <algorithm>
#include <cctype>

#include "bitmap/contactsheet.h"
#include "bitmap/imageio.h"
#include "render_fixture.h"

namespace p9 {
namespace {

constexpr float kTolerance = 4.0f / 255.0f;
constexpr double kFailingFraction = 0.005;

// Goldens are 8-bit PNGs of what `parallax9 render` writes: the linear render through the output
// transform (DisplayEncode: clamped, sRGB-encoded; docs/output.md).
void CheckGolden(const std::string& name, const Image& rendered) {
  const Image image = DisplayEncode(rendered);
  const auto golden = test::SourceDir() / "tests" / "golden" / "render" / (name + ".png");
  if (std::getenv("P9_UPDATE_GOLDEN") != nullptr) {
    ASSERT_EQ(WriteImageFile(golden.string(), image), "");
    return;
  }
  Image expected;
  ASSERT_EQ(ReadImageFile(golden.string(), expected), "") << "missing golden " << golden << "; run scripts/rebaseline";
  const ImageDifference diff = CompareImages(image, expected, kTolerance);
  const double allowed = kFailingFraction * image.width * image.height;
  if (diff.size_mismatch || diff.failing_pixels > allowed) {
    const auto out = test::BinaryDir() / "test-output" / "golden" / "render";
    EXPECT_EQ(WriteImageFile((out / (name + ".actual.png")).string(), image), "");
    EXPECT_EQ(WriteImageFile((out / (name + ".diff.png")).string(), DifferenceImage(image, expected)), "");
    ADD_FAILURE() << name << ": " << diff.failing_pixels << " pixels differ by more than " << kTolerance << " (max " << diff.max_error
                  << "); actual and diff written to " << out;
  }
}

struct SceneCase {
  const char* scene;
  const char* camera;
  std::vector<std::optional<ParallaxMode>> modes;  // nullopt: each sample's own
};

class SceneGoldenTest : public ::testing::TestWithParam<SceneCase> {};

TEST_P(SceneGoldenTest, MatchesGoldenImages) {
  const SceneCase& c = GetParam();
  auto renderer = test::OpenScene(c.scene);
  ASSERT_NE(renderer, nullptr);
  for (const auto& mode : c.modes) {
    const RenderedView view = renderer->Render(test::SceneCamera(*renderer, c.camera), mode, false);
    CheckGolden(std::string(c.scene) + "_" + (mode ? std::string(ParallaxModeName(*mode)) : "auto"), view.image);
  }
}

const auto kAuto = std::optional<ParallaxMode>{};
const auto kNone = std::optional<ParallaxMode>{ParallaxMode::kNone};
INSTANTIATE_TEST_SUITE_P(
    Scenes, SceneGoldenTest,
    ::testing::Values(SceneCase{"box_room", "view_main", {kAuto, kNone, ParallaxMode::kSphere, ParallaxMode::kObb}},
                      SceneCase{"rotated_room", "view_main", {kAuto, kNone}}, SceneCase{"hex_room", "view_main", {kAuto, kNone}},
                      SceneCase{"l_room", "view_main", {kAuto, kNone}}, SceneCase{"curved_corridor", "view_main", {kAuto, kNone}},
                      SceneCase{"props_room", "view_main", {kAuto, kNone}}, SceneCase{"materials_room", "view_main", {kAuto, kNone}}),
    [](const auto& param_info) { return std::string(param_info.param.scene); });

// materials_room's labelled sheet (docs/stdshaders.md "Envmap masks" shows it): its two views
// with correction and the main view without, compared as an 8-bit PNG like the goldens above.
TEST(MaterialsRoomSheet, MatchesTheGoldenSheet) {
  auto renderer = test::OpenScene("materials_room");
  ASSERT_NE(renderer, nullptr);
  auto view = [&](const char* camera, std::optional<ParallaxMode> mode) {
    return DisplayEncode(renderer->Render(test::SceneCamera(*renderer, camera), mode, false).image);
  };
  // The mound (north-west corner) from (-40 0 110), looking at (-160 128 8): no camera entity shows it close.
  auto mound = [&] {
    Camera c = test::SceneCamera(*renderer, "view_main");
    c.origin = {-40, 0, 110};
    c.angles = {30.2, 133.2, 0};
    return DisplayEncode(renderer->Render(c, std::nullopt, false).image);
  };
  ContactSheetLayout layout;
  layout.title = "materials_room: reflections shaped by the material (LightmappedGeneric floor quadrants, VertexLitGeneric sphere, WorldVertexTransition mound)";
  layout.columns = 3;
  layout.text_px = 12;
  layout.panels = {{view("view_main", std::nullopt), {"view_main, aabb correction"}},
                   {view("view_main", ParallaxMode::kNone), {"view_main, no correction"}},
                   {view("view_grazing", std::nullopt), {"view_grazing: fresnel (NE, far right) rises towards grazing"}},
                   {mound(), {"the WorldVertexTransition mound from above the room's centre"}}};
  layout.key.title = "Floor quadrants (view_main: south at the bottom)";
  layout.key.lines = {"SW (front left): $envmapmask, black grout does not reflect",
                      "SE (front right): $basealphaenvmapmask, painted patches (alpha 255) do not reflect, bare metal does",
                      "NE (back right): $fresnelreflection .1: weak at normal incidence, strong at grazing",
                      "NW (back left): $envmapcontrast .5, $envmapsaturation 0: a grey, darker reflection",
                      "sphere: VertexLitGeneric $envmapmask at the base uv: stripes",
                      "west wall (left): $bumpmap ripples bend its reflection",
                      "NW corner mound: WorldVertexTransition, grass (alpha 0, by the walls) to rock (alpha 255) along its diagonal"};
  const ContactSheet sheet = RenderContactSheet(layout);
  ASSERT_EQ(sheet.error, "");
  const auto golden = test::SourceDir() / "tests" / "golden" / "sheets" / "materials_room.png";
  if (std::getenv("P9_UPDATE_GOLDEN") != nullptr) {
    ASSERT_EQ(WriteImageFile(golden.string(), sheet.image), "");
    return;
  }
  Image expected, stored;
  ASSERT_EQ(ReadImageFile(golden.string(), expected), "") << "missing golden " << golden << "; run scripts/rebaseline";
  const auto out = test::BinaryDir() / "test-output" / "golden" / "sheets";
  ASSERT_EQ(WriteImageFile((out / "materials_room.actual.png").string(), sheet.image), "");
  ASSERT_EQ(ReadImageFile((out / "materials_room.actual.png").string(), stored), "");
  const ImageDifference diff = CompareImages(stored, expected, kTolerance);
  EXPECT_FALSE(diff.size_mismatch);
  EXPECT_LE(diff.failing_pixels, kFailingFraction * stored.width * stored.height) << "max " << diff.max_error << "; actual in " << out;
}

TEST(SceneRender, CorrectionChangesTheReflectionAndOnlyTheReflection) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  const Camera camera = test::SceneCamera(*renderer, "view_main");
  const Image corrected = renderer->Render(camera, std::nullopt, false).image;
  const Image none = renderer->Render(camera, ParallaxMode::kNone, false).image;
  const ImageDifference diff = CompareImages(corrected, none, kTolerance);
  EXPECT_GT(diff.failing_pixels, camera.width * camera.height / 20) << "the floor's reflection must move with correction";
  // The top rows show walls, which reflect nothing: identical.
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < camera.width; ++x)
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(corrected.At(x, y)[ch], none.At(x, y)[ch], kTolerance) << x << "," << y;
}

// World batches wholly outside the view frustum are not drawn (Source's R_CullBox); the goldens
// above show the picture is unchanged. view_main looks down at the floor, so the ceiling is
// behind the frustum's top plane; looking up brings it back.
TEST(SceneRender, BatchesOutsideTheViewFrustumAreNotDrawn) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  Camera camera = test::SceneCamera(*renderer, "view_main");
  auto drawn = [&](const Camera& c) {
    std::vector<std::string> materials;
    for (const SceneDraw& d : renderer->Render(c, std::nullopt, false).draws) materials.push_back(d.material);
    return materials;
  };
  auto has_ceiling = [](const std::vector<std::string>& materials) {
    return std::any_of(materials.begin(), materials.end(), [](std::string m) {
      std::transform(m.begin(), m.end(), m.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      return m.find("ceiling") != std::string::npos;
    });
  };
  const std::vector<std::string> down = drawn(camera);
  EXPECT_FALSE(has_ceiling(down)) << down.size() << " draws";
  EXPECT_EQ(down.size(), 5u);  // the floor and four walls
  camera.angles.x = -45;       // looking up
  EXPECT_TRUE(has_ceiling(drawn(camera)));
}

}  // namespace
}  // namespace p9
