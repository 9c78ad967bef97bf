// The parallax keys of a BSP's patched materials, read once (ReadEnvmapParallaxKeys): the VDC's
// convention (no $envMapParallax) draws the same c21..c24 as Mapbase's, as do a stock "replace"
// patch and a patch whose keys sit in the included base VMT; "$envmapparallax" "0" turns the keys
// off; sheared rows are a warning naming the material; a material with an ordinary cubemap gets
// the same reading in the shader. Expected registers are the fixture's literals as numbers
// (bsp_fixture.h: the 512 x 512 x 256 room's box), worked out by hand, not by a reader.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "bsp_fixture.h"
#include "bsp_render.h"
#include "engine/bspmap.h"
#include "engine/renderer.h"
#include "materialsystem/envmapparallaxkeys.h"
#include "scratch_dir.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

using Registers = std::array<std::array<float, 4>, 4>;  // c21..c24

// kFixtureEnvmapOrigin with w = 1 (correction on) and kFixtureObbRows: x/512 + 1/2, y/512 + 1/2, z/256.
constexpr Registers kCorrected = {{{0, 0, 64, 1}, {1.0f / 512, 0, 0, 0.5f}, {0, 1.0f / 512, 0, 0.5f}, {0, 0, 1.0f / 256, 0}}};
// Not corrected: the sample's origin with w = 0 and the identity rows.
constexpr Registers kUncorrected = {{{0, 0, 64, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

struct Drawn {
  std::optional<Registers> floor, wall;  // c21..c24 of the first draw of each material
  std::string diagnostics;
};

Camera FixtureCamera(Renderer& r) {
  Diagnostics d;
  Camera c = CameraFromEntity(r.GetScene().Map(), "view_main", d).value_or(Camera{});
  c.width = 64, c.height = 48;
  return c;
}

Registers Read(const DrawRecord& r) {
  Registers out{};
  for (int reg = 21; reg <= 24; ++reg) {
    const TracedConstant* c = test::PixelConstant(r, reg);
    EXPECT_NE(c, nullptr) << "c" << reg;
    if (c != nullptr)
      for (std::size_t k = 0; k < 4; ++k) out[static_cast<std::size_t>(reg - 21)][k] = c->value[k];
  }
  return out;
}

Drawn Render(const test::BspFixture& fx, const std::filesystem::path& dir) {
  Diagnostics d;
  Drawn out;
  auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), d);
  out.diagnostics = d.ToString();
  if (renderer == nullptr) return out;
  const RenderedView view = renderer->Render(FixtureCamera(*renderer), std::nullopt, true);
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    const std::string& material = view.draws[i].material;
    if (material == fx.floor_material && !out.floor) out.floor = Read(view.trace[i]);
    if (material == "dev/p9_wall" && !out.wall) out.wall = Read(view.trace[i]);
  }
  return out;
}

Drawn RenderFixture(const std::string& name, const test::BspFixtureOptions& o) {
  const auto dir = test::ScratchDir("bsp_tests", "keys_" + name);
  return Render(test::WriteBspFixture(dir, o), dir);
}

void ExpectRegisters(const std::optional<Registers>& got, const Registers& want, const std::string& what) {
  ASSERT_TRUE(got.has_value()) << what << ": the material was not drawn";
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t k = 0; k < 4; ++k) EXPECT_FLOAT_EQ((*got)[r][k], want[r][k]) << what << ": c" << 21 + r << "[" << k << "]";
}

TEST(BspParallaxKeys, VdcKeysDrawTheSameRegistersAsMapbases) {
  test::BspFixtureOptions vdc;
  vdc.parallax_switch.clear();
  const Drawn mapbase = RenderFixture("mapbase", {}), drawn = RenderFixture("vdc", vdc);
  ExpectRegisters(mapbase.floor, kCorrected, "Mapbase keys");
  ExpectRegisters(drawn.floor, kCorrected, "VDC keys (no $envMapParallax)");
  EXPECT_EQ(drawn.diagnostics.find("not corrected"), std::string::npos) << drawn.diagnostics;
}

TEST(BspParallaxKeys, AStockReplacePatchDrawsTheSameRegisters) {
  // The base sets "$envmapparallax" "0" and zero rows; only a replace that is applied turns it on.
  test::BspFixtureOptions o;
  o.replace = true;
  ExpectRegisters(RenderFixture("replace", o).floor, kCorrected, "replace patch");
}

TEST(BspParallaxKeys, KeysInTheIncludedBaseVmtCount) {
  for (const std::string& key : {std::string("1"), std::string()}) {
    test::BspFixtureOptions o;
    o.keys_in_base = true;
    o.parallax_switch = key;
    ExpectRegisters(RenderFixture(key.empty() ? "base_vdc" : "base_mapbase", o).floor, kCorrected,
                    key.empty() ? "VDC keys in the base VMT" : "Mapbase keys in the base VMT");
  }
}

TEST(BspParallaxKeys, EnvmapParallaxZeroTurnsTheKeysOff) {
  test::BspFixtureOptions o;
  o.parallax_switch = "0";
  const Drawn drawn = RenderFixture("off", o);
  ExpectRegisters(drawn.floor, kUncorrected, "\"$envmapparallax\" \"0\"");
  EXPECT_EQ(drawn.diagnostics.find("pakfile materials/maps"), std::string::npos) << "turned off on purpose: no warning\n" << drawn.diagnostics;
}

TEST(BspParallaxKeys, ShearedRowsAreAWarningNamingTheMaterial) {
  test::BspFixtureOptions o;
  o.sheared_rows = true;
  const auto dir = test::ScratchDir("bsp_tests", "keys_sheared");
  const test::BspFixture fx = test::WriteBspFixture(dir, o);
  const Drawn drawn = Render(fx, dir);
  const std::string expected = "pakfile materials/" + fx.floor_material + ".vmt: warning: $envmapparallaxobb1 and $envmapparallaxobb2 are not orthogonal";
  EXPECT_NE(drawn.diagnostics.find(expected), std::string::npos) << drawn.diagnostics;
  EXPECT_NE(drawn.diagnostics.find("63.4 degrees apart"), std::string::npos) << "acos(0.5 / sqrt(1.25))\n" << drawn.diagnostics;
  // Still drawn corrected, as the shader draws it: row 1 as written.
  Registers sheared = kCorrected;
  sheared[1] = {1.0f / 512, 1.0f / 1024, 0, 0.5f};
  ExpectRegisters(drawn.floor, sheared, "sheared rows");
  EXPECT_EQ(RenderFixture("unsheared", {}).diagnostics.find("not orthogonal"), std::string::npos);
}

// A wall material of the pakfile with the VDC keys and an ordinary cubemap (no ICubemapTexture):
// the shader reads the keys itself, with the same function.
TEST(BspParallaxKeys, TheShaderReadsTheVdcKeysOfAMaterialWithAnOrdinaryCubemap) {
  const auto dir = test::ScratchDir("bsp_tests", "keys_shader");
  const test::BspFixture fx = test::WriteBspFixture(dir);
  Diagnostics d;
  auto file = ReadBspFile(fx.bsp, d);
  ASSERT_TRUE(file.has_value()) << d.ToString();
  std::string wall = "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_grey\"\n\t\"$envmap\" \"dev/p9_plaincube\"\n";
  for (int i = 0; i < 3; ++i) wall += "\t\"$envMapParallaxOBB" + std::to_string(i + 1) + "\" \"" + test::kFixtureObbRows[i] + "\"\n";
  wall += "\t\"$envMapOrigin\" \"" + std::string(test::kFixtureEnvmapOrigin) + "\"\n}\n";
  const std::vector<std::byte> cube = test::CubemapVtf(false, false), vmt = test::ToBytes(wall);
  const std::vector<std::byte> floor = test::ToBytes(test::FixtureFloorPatch({})), ldr = test::CubemapVtf(false, false);
  const std::vector<ZipInput> pak = {{"materials/maps/p9_box/c0_0_64.vtf", ldr},
                                     {"materials/" + fx.floor_material + ".vmt", floor},
                                     {"materials/dev/p9_wall.vmt", vmt},
                                     {"materials/dev/p9_plaincube.vtf", cube}};
  ASSERT_EQ(BuildZip(pak, ZipCompression::kStore, file->pakfile), "");
  const std::vector<std::byte> bytes = WriteBsp(*file);
  std::ofstream(fx.bsp, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const Drawn drawn = Render(fx, dir);
  ExpectRegisters(drawn.wall, kCorrected, "the wall's own VDC keys");
}

// The decision itself, over keys given as text (ReadEnvmapParallaxKeys' contract).
EnvmapParallaxKeys Keys(const std::map<std::string, std::string>& keys) {
  return ReadEnvmapParallaxKeys([&keys](std::string_view key) -> std::optional<std::string> {
    const auto it = keys.find(std::string(key));
    return it == keys.end() ? std::nullopt : std::optional<std::string>(it->second);
  });
}

std::map<std::string, std::string> RoomKeys() {
  return {{"$envmapparallaxobb1", test::kFixtureObbRows[0]},
          {"$envmapparallaxobb2", test::kFixtureObbRows[1]},
          {"$envmapparallaxobb3", test::kFixtureObbRows[2]},
          {"$envmaporigin", test::kFixtureEnvmapOrigin}};
}

TEST(ReadEnvmapParallaxKeys, TheRuleOverBothConventions) {
  struct Case {
    std::string what;
    std::map<std::string, std::string> keys;
    EnvmapParallaxConvention convention;
    std::string problem;  // a substring of the one problem expected, "" for none
  };
  auto with = [](std::map<std::string, std::string> keys, const std::string& key, const std::optional<std::string>& value) {
    if (value) keys[key] = *value;
    else keys.erase(key);
    return keys;
  };
  const std::vector<Case> cases = {
      {"no keys", {}, EnvmapParallaxConvention::kNone, ""},
      {"VDC", RoomKeys(), EnvmapParallaxConvention::kVdc, ""},
      {"Mapbase", with(RoomKeys(), "$envmapparallax", "1"), EnvmapParallaxConvention::kMapbase, ""},
      {"Mapbase 0", with(RoomKeys(), "$envmapparallax", "0"), EnvmapParallaxConvention::kNone, ""},
      {"Mapbase -1 (GetIntValue() > 0)", with(RoomKeys(), "$envmapparallax", "-1"), EnvmapParallaxConvention::kNone, ""},
      {"Mapbase 0.5 (an int of 0)", with(RoomKeys(), "$envmapparallax", "0.5"), EnvmapParallaxConvention::kNone, ""},
      {"Mapbase word", with(RoomKeys(), "$envmapparallax", "yes"), EnvmapParallaxConvention::kNone, "'yes' is not a number"},
      {"Mapbase 1 alone", {{"$envmapparallax", "1"}}, EnvmapParallaxConvention::kNone, "are missing"},
      {"VDC without the origin", with(RoomKeys(), "$envmaporigin", std::nullopt), EnvmapParallaxConvention::kNone,
       "VDC-style keys are set but \"$envmaporigin\" is missing"},
      {"a row of three", with(RoomKeys(), "$envmapparallaxobb2", "[0 1 0]"), EnvmapParallaxConvention::kNone,
       "\"$envmapparallaxobb2\" '[0 1 0]' is not four numbers"},
      {"a zero row", with(RoomKeys(), "$envmapparallaxobb3", "[0 0 0 1]"), EnvmapParallaxConvention::kNone, "has no direction"},
      {"sheared", with(RoomKeys(), "$envmapparallaxobb1", test::kFixtureShearedRow1), EnvmapParallaxConvention::kVdc, "not orthogonal"},
      // A 12000 x 9000 box turned 12 degrees about z, printed with %f as Mapbase does: the rounding
      // alone gives a cosine of 0.0035, over kObbRowCosineTolerance but inside the allowance for
      // 6 decimals (0.019 for rows this short).
      {"turned, %f-rounded",
       with(with(RoomKeys(), "$envmapparallaxobb1", "[0.000082 0.000017 0.000000 0.500000]"), "$envmapparallaxobb2",
            "[-0.000023 0.000109 0.000000 0.500000]"),
       EnvmapParallaxConvention::kVdc, ""},
      // 0.2 degrees off square: over the tolerance (cosine 0.0035).
      {"0.2 degrees off", with(RoomKeys(), "$envmapparallaxobb1", "[0.001953125 0.000006835 0 0.5]"), EnvmapParallaxConvention::kVdc,
       "not orthogonal"},
  };
  for (const Case& c : cases) {
    const EnvmapParallaxKeys k = Keys(c.keys);
    EXPECT_EQ(k.convention, c.convention) << c.what;
    if (c.problem.empty()) {
      EXPECT_TRUE(k.problems.empty()) << c.what << ": " << (k.problems.empty() ? "" : k.problems[0]);
    } else {
      ASSERT_EQ(k.problems.size(), 1u) << c.what;
      EXPECT_NE(k.problems[0].find(c.problem), std::string::npos) << c.what << ": " << k.problems[0];
    }
  }
  const EnvmapParallaxKeys vdc = Keys(RoomKeys());
  EXPECT_EQ(vdc.rows[0], glm::dvec4(1.0 / 512, 0, 0, 0.5));
  EXPECT_EQ(vdc.rows[2], glm::dvec4(0, 0, 1.0 / 256, 0));
  EXPECT_EQ(vdc.origin, glm::dvec3(0, 0, 64));
  EXPECT_EQ(EnvmapParallaxConventionName(vdc.convention), "vdc");
}

}  // namespace
}  // namespace p9
