// The compile step end to end: face assignment, patched materials, the geometry texture, staged
// outputs, and map load reading it all back into CCubemapTextures.
#include "vbsp/mapcompile.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/mapload.h"
#include "engine/renderer.h"
#include "map_builders.h"
#include "filesystem/filesystem.h"
#include "materialsystem/vmt.h"

namespace p9 {

// Failure messages show a VPD as its file's text.
void PrintTo(const VpdData& vpd, std::ostream* os);
void PrintTo(const VpdData& vpd, std::ostream* os) { *os << "\n" << VpdText(vpd); }

namespace {

using test::Box;

std::filesystem::path TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "mapcompile_tests" / info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

CompiledBrush Compiled(const VmfSolid& solid, const std::string& classname = "worldspawn") {
  Diagnostics d;
  CompiledBrush b;
  EXPECT_TRUE(BuildBrush(solid, {1, classname, ""}, "t.vmf", d, b)) << d.ToString();
  return b;
}

CubemapSample Sample(glm::dvec3 origin, std::vector<int> sides = {}) {
  CubemapSample s;
  s.origin = origin;
  s.sides = std::move(sides);
  return s;
}

// A floor slab (sides 1..6) under two samples; its top (side 1) faces them, its bottom (2) does not.
TEST(FaceCubemaps, NearestSampleInFrontThenNearestThenForcedSides) {
  const std::vector<CompiledBrush> brushes = {Compiled(Box(1, {-200, -10, -10}, {200, 10, 0}))};
  const std::vector<CubemapSample> samples = {Sample({-150, 0, 48}), Sample({300, 0, -400})};
  const auto faces = AssignFaceCubemaps(brushes, samples);
  ASSERT_EQ(faces.size(), 6u);
  auto of = [&](int side) {
    for (const FaceCubemap& f : faces)
      if (f.side_id == side) return f.sample;
    return -2;
  };
  EXPECT_EQ(of(1), 0) << "the top face: only sample 0 is above it, although sample 1 is nearer its centre's x";
  EXPECT_EQ(of(2), 1) << "the bottom face: only sample 1 is below it";
  EXPECT_EQ(of(4), 1) << "+x face (x = 200): only sample 1 (x = 300) is in front, although sample 0 is nearer";
  EXPECT_EQ(of(3), 0) << "-x face (x = -200): no sample in front, so the nearest";

  const std::vector<CubemapSample> forced = {Sample({-150, 0, 48}), Sample({300, 0, -400}, {1})};
  EXPECT_EQ(AssignFaceCubemaps(brushes, forced)[0].sample, 1) << "a sample's sides list wins";
  EXPECT_TRUE(AssignFaceCubemaps(brushes, {}).empty());

  const std::vector<CompiledBrush> triggers = {Compiled(Box(1, {0, 0, 0}, {8, 8, 8}), "trigger_multiple"),
                                               Compiled(Box(2, {0, 0, 0}, {8, 8, 8}, test::Identity, "tools/toolsnodraw"))};
  EXPECT_TRUE(AssignFaceCubemaps(triggers, samples).empty()) << "trigger brushes and tool faces are not drawn";
}

TEST(FaceCubemaps, PatchedNamesAndTextFollowVbspAndMapbase) {
  EXPECT_EQ(PatchedMaterialName("room", "DEV\\Dev_Shiny", {10.7, -3.2, 48}), "maps/room/dev/dev_shiny_10_-3_48");
  VpdData vpd;
  vpd.name = "c0_0_48";
  vpd.origin = {0.4, 0, 48.9};
  vpd.mode = ParallaxMode::kObb;
  vpd.obb_rows = {glm::dvec4(0.5, 0, 0, 0.25), glm::dvec4(0, 0.125, 0, 0.5), glm::dvec4(0, 0, 1.0 / 96, 0)};
  const std::string text = PatchedMaterialText("dev/shiny", "room", vpd);
  EXPECT_NE(text.find("\"include\" \"materials/dev/shiny.vmt\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"$envmap\" \"maps/room/c0_0_48\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"$envmapparallax\" \"1\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"$envmapparallaxobb1\" \"[0.5 0 0 0.25]\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"$envmapparallaxobb3\" \"[0 0 0.010416666"), std::string::npos) << text;
  EXPECT_NE(text.find("\"$envmaporigin\" \"[0 0 48]\""), std::string::npos) << text;
  vpd.mode = ParallaxMode::kNone;
  EXPECT_EQ(PatchedMaterialText("dev/shiny", "room", vpd).find("$envmapparallax"), std::string::npos) << "no correction: only $envmap";
}

// A room: floor (reflective), a matte wall, a face with a missing material; one box volume.
VmfMap RoomMap() {
  VmfMap map = test::EmptyMap("room.vmf");
  map.world.solids.push_back(Box(1, {-128, -64, -16}, {128, 64, 0}, test::Identity, "DEV/DEV_SHINY", 1));
  map.world.solids.push_back(Box(2, {128, -64, 0}, {144, 64, 96}, test::Identity, "dev/matte", 11));
  map.world.solids.push_back(Box(3, {-144, -64, 0}, {-128, 64, 96}, test::Identity, "dev/not_installed", 21));
  test::AddVolume(map, 30, "room", {Box(31, {-128, -64, 0}, {128, 64, 96}, test::Identity, "tools/toolstrigger", 31)});
  test::AddCubemap(map, 40, {{"origin", "0 0 48"}, {"parallaxobb", "room"}});
  return map;
}

std::filesystem::path RoomGame(const std::filesystem::path& dir) {
  const auto game = dir / "game";
  WriteText(game / "materials/dev/dev_shiny.vmt", "LightmappedGeneric { $basetexture dev/dev_shiny $envmap env_cubemap }");
  WriteText(game / "materials/dev/matte.vmt", "LightmappedGeneric { $basetexture dev/matte }");
  return game;
}

TEST(MapCompile, PatchedMaterialsOnlyForEnvCubemapFacesWithOneWarningPerMissingMaterial) {
  const auto dir = TestDir();
  const auto game = RoomGame(dir);
  Diagnostics d;
  const CompiledMap compiled = CompileMap(RoomMap(), {{game}}, d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(compiled.samples.size(), 1u);
  EXPECT_EQ(compiled.samples[0].mode, ParallaxMode::kAabb);
  ASSERT_EQ(compiled.materials.size(), 1u);
  EXPECT_EQ(compiled.materials[0].name, "maps/room/dev/dev_shiny_0_0_48");
  EXPECT_EQ(compiled.side_materials.size(), 6u) << "every drawn face of the shiny floor";
  std::size_t missing_warnings = 0;
  for (const Diagnostic& w : d.All()) missing_warnings += w.message.find("dev/not_installed") != std::string::npos ? 1u : 0u;
  EXPECT_EQ(missing_warnings, 1u) << d.ToString();

  const auto out = dir / "out";
  ASSERT_EQ(WriteCompiledMap(compiled, out), "");
  // The patched material resolves through the output folder and the game, like a mod over a game.
  Diagnostics vmt_d;
  FileSystem files;
  ASSERT_EQ(files.AddDirectory(out), "");
  ASSERT_EQ(files.AddDirectory(game), "");
  const auto vmt = LoadVmt("maps/room/dev/dev_shiny_0_0_48", FileSystemVmtReader(files), vmt_d);
  ASSERT_TRUE(vmt) << vmt_d.ToString();
  EXPECT_EQ(vmt->Find("$basetexture").value_or(""), "dev/dev_shiny");
  EXPECT_EQ(vmt->Find("$envmap").value_or(""), "maps/room/c0_0_48");
  EXPECT_EQ(vmt->Find("$envmapparallax").value_or(""), "1");
  EXPECT_EQ(vmt->Find("$envmaporigin").value_or(""), "[0 0 48]");
  EXPECT_EQ(vmt->Find("$envmapparallaxobb1").value_or(""), "[0.00390625 0 0 0.5]");  // x: -128..128 -> 0..1
}

// Five samples, one per mode that needs data: aabb, obb, convex, concave, and none.
VmfMap EveryModeMap() {
  VmfMap map = test::EmptyMap("modes.vmf");
  test::AddVolume(map, 10, "box", {Box(11, {-64, -64, 0}, {64, 64, 64})});
  test::AddVolume(map, 20, "hall", {Box(21, {0, 0, 0}, {200, 100, 50}, test::Rotate30)});
  VmfSolid cut = Box(31, {1000, 0, 0}, {1016, 16, 16});
  VmfSide corner;
  corner.id = 7;
  corner.points = {glm::dvec3(1016, 16, 8), glm::dvec3(1016, 8, 16), glm::dvec3(1008, 16, 16)};
  corner.material = "x";
  cut.sides.push_back(corner);
  test::AddVolume(map, 30, "corner", {cut});
  test::AddVolume(map, 40, "ell", {Box(41, {2000, 0, 0}, {2064, 16, 16}), Box(42, {2000, 16, 0}, {2016, 64, 16})});
  test::AddCubemap(map, 50, {{"origin", "0 0 32"}, {"parallaxobb", "box"}, {"influence", "volume"}, {"priority", "2"}});
  test::AddCubemap(map, 51, {{"origin", "150 20 25"}, {"target", "hall"}, {"applyto", "3"}});
  test::AddCubemap(map, 52, {{"origin", "1004 4 4"}, {"parallaxobb", "corner"}});
  test::AddCubemap(map, 53, {{"origin", "2008 8 8"}, {"parallaxobb", "ell"}, {"influence", "sphere"}, {"influenceradius", "40"}, {"requireinside", "1"}});
  test::AddCubemap(map, 54, {{"origin", "-3000 0 0"}});
  return map;
}

TEST(MapCompile, CompileThenLoadGivesEverySampleItsDataInACubemapTexture) {
  const auto dir = TestDir();
  Diagnostics d;
  const CompiledMap compiled = CompileMap(EveryModeMap(), {}, d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(compiled.vpds.size(), 5u);
  const ParallaxMode expected[] = {ParallaxMode::kAabb, ParallaxMode::kObb, ParallaxMode::kConvex, ParallaxMode::kConcave, ParallaxMode::kNone};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(compiled.vpds[i].mode, expected[i]) << i;
  EXPECT_EQ(compiled.vpds[2].geometry_row, 0);
  EXPECT_EQ(compiled.vpds[3].geometry_row, 1);
  EXPECT_EQ(compiled.vpds[0].geometry_row, -1);
  EXPECT_EQ(compiled.vpds[3].hull_row, 2) << "the concave volume's convex hull follows the samples' own rows";
  for (std::size_t i : {0u, 1u, 2u, 4u}) EXPECT_EQ(compiled.vpds[i].hull_row, -1) << i;
  EXPECT_EQ(compiled.geometry.rows, 3);

  const auto out = dir / "out";
  std::vector<std::string> written;
  ASSERT_EQ(WriteCompiledMap(compiled, out, [&](const std::string& f) { written.push_back(f); }), "");
  EXPECT_EQ(written.size(), 5u + 1u + 1u) << "5 VPDs, the geometry texture and the manifest";
  EXPECT_TRUE(std::filesystem::exists(out / "cubemaps" / "c150_20_25.vpd"));
  EXPECT_TRUE(std::filesystem::exists(out / "cubemaps" / "geometry.exr"));

  auto api = CreateShaderAPIOSMesa();
  auto materials = CreateMaterialSystem(*api);
  materials->SetWarningHandler([](std::string_view) {});  // the cubemap faces are not built yet
  Diagnostics load_d;
  const std::optional<LoadedMap> loaded = LoadCompiledMap(out, "modes", *materials, load_d);
  ASSERT_TRUE(loaded) << load_d.ToString();
  ASSERT_EQ(loaded->cubemaps.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const LoadedCubemap& c = loaded->cubemaps[i];
    EXPECT_EQ(c.vpd, compiled.vpds[i]) << "sample " << i << " differs after the round trip";
    ASSERT_NE(c.cubemap, nullptr) << i;
    EXPECT_EQ(std::string(c.texture->GetName()), "maps/modes/" + compiled.vpds[i].name);
    const CubemapParallaxParams want = ParallaxParamsFromVpd(compiled.vpds[i]);
    const CubemapParallaxParams& got = c.cubemap->GetParallaxParams();
    EXPECT_EQ(got.origin, want.origin) << i;
    EXPECT_EQ(got.mode, compiled.vpds[i].mode) << i;
    EXPECT_EQ(got.obb, want.obb) << i;
    EXPECT_EQ(got.geometry_row, compiled.vpds[i].geometry_row) << i;
    EXPECT_EQ(got.apply_to, static_cast<std::uint32_t>(compiled.vpds[i].apply_to)) << i;
    EXPECT_EQ(got.influence, want.influence) << i;
    EXPECT_EQ(got.require_inside, compiled.vpds[i].require_inside) << i;
  }
  const ICubemapTexture& box = *loaded->cubemaps[0].cubemap;
  EXPECT_TRUE(box.IsPointInPriorityVolume({60, -60, 1})) << "influence = the box volume";
  EXPECT_FALSE(box.IsPointInPriorityVolume({70, 0, 32}));
  const ICubemapTexture& ell = *loaded->cubemaps[3].cubemap;
  EXPECT_FALSE(ell.MayApplyAt({2008 + 41, 8, 8})) << "require-inside, outside the 40-unit sphere";
  EXPECT_TRUE(ell.MayApplyAt({2008 + 39, 8, 8}));
  EXPECT_TRUE(loaded->cubemaps[1].cubemap->AppliesTo(CUBEMAP_APPLY_STATIC_PROPS));
  EXPECT_FALSE(loaded->cubemaps[1].cubemap->AppliesTo(CUBEMAP_APPLY_DYNAMIC_PROPS));
  ASSERT_TRUE(loaded->geometry.has_value());
  EXPECT_EQ(loaded->geometry->texels, compiled.geometry.texels) << "geometry texture bit for bit";
}

TEST(MapCompile, AFailedWriteLeavesTheEarlierOutputUntouched) {
  const auto dir = TestDir();
  const auto game = RoomGame(dir);
  Diagnostics d;
  CompiledMap compiled = CompileMap(RoomMap(), {{game}}, d);
  const auto out = dir / "out";
  ASSERT_EQ(WriteCompiledMap(compiled, out), "");
  const std::string vpd_before = Read(out / "cubemaps" / "c0_0_48.vpd");
  const std::string manifest_before = Read(ManifestPath(out, "room"));

  compiled.vpds[0].priority = 99;  // a changed compile ...
  std::filesystem::remove_all(out / "materials");
  WriteText(out / "materials", "a file where the materials folder should be");  // ... whose writing fails part-way
  const std::string error = WriteCompiledMap(compiled, out);
  EXPECT_NE(error, "");
  EXPECT_EQ(Read(out / "cubemaps" / "c0_0_48.vpd"), vpd_before) << "the staged VPD was not committed";
  EXPECT_EQ(Read(ManifestPath(out, "room")), manifest_before);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".c0_0_48.vpd"), std::string::npos) << "temporary left: " << entry.path();
}

TEST(MapCompile, LoadReportsMissingAndMalformedFiles) {
  const auto dir = TestDir();
  auto api = CreateShaderAPIOSMesa();
  auto materials = CreateMaterialSystem(*api);
  Diagnostics d;
  EXPECT_FALSE(LoadCompiledMap(dir, "nothing", *materials, d));
  EXPECT_NE(d.ToString().find("nothing.json"), std::string::npos) << d.ToString();
  WriteText(dir / "maps" / "bad.json", "{\"format\": \"parallax9-map\", \"samples\": [\"c1_2_3\"], \"faces\": []}");
  Diagnostics d2;
  EXPECT_FALSE(LoadCompiledMap(dir, "bad", *materials, d2));
  EXPECT_NE(d2.ToString().find("c1_2_3.vpd"), std::string::npos) << d2.ToString();
  WriteText(dir / "maps" / "worse.json", "{\"format\": \"parallax9-map\", \"samples\": 7}");
  Diagnostics d3;
  EXPECT_FALSE(LoadCompiledMap(dir, "worse", *materials, d3));
  EXPECT_NE(d3.ToString().find("malformed manifest"), std::string::npos) << d3.ToString();
  // Names from the manifest never reach outside OUTDIR.
  WriteText(dir / "maps" / "escape.json", "{\"format\": \"parallax9-map\", \"samples\": [\"../../x\"], \"faces\": []}");
  Diagnostics d6;
  EXPECT_FALSE(LoadCompiledMap(dir, "escape", *materials, d6));
  EXPECT_NE(d6.ToString().find("sample name '../../x' is not a plain file name"), std::string::npos) << d6.ToString();
  WriteText(dir / "maps" / "far.json", "{\"format\": \"parallax9-map\", \"samples\": [], \"faces\": [], \"geometry\": \"../../etc/passwd\"}");
  Diagnostics d7;
  EXPECT_FALSE(LoadCompiledMap(dir, "far", *materials, d7));
  EXPECT_NE(d7.ToString().find("\"geometry\" '../../etc/passwd' is not a path inside"), std::string::npos) << d7.ToString();
  // A manifest from a newer compile, and a mistyped format, are refused by name.
  WriteText(dir / "maps" / "newer.json", "{\"format\": \"parallax9-map\", \"version\": 99, \"samples\": []}");
  Diagnostics d4;
  EXPECT_FALSE(LoadCompiledMap(dir, "newer", *materials, d4));
  EXPECT_NE(d4.ToString().find("\"version\" '99'"), std::string::npos) << d4.ToString();
  WriteText(dir / "maps" / "typed.json", "{\"format\": 5}");
  Diagnostics d5;
  EXPECT_FALSE(LoadCompiledMap(dir, "typed", *materials, d5));
  EXPECT_NE(d5.ToString().find("not a parallax9 compiled-map manifest"), std::string::npos) << d5.ToString();
}

// A compile output names the VMF it was made from in its manifest's "source", read as JSON (as
// every manifest is): a path with a quote and a backslash, and a manifest written without spaces,
// read back exactly; no manifest, one that is not a manifest, and one without a "source" string are
// errors naming the folder or the file.
TEST(MapCompile, SourceIsTheManifestsSourceReadAsJson) {
  const auto dir = TestDir();
  const auto game = RoomGame(dir);
  Diagnostics d;
  CompiledMap compiled = CompileMap(RoomMap(), {{game}}, d);
  compiled.source = (dir / "a \"quoted\" \\ name.vmf").string();
  const auto out = dir / "out";
  ASSERT_EQ(WriteCompiledMap(compiled, out), "");
  Diagnostics d1;
  EXPECT_EQ(CompiledMapSource(out, d1), std::optional<std::filesystem::path>(compiled.source)) << d1.ToString();

  const auto manifest = ManifestPath(out, "room");
  WriteText(manifest, R"({"format":"parallax9-map","version":3,"map":"room","source":"/maps/room.vmf","samples":[],"faces":[]})");
  Diagnostics d2;
  EXPECT_EQ(CompiledMapSource(out, d2), std::optional<std::filesystem::path>("/maps/room.vmf")) << d2.ToString();

  const auto expect_error = [](const std::filesystem::path& folder, const std::string& message) {
    Diagnostics e;
    EXPECT_EQ(CompiledMapSource(folder, e), std::nullopt);
    EXPECT_NE(e.ToString().find(message), std::string::npos) << e.ToString();
  };
  expect_error(dir / "nothing", (dir / "nothing" / "maps").string() + ": error: no compiled map manifest");
  WriteText(manifest, "\"source\": \"/maps/room.vmf\" is not JSON");
  expect_error(out, manifest.string() + ": error: not a parallax9 compiled-map manifest");
  WriteText(manifest, R"({"format":"parallax9-map","version":3,"map":"room"})");
  expect_error(out, manifest.string() + ": error: the manifest has no \"source\"");
  WriteText(manifest, R"({"format":"parallax9-map","version":3,"map":"room","source":7})");
  expect_error(out, manifest.string() + ": error: the manifest has no \"source\"");
}

// Renderer::Open locks the cache (flock on CACHE/.lock) before it reads or writes anything there.
// A lock it cannot take fails the render with an error naming the path and the reason, before any
// compile: rendering unlocked could read a cache another process is half-way through writing.
TEST(RenderCache, ALockThatCannotBeTakenFailsTheRenderNamingThePath) {
  const auto dir = TestDir();
  WriteText(dir / "afile", "a file where the cache folder should be\n");
  RenderSetup setup;
  setup.input = std::filesystem::path(P9_ENGINE_TEST_DATA) / "obb_room.vmf";
  std::vector<std::string> progress;
  setup.progress = [&](const std::string& line) { progress.push_back(line); };

  setup.cache = dir / "afile" / "cache";  // below a regular file: the folder cannot be made
  Diagnostics d1;
  EXPECT_EQ(Renderer::Open(setup, d1), nullptr);
  EXPECT_NE(d1.ToString().find(setup.cache.string() + ": error: cannot create the cache folder: Not a directory"), std::string::npos)
      << d1.ToString();

  setup.cache = dir / "cache";
  std::filesystem::create_directories(setup.cache / ".lock");  // the lock file cannot be opened
  Diagnostics d2;
  EXPECT_EQ(Renderer::Open(setup, d2), nullptr);
  EXPECT_NE(d2.ToString().find((setup.cache / ".lock").string() + ": error: cannot open the cache lock: Is a directory"), std::string::npos)
      << d2.ToString();
  EXPECT_TRUE(progress.empty()) << "compiled unlocked: " << progress.front();
  EXPECT_FALSE(std::filesystem::exists(setup.cache / "maps"));
}


// The concave "ell" (two boxes forming an L in plan) also gets its convex hull: the L's plan hull
// is a pentagon (the notch's corner is cut off), plus top and bottom.
TEST(MapCompile, ConcaveVolumeCarriesItsConvexHull) {
  Diagnostics d;
  const CompiledMap compiled = CompileMap(EveryModeMap(), {}, d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  const CubemapSample& ell = compiled.samples[3];
  ASSERT_EQ(ell.mode, ParallaxMode::kConcave);
  ASSERT_EQ(ell.planes.size(), 7u);
  for (const Winding& t : ell.triangles)
    for (const glm::dvec3& v : t)
      for (const Plane& p : ell.planes) EXPECT_LE(glm::dot(p.normal, v) - p.dist, 1e-9) << "a volume vertex outside the hull";
  const glm::dvec3 notch(2016, 16, 8);  // inside the hull, outside both boxes
  for (const Plane& p : ell.planes) EXPECT_LT(glm::dot(p.normal, notch) - p.dist, 0.0);
}

// A volume over the shaders' loop bounds would be walked only in part (a silently wrong exit);
// the compile refuses it by name and falls back to the box the bounds give.
TEST(MapCompile, ConcaveVolumeOverTheTriangleBoundIsRefused) {
  VmfMap map = test::EmptyMap("big.vmf");
  std::vector<VmfSolid> boxes;
  for (int i = 0; i < 70; ++i)  // 70 boxes x 12 triangles = 840 > 768
    boxes.push_back(Box(100 + i, {i * 16.0, 0, 0}, {i * 16.0 + 16, 16, 16}, test::Identity, "x", 1000 + i * 6));
  test::AddVolume(map, 10, "many", boxes);
  test::AddCubemap(map, 50, {{"origin", "8 8 8"}, {"parallaxobb", "many"}});
  Diagnostics d;
  const CompiledMap compiled = CompileMap(map, {}, d);
  ASSERT_TRUE(d.HasErrors());
  EXPECT_NE(d.ToString().find("840"), std::string::npos) << d.ToString();
  EXPECT_NE(d.ToString().find("768"), std::string::npos) << d.ToString();
  EXPECT_EQ(compiled.samples[0].mode, ParallaxMode::kNone);
  EXPECT_EQ(compiled.geometry.rows, 0);
}

// An n-sided prism (radius 512, height 64) as one solid; sides wound as Hammer writes them.
VmfSolid Prism(int id, int n, int first_side) {
  VmfSolid s{id, {}};
  auto add = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    VmfSide v;
    v.id = first_side + static_cast<int>(s.sides.size());
    v.points = {a, b, c};
    v.material = "x";
    s.sides.push_back(v);
  };
  add({-512, 512, 64}, {512, 512, 64}, {512, -512, 64});     // top
  add({-512, -512, 0}, {512, -512, 0}, {512, 512, 0});       // bottom
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
    const glm::dvec3 p0(512 * std::cos(a0), 512 * std::sin(a0), 0), p1(512 * std::cos(a1), 512 * std::sin(a1), 0);
    add(p1 + glm::dvec3(0, 0, 64), p1, p0);
  }
  return s;
}

// 64+ sides compile to a closed convex solid; over the plane bound one is refused by name.
TEST(MapCompile, ManySidedConvexVolumesAreCorrectedUpToThePlaneBound) {
  for (const int n : {64, 128, 253, 254}) {
    VmfMap map = test::EmptyMap("prism.vmf");
    test::AddVolume(map, 10, "prism", {Prism(11, n, 1)});
    test::AddCubemap(map, 50, {{"origin", "0 0 32"}, {"parallaxobb", "prism"}});
    Diagnostics d;
    const CompiledMap compiled = CompileMap(map, {}, d);
    const std::size_t planes = static_cast<std::size_t>(n) + 2;
    ASSERT_EQ(compiled.brushes.size(), 1u) << n << ": " << d.ToString();
    EXPECT_EQ(compiled.brushes[0].sides.size(), planes) << n;
    if (planes <= 255) {
      EXPECT_FALSE(d.HasErrors()) << n << ": " << d.ToString();
      EXPECT_EQ(compiled.vpds[0].mode, ParallaxMode::kConvex) << n;
      EXPECT_EQ(compiled.geometry.rows, 1) << n;
    } else {
      ASSERT_TRUE(d.HasErrors()) << n;
      EXPECT_NE(d.ToString().find("256 planes, over the shaders' bound of 255"), std::string::npos) << d.ToString();
      EXPECT_NE(d.ToString().find("env_cubemap 50"), std::string::npos) << d.ToString();
      EXPECT_EQ(compiled.vpds[0].mode, ParallaxMode::kNone);
      EXPECT_EQ(compiled.geometry.rows, 0);
    }
  }
}

}  // namespace
}  // namespace p9

namespace p9 {
namespace {

// A VPD naming a geometry row the texture does not have would make the shader read past it.
TEST(MapCompile, LoadRefusesAGeometryRowTheTextureDoesNotHave) {
  const auto dir = TestDir();
  Diagnostics d;
  const CompiledMap compiled = CompileMap(EveryModeMap(), {}, d);
  ASSERT_EQ(WriteCompiledMap(compiled, dir), "");
  const auto vpd = dir / "cubemaps" / (compiled.vpds[2].name + ".vpd");
  std::ifstream in(vpd);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::string edited = text.str();
  const std::string row = "\"geometry_row\" \"int\" \"0\"";
  ASSERT_NE(edited.find(row), std::string::npos) << edited;
  edited.replace(edited.find(row), row.size(), "\"geometry_row\" \"int\" \"9\"");
  std::ofstream(vpd) << edited;
  auto api = CreateShaderAPIOSMesa();
  auto materials = CreateMaterialSystem(*api);
  materials->SetWarningHandler([](std::string_view) {});
  Diagnostics load;
  EXPECT_FALSE(LoadCompiledMap(dir, "modes", *materials, load));
  EXPECT_NE(load.ToString().find("\"geometry_row\" '9' is not a row of the geometry texture (3 rows)"), std::string::npos) << load.ToString();
}

}  // namespace
}  // namespace p9
