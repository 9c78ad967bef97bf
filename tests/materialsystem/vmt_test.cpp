// VMT reading: forms seen in real content, fallbacks for dxlevel 95, patches, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "materialsystem/vmt.h"
#include "materialvar.h"
#include "texturesearch.h"

namespace p9 {
namespace {

class VmtTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root = std::filesystem::path(P9_TEST_BINARY_DIR) / "vmt_tests" / info->name() / "materials";
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
  }
  void Write(const std::string& relative, const std::string& text) {
    const auto path = root / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  }
  std::optional<VmtMaterial> Load(const std::string& name) {
    diagnostics = Diagnostics();
    return LoadVmt(name, [this](std::string_view n) { return ResolveCaseInsensitive(root, std::string(n) + ".vmt"); }, diagnostics);
  }
  std::string Param(const VmtMaterial& m, std::string_view key) { return std::string(m.Find(key).value_or("<unset>")); }

  std::filesystem::path root;
  Diagnostics diagnostics;
};

TEST_F(VmtTest, UnquotedShaderAndKeysWithMixedCaseNames) {
  Write("dev/dev_measuregeneric01b.vmt", "LightmappedGeneric\n{\n  $basetexture dev/dev_measuregeneric01b\n  $SurfaceProp \"concrete\"\n}\n");
  const auto m = Load("DEV\\DEV_MEASUREGENERIC01B");  // as Hammer writes it
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(m->shader, "LightmappedGeneric");
  EXPECT_EQ(Param(*m, "$basetexture"), "dev/dev_measuregeneric01b");
  EXPECT_EQ(Param(*m, "$surfaceprop"), "concrete");
  EXPECT_EQ(m->params[1].key, "$surfaceprop");  // keys are lowercased, values kept as written
  ASSERT_EQ(m->files.size(), 1u);
}

// A VMT exported by a real tool (srctools' test data, kept in the repository with its licence).
TEST_F(VmtTest, ExportedFileKeepsIndexSyntaxAndParsesProxies) {
  const std::filesystem::path exported = std::filesystem::path(P9_TEST_SOURCE_DIR) / "tests" / "tier1" / "data" / "test_export.vmt";
  ASSERT_TRUE(std::filesystem::exists(exported)) << exported;
  std::filesystem::copy_file(exported, root / "test_export.vmt");
  const auto m = Load("test_export");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(m->shader, "LightmappedGeneric");
  EXPECT_EQ(Param(*m, "$basetexture"), "tools/toolsskybox");
  EXPECT_EQ(Param(*m, "$reflectivity"), "[.4 .8 .12]");
  EXPECT_EQ(Param(*m, "$selfillum"), "1");
  ASSERT_EQ(m->proxies, std::vector<std::string>{"Sine"});
  EXPECT_EQ(m->Find("proxies"), std::nullopt);  // not a parameter
  EXPECT_NE(m->notes.back().find("not run"), std::string::npos);
}

TEST_F(VmtTest, ShaderNamesNormalise) {
  EXPECT_EQ(NormalizeShaderName("SDK_LightmappedGeneric"), "LightmappedGeneric");
  EXPECT_EQ(NormalizeShaderName("sdk_vertexlitgeneric"), "VertexLitGeneric");
  EXPECT_EQ(NormalizeShaderName("UNLITGENERIC"), "UnlitGeneric");
  EXPECT_EQ(NormalizeShaderName("MyModShader"), "MyModShader");
  EXPECT_EQ(NormalizeMaterialName("/materials/Dev\\Foo.VMT"), "Dev/Foo");
}

TEST_F(VmtTest, DxLevelBlocksResolveForDx95) {
  Write("a.vmt", R"("LightmappedGeneric" {
    "$a" "base"
    "<dx90" { "$a" "dx8" "$only_old" "1" }
    ">=dx90" { "$b" "new" "<dx95" { "$c" "20b-only" } ">=dx90_20b" { "$d" "ps2b+" } "GPU>=2" { "$e" "high" } }
    "<=dx81" { "$f" "old" }
    ">dx90" { "$g" "95" }
    "GPU<2" { "$h" "low" }
  })");
  const auto m = Load("a");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(Param(*m, "$a"), "base");
  EXPECT_EQ(Param(*m, "$only_old"), "<unset>");
  EXPECT_EQ(Param(*m, "$b"), "new");
  EXPECT_EQ(Param(*m, "$c"), "<unset>");
  EXPECT_EQ(Param(*m, "$d"), "ps2b+");
  EXPECT_EQ(Param(*m, "$e"), "high");
  EXPECT_EQ(Param(*m, "$f"), "<unset>");
  EXPECT_EQ(Param(*m, "$g"), "95");
  EXPECT_EQ(Param(*m, "$h"), "<unset>");
}

TEST_F(VmtTest, ShaderNamedFallbackBlocks) {
  Write("b.vmt", R"(SDK_LightmappedGeneric {
    $x 1
    LightmappedGeneric_DX9 { $x 2 }
    LightmappedGeneric_DX8 { $x 3 $dx8 1 }
    SDK_LightmappedGeneric_HDR_DX9 { $hdr 1 }
    LightmappedGeneric_DX6 { $dx6 1 }
    SomethingElse { $z 1 }
  })");
  const auto m = Load("b");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(NormalizeShaderName(m->shader), "LightmappedGeneric");
  EXPECT_EQ(Param(*m, "$x"), "2");
  EXPECT_EQ(Param(*m, "$hdr"), "1");
  EXPECT_EQ(Param(*m, "$dx8"), "<unset>");
  EXPECT_EQ(Param(*m, "$dx6"), "<unset>");
  EXPECT_EQ(Param(*m, "$z"), "<unset>");
  ASSERT_FALSE(m->notes.empty());
  EXPECT_NE(m->notes[0].find("SomethingElse"), std::string::npos);
}

TEST_F(VmtTest, ConditionalKeys) {
  Write("c.vmt", R"(VertexLitGeneric { "srgb?$basetexture" "a" "360?$b" "x" "!360?$c" "y" "GPU<2?$d" "z" "GPU>=3?$e" "w" "weird?$f" "v" })");
  const auto m = Load("c");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(Param(*m, "$basetexture"), "a");
  EXPECT_EQ(Param(*m, "$b"), "<unset>");
  EXPECT_EQ(Param(*m, "$c"), "y");
  EXPECT_EQ(Param(*m, "$d"), "<unset>");
  EXPECT_EQ(Param(*m, "$e"), "w");
  EXPECT_EQ(Param(*m, "$f"), "<unset>");
  EXPECT_NE(m->notes.at(0).find("weird?$f"), std::string::npos);
}

TEST_F(VmtTest, PatchInsertAndReplace) {
  Write("base/wall.vmt", R"(LightmappedGeneric { $basetexture base/wall $envmap env_cubemap $envmaptint "[1 1 1]" })");
  Write("maps/m/wall_0_0_48.vmt", R"(patch {
    include "materials/base/wall.vmt"
    insert { $envmap "maps/m/c0_0_48" $envmapparallax 1 $envmaporigin "[0 0 48]" }
    replace { $envmaptint "[.5 .5 .5]" $notthere 7 }
  })");
  const auto m = Load("maps/m/wall_0_0_48");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(m->shader, "LightmappedGeneric");
  EXPECT_EQ(Param(*m, "$basetexture"), "base/wall");
  EXPECT_EQ(Param(*m, "$envmap"), "maps/m/c0_0_48");
  EXPECT_EQ(Param(*m, "$envmapparallax"), "1");
  EXPECT_EQ(Param(*m, "$envmaporigin"), "[0 0 48]");
  EXPECT_EQ(Param(*m, "$envmaptint"), "[.5 .5 .5]");
  EXPECT_EQ(Param(*m, "$notthere"), "<unset>");  // replace only changes existing keys
  ASSERT_EQ(m->files.size(), 2u);
  EXPECT_EQ(m->files[0].filename(), "wall_0_0_48.vmt");
  EXPECT_EQ(m->files[1].filename(), "wall.vmt");
  ASSERT_FALSE(m->notes.empty());
  EXPECT_NE(m->notes[0].find("$notthere"), std::string::npos);
}

TEST_F(VmtTest, PatchChainsNestAndCyclesAndDepthAreErrors) {
  Write("p0.vmt", "UnlitGeneric { $v 0 $w 0 }");
  for (int i = 1; i <= 11; ++i)
    Write("p" + std::to_string(i) + ".vmt", "patch { include materials/p" + std::to_string(i - 1) + ".vmt insert { $v " + std::to_string(i) + " } }");
  const auto ten = Load("p10");  // 10 patch levels over the base
  ASSERT_TRUE(ten) << diagnostics.ToString();
  EXPECT_EQ(Param(*ten, "$v"), "10");
  EXPECT_EQ(ten->files.size(), 11u);
  EXPECT_FALSE(Load("p11"));
  EXPECT_NE(diagnostics.ToString().find("deeper than 10"), std::string::npos) << diagnostics.ToString();

  Write("x.vmt", "patch { include materials/y.vmt }");
  Write("y.vmt", "patch { include materials/X.vmt }");
  EXPECT_FALSE(Load("x"));
  EXPECT_NE(diagnostics.ToString().find("cycle"), std::string::npos) << diagnostics.ToString();

  Write("z.vmt", "patch { include materials/missing.vmt }");
  EXPECT_FALSE(Load("z"));
  EXPECT_NE(diagnostics.ToString().find("z.vmt: error: material 'missing' not found"), std::string::npos) << diagnostics.ToString();

  Write("n.vmt", "patch { insert { $a 1 } }");
  EXPECT_FALSE(Load("n"));
  EXPECT_NE(diagnostics.ToString().find("no \"include\""), std::string::npos) << diagnostics.ToString();
}

TEST_F(VmtTest, MalformedFilesReportFileAndLine) {
  Write("bad.vmt", "LightmappedGeneric\n{\n  $basetexture \"dev/x\n");
  EXPECT_FALSE(Load("bad"));
  EXPECT_NE(diagnostics.ToString().find("bad.vmt:3:"), std::string::npos) << diagnostics.ToString();
  Write("empty.vmt", "");
  EXPECT_FALSE(Load("empty"));
  EXPECT_NE(diagnostics.ToString().find("empty file"), std::string::npos) << diagnostics.ToString();
  Write("flat.vmt", "\"LightmappedGeneric\" \"oops\"\n");
  EXPECT_FALSE(Load("flat"));
  EXPECT_NE(diagnostics.ToString().find("expected a shader name followed by a { } block"), std::string::npos);
  EXPECT_FALSE(Load("nothing/here"));
  EXPECT_NE(diagnostics.ToString().find("not found"), std::string::npos);
}

TEST_F(VmtTest, CrlfAndCommentsAndLaterDuplicateWins) {
  Write("d.vmt", "// comment\r\nUnlitGeneric\r\n{\r\n\t$alpha .8 // trailing\r\n\t$alpha .5\r\n}\r\n");
  const auto m = Load("d");
  ASSERT_TRUE(m) << diagnostics.ToString();
  EXPECT_EQ(Param(*m, "$alpha"), ".5");
  EXPECT_EQ(m->params.size(), 1u);
}

TEST(MaterialVarTest, ValuesAreTypedByTheirForm) {
  CMaterialVar v(nullptr, "$x", nullptr);
  v.SetFromVmtText("[1 .5 0.25]");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_VECTOR);
  EXPECT_EQ(v.GetVecSize(), 3);
  EXPECT_FLOAT_EQ(v.GetVecValue()[1], 0.5f);
  v.SetFromVmtText("{255 51 0}");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_VECTOR);
  EXPECT_FLOAT_EQ(v.GetVecValue()[0], 1.0f);
  EXPECT_FLOAT_EQ(v.GetVecValue()[1], 0.2f);
  v.SetFromVmtText(".8");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_FLOAT);
  EXPECT_FLOAT_EQ(v.GetFloatValue(), 0.8f);
  v.SetFromVmtText("5");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_INT);
  EXPECT_EQ(v.GetIntValue(), 5);
  float splat[3] = {};
  v.GetVecValue(splat, 3);  // a number read as a vector repeats, as Source's
  EXPECT_FLOAT_EQ(splat[2], 5.0f);
  v.SetFromVmtText("dev/dev_blend");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_STRING);
  EXPECT_STREQ(v.GetStringValue(), "dev/dev_blend");
  v.SetFromVmtText("[1 x]");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_STRING);
  v.SetFromVmtText("1e999");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_STRING);  // not finite: not a number
}

TEST(MaterialVarTest, TextureTransformsBuildSourcesMatrix) {
  CMaterialVar v(nullptr, "$basetexturetransform", nullptr);
  v.SetFromVmtText("center .5 .5 scale 1 1 rotate 0 translate 0 0");
  ASSERT_EQ(v.GetType(), MATERIAL_VAR_TYPE_MATRIX);
  const VarMatrix identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(v.GetMatrixValue()[i], identity[i], 1e-6f) << i;
  // Scale 2 about the centre: u' = 2u - 0.5; then translate by 0.25.
  v.SetFromVmtText("center .5 .5 scale 2 2 rotate 0 translate .25 0");
  const VarMatrix& m = v.GetMatrixValue();
  EXPECT_NEAR(m[0] * 1.0f + m[3], 1.75f, 1e-6f);  // u = 1 -> 2 - 0.5 + 0.25
  // Rotate 90 degrees about the centre: (1, .5) -> (.5, 1).
  v.SetFromVmtText("center .5 .5 rotate 90");
  const VarMatrix& r = v.GetMatrixValue();
  EXPECT_NEAR(r[0] * 1 + r[1] * 0.5f + r[3], 0.5f, 1e-6f);
  EXPECT_NEAR(r[4] * 1 + r[5] * 0.5f + r[7], 1.0f, 1e-6f);
  v.SetFromVmtText("center .5");
  EXPECT_EQ(v.GetType(), MATERIAL_VAR_TYPE_STRING);  // incomplete: kept as text
}

}  // namespace
}  // namespace p9
