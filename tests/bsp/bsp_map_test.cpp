// A BSP as VBSP and buildcubemaps leave it, end to end: read (every header variant), its pakfile's
// patched materials and baked cubemaps, placeholders, rendered with the trace's c21..c24 equal to
// the patched VMT's Mapbase keys and the cube sampler bound to the pakfile's VTF, HDR chosen,
// --rebuild-cubemaps, and located messages for broken pakfile content. The expected values are
// the fixture's own literals (bsp_fixture.h), not what any reader computed.
#include <gtest/gtest.h>

#include <fstream>

#include "bsp_fixture.h"
#include "bsp_render.h"
#include "engine/bspmap.h"
#include "engine/renderer.h"
#include "scratch_dir.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

const TracedConstant* Constant(const DrawRecord& r, int reg) { return test::PixelConstant(r, reg); }
const TracedTexture* Cube(const DrawRecord& r) { return test::CubeTexture(r); }

TEST(BspMap, ReadsEveryHeaderVariantWithItsPakfile) {
  struct Variant {
    int version;
    bool l4d2, lzma;
  };
  for (const Variant v : {Variant{19, false, false}, Variant{20, false, false}, Variant{21, false, true}, Variant{21, true, true}}) {
    test::BspFixtureOptions o;
    o.version = v.version, o.l4d2_header = v.l4d2, o.lzma = v.lzma;
    const std::string what = "v" + std::to_string(v.version) + (v.l4d2 ? " l4d2" : "") + (v.lzma ? " lzma" : "");
    const auto dir = test::ScratchDir("bsp_tests", "variant_" + std::to_string(v.version) + (v.l4d2 ? "l4d2" : "") + (v.lzma ? "lzma" : ""));
    const test::BspFixture fx = test::WriteBspFixture(dir, o);
    Diagnostics d;
    const auto map = ReadBspMap(fx.bsp, d);
    ASSERT_TRUE(map.has_value()) << what << d.ToString();
    EXPECT_FALSE(d.HasErrors()) << what << d.ToString();
    EXPECT_EQ(map->file.version, v.version) << what;
    EXPECT_EQ(map->file.l4d2_header, v.l4d2) << what;
    EXPECT_EQ(map->file.faces.size(), 6u) << what;
    EXPECT_EQ(map->faces.size(), 6u) << what << ": five walls and the displaced ceiling";
    EXPECT_EQ(map->file.dispinfo.size(), 1u) << what;
    ASSERT_EQ(map->cubemaps.size(), 1u) << what;
    const BspCubemapSample& c = map->cubemaps[0];
    EXPECT_EQ(c.origin, glm::ivec3(0, 0, 64)) << what;
    EXPECT_EQ(c.size, test::kFixtureCubemapPixels) << what << ": dcubemapsample_t size 5 is 1 << 4 pixels";
    EXPECT_EQ(c.texture, fx.cubemap) << what;
    EXPECT_TRUE(c.has_ldr && c.has_hdr && c.built) << what;
    ASSERT_EQ(map->materials.size(), 1u) << what;
    const BspPatchedMaterial& m = map->materials[0];
    EXPECT_EQ(m.name, fx.floor_material) << what;
    EXPECT_EQ(m.include, "materials/dev/p9_floor.vmt") << what;
    EXPECT_EQ(m.Param("$envmap"), fx.cubemap) << what;
    EXPECT_EQ(m.Param("$envmapparallaxobb1"), test::kFixtureObbRows[0]) << what << ": kept as written";
    EXPECT_EQ(m.Param("$EnvMapOrigin"), test::kFixtureEnvmapOrigin) << what << ": keys match case-insensitively";
    EXPECT_EQ(map->pakfile->Names().size(), 3u) << what;
  }
}

// A renamed .bsp keeps its patches and cubemaps: the maps/<name>/ they use comes from the texdata
// names the compile wrote (maps/p9_box/dev/p9_floor_0_0_64), not from the file's new stem.
TEST(BspMap, ARenamedFileKeepsItsPatchesAndCubemapsByTheTexdataNames) {
  const auto dir = test::ScratchDir("bsp_tests", "renamed");
  const test::BspFixture fx = test::WriteBspFixture(dir);
  const auto renamed = dir / "Renamed Copy.bsp";
  std::filesystem::rename(fx.bsp, renamed);
  Diagnostics d;
  const auto map = ReadBspMap(renamed, d);
  ASSERT_TRUE(map.has_value()) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_EQ(map->name, "p9_box");
  ASSERT_EQ(map->materials.size(), 1u) << "the patch is found under maps/p9_box/";
  EXPECT_EQ(map->materials[0].name, fx.floor_material);
  ASSERT_EQ(map->cubemaps.size(), 1u);
  EXPECT_EQ(map->cubemaps[0].texture, "maps/p9_box/c0_0_64");
  EXPECT_TRUE(map->cubemaps[0].has_ldr && map->cubemaps[0].has_hdr && map->cubemaps[0].built);
  EXPECT_EQ(SampleMaterial(*map, map->cubemaps[0]), &map->materials[0]);
}

TEST(BspMap, BlackBakedCubemapsArePlaceholdersNamedByTexture) {
  test::BspFixtureOptions o;
  o.placeholder = true;
  const test::BspFixture fx = test::WriteBspFixture(test::ScratchDir("bsp_tests", "placeholder"), o);
  Diagnostics d;
  const auto map = ReadBspMap(fx.bsp, d);
  ASSERT_TRUE(map.has_value()) << d.ToString();
  EXPECT_FALSE(map->cubemaps.at(0).built);
  EXPECT_EQ(PlaceholderCubemaps(*map), std::vector<std::string>{fx.cubemap});
  const test::BspFixture built = test::WriteBspFixture(test::ScratchDir("bsp_tests", "built"));
  const auto built_map = ReadBspMap(built.bsp, d);
  ASSERT_TRUE(built_map.has_value());
  EXPECT_TRUE(PlaceholderCubemaps(*built_map).empty());
}

Camera FixtureCamera(Renderer& r) {
  Diagnostics d;
  std::optional<Camera> camera = CameraFromEntity(r.GetScene().Map(), "view_main", d);
  EXPECT_TRUE(camera.has_value()) << d.ToString();
  Camera c = camera.value_or(Camera{});
  c.width = 64, c.height = 48;
  return c;
}

TEST(BspMap, RendersWithThePatchedMaterialsKeysAndThePakfilesHdrCubemap) {
  const auto dir = test::ScratchDir("bsp_tests", "render");
  const test::BspFixture fx = test::WriteBspFixture(dir);
  Diagnostics d;
  auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_NE(d.ToString().find("wood_crate001a.mdl' (2 props) is not drawn"), std::string::npos) << d.ToString();
  const RenderedView view = renderer->Render(FixtureCamera(*renderer), std::nullopt, true);
  int reflective = 0, floor_combo = -1;
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    const DrawRecord& r = view.trace[i];
    if (view.draws[i].material != fx.floor_material) continue;
    ++reflective;
    ASSERT_NE(Cube(r), nullptr);
    EXPECT_EQ(Cube(r)->name, fx.cubemap);
    const float want[4][4] = {{0, 0, 64, 1}, {1.0f / 512, 0, 0, 0.5f}, {0, 1.0f / 512, 0, 0.5f}, {0, 0, 1.0f / 256, 0}};
    for (int reg = 21; reg <= 24; ++reg) {
      const TracedConstant* c = Constant(r, reg);
      ASSERT_NE(c, nullptr) << "c" << reg;
      for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(c->value[static_cast<std::size_t>(k)], want[reg - 21][k]) << "c" << reg << "[" << k << "]";
    }
    floor_combo = r.ps_static;
  }
  EXPECT_EQ(reflective, 1) << "the floor";
  // Mapbase's keys select the OBB static combo: forcing the OBB mode changes nothing, forcing none does.
  for (const auto& [mode, same] : {std::pair{ParallaxMode::kObb, true}, std::pair{ParallaxMode::kNone, false}}) {
    const RenderedView forced = renderer->Render(FixtureCamera(*renderer), mode, true);
    for (std::size_t i = 0; i < forced.trace.size(); ++i) {
      if (forced.draws[i].material != fx.floor_material) continue;
      EXPECT_EQ(forced.trace[i].ps_static == floor_combo, same) << ParallaxModeName(mode);
    }
  }
  // The reflection buffer holds the cubemap's colour where the floor reflects: the HDR file's.
  const RenderedView reflection = renderer->Render(FixtureCamera(*renderer), std::nullopt, false, nullptr, RenderOutput::kReflection);
  int seen = 0;
  for (int y = 0; y < reflection.image.height; ++y)
    for (int x = 0; x < reflection.image.width; ++x) {
      const float* p = reflection.image.At(x, y);
      if (p[3] < 1.0f) continue;
      ++seen;
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[k], test::kFixtureHdrColour[k], 0.01f) << "pixel " << x << "," << y << " channel " << k;
    }
  EXPECT_GT(seen, 100) << "floor pixels reflect";
}

TEST(BspMap, RebuildCubemapsReplacesBlackPlaceholdersWithParallax9sOwn) {
  const auto dir = test::ScratchDir("bsp_tests", "rebuild");
  test::BspFixtureOptions o;
  o.placeholder = true;
  const test::BspFixture fx = test::WriteBspFixture(dir, o);
  for (bool rebuild : {false, true}) {
    RenderSetup setup = test::FixtureSetup(fx, dir / "cache");
    setup.rebuild_cubemaps = rebuild;
    setup.cubemap_size = 16;
    Diagnostics d;
    auto renderer = Renderer::Open(setup, d);
    ASSERT_NE(renderer, nullptr) << d.ToString();
    EXPECT_EQ(d.ToString().find("black placeholders") != std::string::npos, !rebuild) << d.ToString();
    const RenderedView reflection = renderer->Render(FixtureCamera(*renderer), std::nullopt, false, nullptr, RenderOutput::kReflection);
    double sum = 0;
    int seen = 0;
    for (int y = 0; y < reflection.image.height; ++y)
      for (int x = 0; x < reflection.image.width; ++x)
        if (const float* p = reflection.image.At(x, y); p[3] >= 1.0f) sum += p[0] + p[1] + p[2], ++seen;
    ASSERT_GT(seen, 100);
    if (rebuild)
      EXPECT_GT(sum / seen, 0.01) << "the rebuilt cubemap sees the lit room";
    else
      EXPECT_LT(sum / seen, 1e-4) << "the placeholder is black";
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "cache" / "cubemaps" / "c0_0_64.exr"));
}

TEST(BspMap, BrokenPakfileContentGetsLocatedMessages) {
  const auto dir = test::ScratchDir("bsp_tests", "broken");
  test::BspFixtureOptions o;
  const test::BspFixture fx = test::WriteBspFixture(dir, o);
  // Rewrite the map with a pakfile whose cubemap VTF is truncated and whose OBB row is not 4 numbers.
  Diagnostics d;
  auto file = ReadBspFile(fx.bsp, d);
  ASSERT_TRUE(file.has_value());
  const std::vector<std::byte> vtf = test::CubemapVtf(false, false);
  const std::vector<std::byte> cut(vtf.begin(), vtf.begin() + 100);
  std::string patch = test::FixtureFloorPatch(o);
  patch.replace(patch.find(test::kFixtureObbRows[1]), std::string(test::kFixtureObbRows[1]).size(), "[0 nan 0]");
  const std::vector<std::byte> vmt = test::ToBytes(patch);
  const std::vector<ZipInput> pak = {{"materials/maps/p9_box/c0_0_64.vtf", cut}, {"materials/" + fx.floor_material + ".vmt", vmt}};
  ASSERT_EQ(BuildZip(pak, ZipCompression::kStore, file->pakfile), "");
  const std::vector<std::byte> bytes = WriteBsp(*file);
  std::ofstream(fx.bsp, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  Diagnostics read;
  const auto map = ReadBspMap(fx.bsp, read);
  ASSERT_TRUE(map.has_value()) << read.ToString();
  EXPECT_NE(read.ToString().find("pakfile materials/maps/p9_box/c0_0_64.vtf"), std::string::npos) << read.ToString();
  auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), read);
  ASSERT_NE(renderer, nullptr) << read.ToString();
  EXPECT_NE(read.ToString().find("\"$envmapparallaxobb2\" '[0 nan 0]' is not four numbers"), std::string::npos) << read.ToString();
  // An unreadable pakfile names the lump.
  file->pakfile = test::ToBytes("PK\x03\x04 not a zip");
  const std::vector<std::byte> bad = WriteBsp(*file);
  std::ofstream(fx.bsp, std::ios::binary).write(reinterpret_cast<const char*>(bad.data()), static_cast<std::streamsize>(bad.size()));
  Diagnostics zip;
  EXPECT_TRUE(ReadBspMap(fx.bsp, zip).has_value());
  EXPECT_NE(zip.ToString().find("pakfile (lump 40)"), std::string::npos) << zip.ToString();
}

}  // namespace
}  // namespace p9
