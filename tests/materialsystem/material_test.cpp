// Materials drawn through a shader library loaded at run time: the test library adds the shader
// "TestTint" and the per-instance command TEST_SET_INSTANCE_TINT without touching shaderapi,
// materialsystem or stdshaders.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "bitmap/imageio.h"
#include "materialsystem/imaterialsystem.h"
#include "ms_fixture.h"
#include "shaderapi/fullscreenquad.h"
#include "shaderapi/instancecommands.h"

namespace p9 {
namespace {

class MaterialTest : public MaterialSystemTest {
 protected:
  void SetUp() override {
    MaterialSystemTest::SetUp();
    std::string error;
    ASSERT_TRUE(materials->LoadShaderLibrary(P9_TEST_SHADER_LIBRARY, &error)) << error;
    Image red(4, 4);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        float* p = red.At(x, y);
        p[0] = 1.0f, p[1] = 0.5f, p[2] = 0.25f, p[3] = 1.0f;
      }
    ASSERT_EQ(WriteImageFile(File("test/orange.png"), red), "");
    target = materials->CreateNamedRenderTargetTextureEx("_rt_test", 8, 8, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA32F);
    quad = CreateFullscreenQuad(*api);
  }
  void Vmt(const std::string& relative, const std::string& text) { std::ofstream(File(relative), std::ios::binary) << text; }
  // Draws the full-target quad with `material` and returns the centre pixel.
  std::array<float, 4> DrawCentre(IMaterial* material, const InstanceContext* instance = nullptr, bool* drawn = nullptr) {
    api->SetRenderTarget(target->GetTextureHandle(), 0, target->GetDepthTextureHandle());
    api->SetViewport(0, 0, 8, 8);
    const float black[4] = {0, 0, 0, 0};
    api->ClearBuffers(true, true, black, 1.0f);
    materials->Bind(material);
    const bool ok = materials->DrawMesh(quad, VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2), instance) > 0;
    if (drawn != nullptr) *drawn = ok;
    const Image image = api->ReadRenderTarget(target->GetTextureHandle());
    const float* p = image.At(4, 4);
    return {p[0], p[1], p[2], p[3]};
  }

  ITexture* target = nullptr;
  MeshHandle quad = 0;
};

void ExpectColour(const std::array<float, 4>& actual, const std::array<float, 4>& expected) {
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], 1.0f / 255.0f) << "channel " << i;
}

TEST_F(MaterialTest, LibraryShaderIsFoundCaseInsensitivelyAndWithSdkPrefix) {
  EXPECT_NE(materials->FindShader("TestTint"), nullptr);
  EXPECT_EQ(materials->FindShader("sdk_TESTTINT"), materials->FindShader("TestTint"));
  EXPECT_EQ(materials->FindShader("NoSuchShader"), nullptr);
  const std::vector<std::string> names = materials->ShaderNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "TestTint"), names.end());
  std::string error;
  EXPECT_TRUE(materials->LoadShaderLibrary(P9_TEST_SHADER_LIBRARY, &error)) << "loading again is a no-op: " << error;
  EXPECT_TRUE(FindInstanceCommand("TEST_SET_INSTANCE_TINT").has_value());
}

TEST_F(MaterialTest, MissingOrBrokenLibrariesAreErrors) {
  std::string error;
  EXPECT_FALSE(materials->LoadShaderLibrary("no_such_library", &error));
  EXPECT_NE(error.find("libp9_no_such_library.so"), std::string::npos) << error;
  EXPECT_NE(error.find("P9_SHADER_PATH"), std::string::npos) << error;
  const std::string not_elf = File("not_a_library.so");
  std::ofstream(not_elf) << "garbage";
  EXPECT_FALSE(materials->LoadShaderLibrary(not_elf, &error));
  EXPECT_NE(error.find("not_a_library.so"), std::string::npos) << error;
}

TEST_F(MaterialTest, DrawsTextureTimesTintThroughShadowAndDynamicSteps) {
  Vmt("test/tinted.vmt", "TestTint { $basetexture test/orange $tint \"[0 1 1]\" }");
  IMaterial* material = materials->FindMaterial("TEST/Tinted", TEXTURE_GROUP_OTHER);
  ASSERT_FALSE(material->IsErrorMaterial());
  EXPECT_STREQ(material->GetShaderName(), "TestTint");
  ASSERT_NE(material->GetShader(), nullptr);
  EXPECT_TRUE(material->GetShaderParams()[0]->IsTexture());
  ExpectColour(DrawCentre(material), {0, 0.5f, 0.25f, 1});
  ExpectColour(DrawCentre(material), {0, 0.5f, 0.25f, 1});
  EXPECT_EQ(materials->SnapshotCount(material), 1) << "one snapshot per material";
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST_F(MaterialTest, ChangingAVarTakesANewSnapshot) {
  Vmt("test/t.vmt", "TestTint { $basetexture test/orange }");
  IMaterial* material = materials->FindMaterial("test/t", TEXTURE_GROUP_OTHER);
  ExpectColour(DrawCentre(material), {1, 0.5f, 0.25f, 1});  // $tint defaults to [1 1 1]
  material->FindVar("$basetexture")->SetUndefined();         // the shader picks static combo 0
  ExpectColour(DrawCentre(material), {1, 1, 1, 1});
  EXPECT_EQ(materials->SnapshotCount(material), 2);
  const float half[3] = {0.5f, 0.5f, 0.5f};
  material->FindVar("$tint")->SetVecValue(half, 3);
  ExpectColour(DrawCentre(material), {0.5f, 0.5f, 0.5f, 1});
}

TEST_F(MaterialTest, ThirdPartyPerInstanceCommandReadsTheInstance) {
  Vmt("test/t.vmt", "TestTint { $basetexture test/orange }");
  IMaterial* material = materials->FindMaterial("test/t", TEXTURE_GROUP_OTHER);
  InstanceContext instance;
  const float tint[4] = {0.5f, 1.0f, 0.0f, 1.0f};
  instance.extension.resize(sizeof tint);
  std::memcpy(instance.extension.data(), tint, sizeof tint);
  ExpectColour(DrawCentre(material, &instance), {0.5f, 0.5f, 0, 1});
  ExpectColour(DrawCentre(material), {1, 0.5f, 0.25f, 1});  // world draws: white
}

TEST_F(MaterialTest, MissingMaterialIsTheErrorMaterialWithOneWarning) {
  IMaterial* material = materials->FindMaterial("dev/missing", TEXTURE_GROUP_WORLD);
  EXPECT_TRUE(material->IsErrorMaterial());
  EXPECT_EQ(material, materials->GetErrorMaterial());
  EXPECT_STREQ(material->GetShaderName(), "UnlitGeneric");
  EXPECT_TRUE(material->FindVar("$basetexture")->GetTextureValue()->IsError());
  materials->FindMaterial("DEV/MISSING", TEXTURE_GROUP_WORLD);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dev/missing"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("error material"), std::string::npos) << warnings[0];
}

TEST_F(MaterialTest, UnimplementedShaderKeepsItsNameAndDrawsAsError) {
  Vmt("dev/lmg.vmt", "SDK_LightmappedGeneric { $basetexture test/orange }");
  IMaterial* material = materials->FindMaterial("dev/lmg", TEXTURE_GROUP_WORLD);
  EXPECT_FALSE(material->IsErrorMaterial());
  EXPECT_STREQ(material->GetShaderName(), "LightmappedGeneric");
  EXPECT_EQ(material->GetShader(), nullptr);
  bool drawn = true;
  DrawCentre(material, nullptr, &drawn);
  EXPECT_FALSE(drawn) << "no UnlitGeneric is loaded in this test to stand in";
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("no loaded shader library implements shader 'LightmappedGeneric'"), std::string::npos) << warnings[0];
}

TEST_F(MaterialTest, MeshWithoutTheShadersVertexFormatIsNotDrawn) {
  Vmt("test/t.vmt", "TestTint { }");
  IMaterial* material = materials->FindMaterial("test/t", TEXTURE_GROUP_OTHER);
  materials->Bind(material);
  EXPECT_EQ(materials->DrawMesh(quad, VERTEX_POSITION), 0) << "no pass drawn";
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("needs vertex format"), std::string::npos) << warnings[0];
}

TEST_F(MaterialTest, VarsLookupAndReferenceCounting) {
  Vmt("test/t.vmt", "TestTint { $basetexture test/orange $extra \"{255 0 0}\" }");
  IMaterial* material = materials->FindMaterial("test/t", TEXTURE_GROUP_OTHER);
  bool found = false;
  IMaterialVar* extra = material->FindVar("$EXTRA", &found);
  EXPECT_TRUE(found);
  EXPECT_EQ(extra->GetType(), MATERIAL_VAR_TYPE_VECTOR);
  IMaterialVar* unknown = material->FindVar("$nothing", &found, false);
  EXPECT_FALSE(found);
  EXPECT_FALSE(unknown->IsDefined());
  EXPECT_EQ(material->FindVar("$nothing", &found), unknown);
  EXPECT_EQ(material->ShaderParamCount(), 2);
  ITexture* orange = material->FindVar("$basetexture")->GetTextureValue();
  EXPECT_EQ(orange->GetReferenceCount(), 1);

  material->IncrementReferenceCount();
  EXPECT_EQ(materials->UncacheUnusedMaterials(), 0);
  EXPECT_TRUE(materials->IsMaterialLoaded("test/t"));
  material->DecrementReferenceCount();
  EXPECT_EQ(materials->UncacheUnusedMaterials(), 1);
  EXPECT_FALSE(materials->IsMaterialLoaded("test/t"));
  EXPECT_FALSE(materials->IsTextureLoaded("test/orange")) << "the material's texture went with it";
}

}  // namespace
}  // namespace p9
