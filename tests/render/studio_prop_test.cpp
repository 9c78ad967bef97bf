// A studio model as a VMF's prop_dynamic, found through --game: the bundled props_room with its
// box prop's model replaced by the studio block (tests/bsp/bsp_studio_fixture.h) in a game folder
// of its own, searched after the bundled one. The prop must stand where its origin and yaw put it
// (worked out by hand), draw the skin its entity asks for, reflect the nearest sample through its
// per-instance data (c21 and the cube sampler in the trace) and be lit by the map's lights.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../bsp/bsp_studio_fixture.h"
#include "render_fixture.h"
#include "scratch_dir.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

std::unique_ptr<Renderer> OpenWithBlock(const std::filesystem::path& dir) {
  std::ifstream in(test::SourceDir() / "scenes" / "props_room.vmf");
  std::stringstream text;
  text << in.rdbuf();
  std::string vmf = text.str();
  const std::string box = "\"model\" \"models/parallax9/box.obj\"";
  const std::size_t at = vmf.find(box);
  EXPECT_NE(at, std::string::npos);
  vmf.replace(at, box.size(), "\"model\" \"models/p9/block.mdl\"");
  const std::size_t skin = vmf.find("\"skin\" \"0\"", at);
  vmf.replace(skin, 10, "\"skin\" \"1\"");
  std::ofstream(dir / "props_room_mdl.vmf") << vmf;
  const auto game = dir / "game";
  EXPECT_TRUE(test::WriteStudioFixtureFiles(game, test::kBlockModel, test::BlockFixture()));
  for (const auto& [name, vmt] : test::BlockMaterials()) {
    std::string text_ = vmt;  // the bundled game's prop texture instead of the BSP fixture's
    text_.replace(text_.find("dev/p9_white"), 12, "parallax9/prop_box");
    std::filesystem::create_directories((game / name).parent_path());
    std::ofstream(game / name) << text_;
  }
  RenderSetup setup;
  setup.input = dir / "props_room_mdl.vmf";
  setup.games = {test::SourceDir() / "scenes" / "game", game};
  setup.cache = dir / "cache";
  setup.cubemap_size = test::kTestCubemapSize;
  Diagnostics d;
  auto renderer = Renderer::Open(setup, d);
  EXPECT_NE(renderer, nullptr) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  return renderer;
}

TEST(StudioProp, AVmfPropDynamicDrawsTheMdlTurnedSkinnedLitAndReflecting) {
  const auto dir = test::ScratchDir("render_tests", "studio_prop");
  auto renderer = OpenWithBlock(dir);
  ASSERT_NE(renderer, nullptr);
  // Origin (160, 48, 0), yaw 30: model +X -> (cos 30, sin 30, 0), +Y -> (-sin 30, cos 30, 0); the
  // block's corners (0|32, 0|16) give x 160 - 8 .. 160 + 27.71, y 48 .. 48 + 16 + 13.86.
  const auto bounds = renderer->GetScene().PropBounds("box_prop");
  ASSERT_TRUE(bounds);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_NEAR(bounds->first.x, 160 - 16 * s, 1e-3);
  EXPECT_NEAR(bounds->second.x, 160 + 32 * c, 1e-3);
  EXPECT_NEAR(bounds->first.y, 48, 1e-3);
  EXPECT_NEAR(bounds->second.y, 48 + 32 * s + 16 * c, 1e-3);
  EXPECT_NEAR(bounds->first.z, 0, 1e-3);
  EXPECT_NEAR(bounds->second.z, 8, 1e-3);

  const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "view_box"), std::nullopt, true);
  int drawn = 0;
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    if (view.draws[i].entity.targetname != "box_prop") continue;
    ++drawn;
    EXPECT_EQ(view.draws[i].material, "models/p9/block_chrome") << "skin 1";
    EXPECT_EQ(view.draws[i].shader, "VertexLitGeneric");
    const TracedTexture* cube = test::CubeTexture(view.trace[i]);
    ASSERT_NE(cube, nullptr);
    // The lighting origin, the block's centre, is nearer the sample at (224, -64, 96) than (-224, 64, 96).
    EXPECT_NE(cube->name.find("c224_-64_96"), std::string::npos) << cube->name;
    const TracedConstant* origin = test::PixelConstant(view.trace[i], 21);
    ASSERT_NE(origin, nullptr);
    EXPECT_NEAR(origin->value[0], 224, 1e-3);
    EXPECT_NEAR(origin->value[1], -64, 1e-3);
    EXPECT_NEAR(origin->value[2], 96, 1e-3);
    double ambient = 0;  // c5..c10: the light cache's ambient cube
    for (int k = 0; k < 6; ++k)
      if (const TracedConstant* a = test::PixelConstant(view.trace[i], 5 + k)) ambient += a->value[0] + a->value[1] + a->value[2];
    EXPECT_GT(ambient, 0) << "lit by the map's light_environment ambient";
  }
  EXPECT_EQ(drawn, 1) << "one mesh, one draw";
}

}  // namespace
}  // namespace p9
