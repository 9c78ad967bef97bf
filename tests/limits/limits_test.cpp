// The limits of issue 8, each handled or refused with a message and never undefined behaviour
// (docs/robustness.md "Limits"): brushes with many sides, a 10,000-brush map, 2048 cubemap
// samples, non-finite and huge map values, files that end mid-token, deep and huge KeyValues and
// DMX, 4096x4096 textures and textures too large to load.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "bitmap/imageio.h"
#include "vbsp/brush.h"
#include "vbsp/cubemaps.h"
#include "vbsp/mapcompile.h"
#include "engine/props.h"
#include "vmf/vmf.h"
#include "materialsystem/imaterialsystem.h"
#include "materialsystem/itexture.h"
#include "shaderapi/ishaderapi.h"
#include "tier1/keyvalues.h"
#include "tier1/keyvalues2.h"
#include "vtf_writer.h"

namespace p9 {
namespace {

std::filesystem::path TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "limits_tests" / info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Point(const glm::dvec3& p) {
  char text[160];
  std::snprintf(text, sizeof text, "(%.17g %.17g %.17g)", p.x, p.y, p.z);
  return text;
}

// A VMF side: three points with Hammer's order (the outward normal is (a - b) x (c - b)).
std::string Side(int id, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const std::string& material = "dev/dev_measuregeneric01b") {
  return "\t\tside\n\t\t{\n\t\t\t\"id\" \"" + std::to_string(id) + "\"\n\t\t\t\"plane\" \"" + Point(a) + " " + Point(b) + " " + Point(c) +
         "\"\n\t\t\t\"material\" \"" + material + "\"\n\t\t\t\"uaxis\" \"[1 0 0 0] 0.25\"\n\t\t\t\"vaxis\" \"[0 -1 0 0] 0.25\"\n\t\t}\n";
}

// An n-sided prism (a cylinder brush) of radius r around the Z axis from z0 to z1.
std::string Cylinder(int solid_id, int first_side, int n, double r, double z0, double z1) {
  std::string out = "\tsolid\n\t{\n\t\t\"id\" \"" + std::to_string(solid_id) + "\"\n";
  int id = first_side;
  for (int i = 0; i < n; ++i) {
    const double t0 = 2 * std::numbers::pi * i / n, t1 = 2 * std::numbers::pi * (i + 1) / n;
    const glm::dvec3 p0(r * std::cos(t0), r * std::sin(t0), z1), p1(r * std::cos(t1), r * std::sin(t1), z1);
    out += Side(id++, p0, p1, {p1.x, p1.y, z0});
  }
  out += Side(id++, {-r, r, z1}, {r, r, z1}, {r, -r, z1});  // top (as Box's side 1)
  out += Side(id++, {-r, -r, z0}, {r, -r, z0}, {r, r, z0});  // bottom
  return out + "\t}\n";
}

// An axis-aligned box lo..hi as a VMF solid (sides as tests/engine/map_builders.h's Box).
std::string BoxSolid(int solid_id, int first_side, const glm::dvec3& lo, const glm::dvec3& hi) {
  std::string out = "\tsolid\n\t{\n\t\t\"id\" \"" + std::to_string(solid_id) + "\"\n";
  out += Side(first_side + 0, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z});
  out += Side(first_side + 1, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z});
  out += Side(first_side + 2, {lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}, {lo.x, lo.y, lo.z});
  out += Side(first_side + 3, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z});
  out += Side(first_side + 4, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z});
  out += Side(first_side + 5, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z});
  return out + "\t}\n";
}

std::string World(const std::string& solids) { return "world\n{\n\t\"id\" \"1\"\n\t\"classname\" \"worldspawn\"\n" + solids + "}\n"; }

std::string Entity(int id, const std::string& classname, const std::string& keys) {
  return "entity\n{\n\t\"id\" \"" + std::to_string(id) + "\"\n\t\"classname\" \"" + classname + "\"\n" + keys + "}\n";
}

bool Mentions(const Diagnostics& d, const std::string& text) { return d.ToString().find(text) != std::string::npos; }

// ---- brushes with many sides ---------------------------------------------------------------------

// Twice the signed volume of the closed surface (divergence theorem over the windings' fans), and
// whether every edge is shared by exactly one other winding running the other way.
struct Closure {
  double volume = 0;
  std::size_t unmatched_edges = 0;
};

Closure Close(const CompiledBrush& brush) {
  Closure out;
  std::vector<std::pair<glm::dvec3, glm::dvec3>> edges;
  for (const BrushSide& side : brush.sides) {
    const auto& w = side.winding;
    for (std::size_t i = 1; i + 1 < w.size(); ++i) out.volume += glm::dot(w[0], glm::cross(w[i], w[i + 1])) / 6.0;
    for (std::size_t i = 0; i < w.size(); ++i) edges.emplace_back(w[i], w[(i + 1) % w.size()]);
  }
  const auto near = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) < 1e-3; };
  for (const auto& [a, b] : edges) {
    std::size_t reverse = 0;
    for (const auto& [c, d] : edges) reverse += near(a, d) && near(b, c) ? 1u : 0u;
    out.unmatched_edges += reverse == 1 ? 0 : 1;
  }
  return out;
}

class ManySidedBrush : public ::testing::TestWithParam<int> {};

TEST_P(ManySidedBrush, CompilesToAClosedSolid) {
  const int n = GetParam();
  const double r = 512, z0 = 0, z1 = 256;
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("cylinder.vmf", World(Cylinder(2, 1, n, r, z0, z1)), d);
  ASSERT_TRUE(map) << d.ToString();
  const std::vector<CompiledBrush> brushes = BuildMapBrushes(*map, d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(brushes.size(), 1u);
  ASSERT_EQ(brushes[0].sides.size(), static_cast<std::size_t>(n + 2));
  for (const BrushSide& side : brushes[0].sides) EXPECT_GE(side.winding.size(), 3u) << "side " << side.id;
  EXPECT_EQ(brushes[0].sides[static_cast<std::size_t>(n)].winding.size(), static_cast<std::size_t>(n)) << "the top is an n-gon";
  const Closure c = Close(brushes[0]);
  EXPECT_EQ(c.unmatched_edges, 0u) << "every edge is shared by two sides";
  const double prism = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n) * (z1 - z0);
  EXPECT_NEAR(std::fabs(c.volume), prism, prism * 1e-9);

  const CompiledMap compiled = CompileMap(*map, {}, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_EQ(compiled.brushes.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Sides, ManySidedBrush, ::testing::Values(64, 128, 256));

// ---- a 10,000-brush map --------------------------------------------------------------------------

TEST(Limits, TenThousandBrushMapCompiles) {
  std::string solids;
  int id = 2;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      const glm::dvec3 lo(-3200 + 64 * i, -3200 + 64 * j, 0);
      solids += BoxSolid(id, id + 1, lo, lo + glm::dvec3(32, 32, 32 + (i + j) % 7 * 8));
      id += 7;
    }
  const std::string text = World(solids) + Entity(id, "env_cubemap", "\t\"origin\" \"0 0 128\"\n");
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("ten_thousand.vmf", text, d);
  ASSERT_TRUE(map) << d.ToString();
  const CompiledMap compiled = CompileMap(*map, {}, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_EQ(compiled.brushes.size(), 10000u);
  EXPECT_EQ(compiled.samples.size(), 1u);
}

// ---- 2048 cubemap samples ------------------------------------------------------------------------

std::string CubemapMap(int samples) {
  std::string entities;
  for (int i = 0; i < samples; ++i)
    entities += Entity(100 + i, "env_cubemap",
                       "\t\"origin\" \"" + std::to_string(-2000 + (i % 64) * 60) + " " + std::to_string(-2000 + (i / 64) * 60) + " 64\"\n");
  return World(BoxSolid(2, 1, {-2048, -2048, -16}, {2048, 2048, 0})) + entities;
}

TEST(Limits, TwoThousandFortyEightCubemapSamplesAreAccepted) {
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("samples.vmf", CubemapMap(2048), d);
  ASSERT_TRUE(map) << d.ToString();
  const auto brushes = BuildMapBrushes(*map, d);
  const auto samples = CollectCubemapSamples(*map, brushes, d);
  EXPECT_EQ(samples.size(), 2048u);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
}

TEST(Limits, MoreThan2048CubemapSamplesAreAnError) {
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("samples.vmf", CubemapMap(2049), d);
  ASSERT_TRUE(map) << d.ToString();
  const auto brushes = BuildMapBrushes(*map, d);
  (void)CollectCubemapSamples(*map, brushes, d);
  EXPECT_TRUE(Mentions(d, "samples.vmf: error: 2049 cubemap samples; Source allows at most 2048")) << d.ToString();
}

// ---- NaN, Inf and 1e308 in a map ------------------------------------------------------------------

std::string RoomWithFirstPoint(const std::string& first_point) {
  std::string solid = BoxSolid(3, 1, {-128, -64, 0}, {128, 64, 96});
  const std::string plain = Point({-128, 64, 96});
  solid.replace(solid.find(plain), plain.size(), first_point);
  return World(solid);
}

struct BadValue {
  const char* name;
  std::string point;   // the first point of solid 3's side 1
  std::string quoted;  // what the message must quote ("" = the message names the ids only)
};

class NonFiniteMapValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(NonFiniteMapValue, IsRefusedNamingSolidAndSide) {
  const BadValue& v = GetParam();
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("bad.vmf", RoomWithFirstPoint(v.point), d);
  ASSERT_TRUE(map) << d.ToString();
  const auto brushes = BuildMapBrushes(*map, d);
  EXPECT_TRUE(brushes.empty());
  EXPECT_TRUE(Mentions(d, "bad.vmf: error: entity 1")) << d.ToString();
  EXPECT_TRUE(Mentions(d, "solid 3 side 1: ")) << d.ToString();
  if (!v.quoted.empty()) {
    EXPECT_TRUE(Mentions(d, "'" + v.quoted)) << d.ToString();
  }
  (void)CompileMap(*map, {}, d);  // and the compile carries on without the brush
}

INSTANTIATE_TEST_SUITE_P(Values, NonFiniteMapValue,
                         ::testing::Values(BadValue{"nan", "(-128 nan 96)", "(-128 nan 96)"}, BadValue{"inf", "(-128 64 inf)", "(-128 64 inf)"},
                                           BadValue{"minus_inf", "(-inf 64 96)", "(-inf 64 96)"},
                                           BadValue{"overflow", "(-128 64 1e999)", "(-128 64 1e999)"},
                                           BadValue{"huge_finite", "(-128 64 1e308)", ""},
                                           BadValue{"huge_finite_x", "(1e308 64 96)", ""}),
                         [](const ::testing::TestParamInfo<BadValue>& param) { return std::string(param.param.name); });

TEST(Limits, NonFiniteEntityOriginsAreRefused) {
  for (const std::string origin : {"nan 0 48", "0 inf 48", "0 0 1e999"}) {
    Diagnostics d;
    const auto map = LoadVmfFromBuffer("origin.vmf", World(BoxSolid(2, 1, {-256, -256, -16}, {256, 256, 0})) +
                                                          Entity(7, "env_cubemap", "\t\"origin\" \"" + origin + "\"\n"), d);
    ASSERT_TRUE(map) << d.ToString();
    const auto samples = CollectCubemapSamples(*map, BuildMapBrushes(*map, d), d);
    EXPECT_TRUE(samples.empty()) << origin;
    EXPECT_TRUE(Mentions(d, "origin.vmf: error: env_cubemap entity 7: \"origin\" '" + origin + "'")) << d.ToString();
  }
}

// A finite origin beyond the map limit was accepted with a warning, and CubemapName's cast of 1e308
// to long long was undefined behaviour (on x86 the VPD was named c-9223372036854775808_0_48).
TEST(Limits, EntityOriginsOutsideTheMapLimitAreRefused) {
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("origin.vmf", World(BoxSolid(2, 1, {-256, -256, -16}, {256, 256, 0})) +
                                                        Entity(7, "env_cubemap", "\t\"origin\" \"1e308 0 48\"\n"), d);
  ASSERT_TRUE(map) << d.ToString();
  const auto samples = CollectCubemapSamples(*map, BuildMapBrushes(*map, d), d);
  EXPECT_TRUE(samples.empty());
  EXPECT_TRUE(Mentions(d, "origin.vmf: error: env_cubemap entity 7: \"origin\" '1e308 0 48'")) << d.ToString();
}

TEST(Limits, PropOriginsOutsideTheMapLimitAreRefused) {
  const auto dir = TestDir();
  std::filesystem::create_directories(dir / "models");
  std::ofstream(dir / "models" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n";
  for (const std::string origin : {"1e308 0 0", "0 -20000 0", "0 0 nan"}) {
    Diagnostics d;
    const auto map =
        LoadVmfFromBuffer("props.vmf", World("") + Entity(9, "prop_static", "\t\"model\" \"models/tri.obj\"\n\t\"origin\" \"" + origin + "\"\n"), d);
    ASSERT_TRUE(map) << d.ToString();
    FileSystem files;
    ASSERT_EQ(files.AddDirectory(dir), "");
    EXPECT_TRUE(CollectProps(*map, files, d).empty()) << origin;
    EXPECT_TRUE(Mentions(d, "props.vmf: error: prop_static entity 9: \"origin\" '" + origin + "'")) << d.ToString();
  }
}

// ---- files that end mid-token ---------------------------------------------------------------------

// Every prefix of `text`: parsing never fails silently, and a prefix cut inside a quoted token is
// reported at a line and column with "end of file".
template <typename Load>
void EveryPrefix(const std::string& text, Load load) {
  for (std::size_t n = 0; n < text.size(); ++n) {
    const std::string prefix = text.substr(0, n);
    Diagnostics d;
    const bool ok = load(prefix, d);
    for (const Diagnostic& x : d.All()) ASSERT_FALSE(x.message.empty()) << n;
    std::size_t quotes = 0;
    for (const char c : prefix) quotes += c == '"' ? 1 : 0;
    if (quotes % 2 == 1) {
      EXPECT_TRUE(!ok || d.HasErrors()) << "cut at byte " << n;
      bool located = false;
      for (const Diagnostic& x : d.All()) located = located || (x.where.line > 0 && x.message.find("end of file") != std::string::npos);
      EXPECT_TRUE(located) << "cut at byte " << n << ":\n" << d.ToString();
    }
  }
}

TEST(Limits, VmfEndingMidTokenIsReported) {
  const std::string text = World(BoxSolid(2, 1, {-64, -64, 0}, {64, 64, 64})) + Entity(9, "env_cubemap", "\t\"origin\" \"0 0 32\"\n");
  EveryPrefix(text, [](const std::string& prefix, Diagnostics& d) {
    const auto map = LoadVmfFromBuffer("cut.vmf", prefix, d);
    if (map) (void)CollectCubemapSamples(*map, BuildMapBrushes(*map, d), d);
    return map.has_value() && !d.HasErrors();
  });
}

TEST(Limits, KeyValuesEndingMidTokenIsReported) {
  const std::string text = "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/dev_measuregeneric01b\"\n\t\"$envmap\" \"env_cubemap\"\n"
                           "\t\"proxies\" { \"sine\" { \"resultvar\" \"$alpha\" } }\n}\n";
  EveryPrefix(text, [](const std::string& prefix, Diagnostics& d) {
    KeyValues kv;
    return kv.LoadFromBuffer("cut.vmt", prefix, &d) && !d.HasErrors();
  });
}

TEST(Limits, DmxEndingMidTokenIsReported) {
  const std::string text = "<!-- dmx encoding keyvalues2 1 format vpd 1 -->\n\"DmeCubemapParallaxData\"\n{\n"
                           "\t\"id\" \"elementid\" \"00000000-0000-0000-0000-000000000001\"\n\t\"origin\" \"vector3\" \"0 0 48\"\n"
                           "\t\"rows\" \"vector4_array\" [ \"1 0 0 0\", \"0 1 0 0\" ]\n}\n";
  EveryPrefix(text, [](const std::string& prefix, Diagnostics& d) {
    DmxDocument doc;
    return doc.LoadFromBuffer("cut.vpd", prefix, &d) && !d.HasErrors();
  });
}

// ---- deep and huge KeyValues ----------------------------------------------------------------------

TEST(Limits, DeeplyNestedKeyValuesAreCutAtTheDepthLimit) {
  const int depth = 100000;
  std::string text;
  for (int i = 0; i < depth; ++i) text += "\"k\" {\n";
  text += "\"leaf\" \"1\"\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  KeyValues kv;
  Diagnostics d;
  EXPECT_FALSE(kv.LoadFromBuffer("deep.txt", text, &d));
  EXPECT_TRUE(d.HasErrors());
  EXPECT_TRUE(Mentions(d, "deep.txt:257:")) << d.ToString().substr(0, 400);
}

TEST(Limits, DeeplyNestedVmfBlocksAreCutAtTheDepthLimit) {
  std::string text = "world\n{\n\"id\" \"1\"\n";
  for (int i = 0; i < 100000; ++i) text += "solid\n{\n";
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("deep.vmf", text, d);
  EXPECT_TRUE(d.HasErrors());
  if (map) (void)BuildMapBrushes(*map, d);
}

TEST(Limits, DeeplyNestedDmxElementsAreCutAtTheDepthLimit) {
  std::string text = "<!-- dmx encoding keyvalues2 1 format dmx 1 -->\n\"DmElement\"\n{\n";
  for (int i = 0; i < 100000; ++i) text += "\"child\" \"DmElement\"\n{\n";
  DmxDocument doc;
  Diagnostics d;
  EXPECT_FALSE(doc.LoadFromBuffer("deep.dmx", text, &d));
  EXPECT_TRUE(d.HasErrors());
}

TEST(Limits, HugeKeyValuesFilesLoad) {
  std::string text = "\"root\"\n{\n";
  for (int i = 0; i < 200000; ++i) text += "\t\"key" + std::to_string(i) + "\" \"value " + std::to_string(i) + "\"\n";
  text += "}\n";
  KeyValues kv;
  Diagnostics d;
  ASSERT_TRUE(kv.LoadFromBuffer("huge.txt", text, &d)) << d.ToString();
  EXPECT_FALSE(d.HasErrors());
  const KeyValues* root = kv.FindKey("root");
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetString("key199999"), "value 199999");
}

TEST(Limits, OverlongTokensAndHugeGarbageAreReported) {
  KeyValues kv;
  Diagnostics d;
  EXPECT_FALSE(kv.LoadFromBuffer("long.txt", "\"key\" \"" + std::string(1 << 20, 'x') + "\"\n", &d));
  EXPECT_TRUE(Mentions(d, "long.txt:1:")) << d.ToString().substr(0, 400);

  std::string garbage(8 << 20, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 2654435761u) >> 13);
  Diagnostics g;
  KeyValues junk;
  EXPECT_FALSE(junk.LoadFromBuffer("garbage.txt", garbage, &g));
  EXPECT_TRUE(g.HasErrors());
  EXPECT_LE(g.All().size(), 201u) << "the diagnostics list is capped";
}

// ---- textures -------------------------------------------------------------------------------------

class TextureLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDir();
    std::filesystem::create_directories(dir_ / "materials" / "big");
    api_ = CreateShaderAPIOSMesa();
    materials_ = CreateMaterialSystem(*api_);
    materials_->AddSearchPath(dir_.string());
    materials_->SetWarningHandler([this](std::string_view m) { warnings_ += std::string(m) + "\n"; });
  }
  void TearDown() override {
    materials_.reset();
    api_.reset();
  }
  void SaveVtf(const std::string& name, const test::VtfSpec& spec, std::size_t payload_bytes) {
    test::SaveBytes((dir_ / "materials" / "big" / (name + ".vtf")).string(), test::WriteVtf(spec, std::vector<std::byte>(payload_bytes)));
  }

  std::filesystem::path dir_;
  std::unique_ptr<IShaderAPI> api_;
  std::unique_ptr<IMaterialSystem> materials_;
  std::string warnings_;
};

TEST_F(TextureLimits, A4096SquareVtfLoads) {
  test::VtfSpec dxt;
  dxt.width = dxt.height = 4096;
  dxt.format = VtfImageFormat::kDXT1;
  SaveVtf("dxt1_4096", dxt, 4096u * 4096u / 2u);
  test::VtfSpec rgba = dxt;
  rgba.format = VtfImageFormat::kRGBA8888;
  SaveVtf("rgba_4096", rgba, 4096u * 4096u * 4u);
  for (const char* name : {"big/dxt1_4096", "big/rgba_4096"}) {
    ITexture* texture = materials_->FindTexture(name, TEXTURE_GROUP_WORLD);
    ASSERT_NE(texture, nullptr);
    EXPECT_FALSE(texture->IsError()) << name << ": " << warnings_;
    EXPECT_EQ(texture->GetActualWidth(), 4096) << name;
    EXPECT_EQ(texture->GetActualHeight(), 4096) << name;
  }
}

TEST_F(TextureLimits, A4096SquarePngLoads) {
  Image image(4096, 4096);
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) image.pixels[i] = 0.5f, image.pixels[i + 3] = 1.0f;
  ASSERT_EQ(WriteImageFile((dir_ / "materials" / "big" / "png_4096.png").string(), image), "");
  ITexture* texture = materials_->FindTexture("big/png_4096", TEXTURE_GROUP_WORLD);
  ASSERT_NE(texture, nullptr);
  EXPECT_FALSE(texture->IsError()) << warnings_;
  EXPECT_EQ(texture->GetActualWidth(), 4096);
}

TEST_F(TextureLimits, VtfsBeyond16384OrTruncatedAreRefused) {
  test::VtfSpec wide;
  wide.width = 16385;
  wide.height = 4;
  SaveVtf("too_wide", wide, 64);
  test::VtfSpec huge;  // 16384 x 16384 RGBA8888 claims 1 GiB; the file holds 64 bytes of it
  huge.width = huge.height = 16384;
  SaveVtf("huge_truncated", huge, 64);
  for (const std::string name : {"too_wide", "huge_truncated"}) {
    warnings_.clear();
    ITexture* texture = materials_->FindTexture("big/" + name, TEXTURE_GROUP_WORLD);
    ASSERT_NE(texture, nullptr);
    EXPECT_TRUE(texture->IsError()) << name;
    EXPECT_NE(warnings_.find("texture 'big/" + name + "'"), std::string::npos) << warnings_;
    EXPECT_NE(warnings_.find(name + ".vtf"), std::string::npos) << "the message names the file: " << warnings_;
  }
  EXPECT_NE(warnings_.find("16384"), std::string::npos) << warnings_;
}

// A PNG with only a signature, an IHDR chunk claiming `width` x `height` (8-bit RGBA), an empty
// IDAT and IEND: libpng reads the header, and no pixel data follows.
std::string PngHeader(std::uint32_t width, std::uint32_t height) {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type_and_data) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char c : type_and_data) crc = table[(crc ^ static_cast<unsigned char>(c)) & 0xFF] ^ (crc >> 8);
    return be32(static_cast<std::uint32_t>(type_and_data.size() - 4)) + type_and_data + be32(crc ^ 0xFFFFFFFFu);
  };
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR" + be32(width) + be32(height) + std::string{8, 6, 0, 0, 0}) + chunk("IDAT") +
         chunk("IEND");
}

TEST_F(TextureLimits, ImageFilesBeyondTheSizeLimitAreRefusedBeforeReading) {
  std::ofstream(dir_ / "materials" / "big" / "png_20000.png", std::ios::binary) << PngHeader(20000, 20000);
  ITexture* texture = materials_->FindTexture("big/png_20000", TEXTURE_GROUP_WORLD);
  ASSERT_NE(texture, nullptr);
  EXPECT_TRUE(texture->IsError());
  EXPECT_NE(warnings_.find("bad image size 20000x20000"), std::string::npos) << warnings_;
}

// The size check used to allow up to 16384 x 98304 and the float buffer for it (25 GB for this
// 70-byte file) was allocated before any pixel was read, so FindTexture threw std::bad_alloc.
TEST_F(TextureLimits, ImageFilesThatWouldNeedGigabytesAreRefused) {
  std::ofstream(dir_ / "materials" / "big" / "tall.png", std::ios::binary) << PngHeader(16384, 98304);
  ITexture* texture = nullptr;
  EXPECT_NO_THROW(texture = materials_->FindTexture("big/tall", TEXTURE_GROUP_WORLD));
  ASSERT_NE(texture, nullptr);
  EXPECT_TRUE(texture->IsError());
  EXPECT_NE(warnings_.find("tall.png"), std::string::npos) << warnings_;
}

}  // namespace
}  // namespace p9
