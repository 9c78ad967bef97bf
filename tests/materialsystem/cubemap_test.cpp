// Cubemaps from six face images, EXR environments and lat-long maps; CCubemapTexture through
// TEXTUREFLAGS_PARALLAX_CUBEMAP.

#include "imagefiles.h"
#include "ms_fixture.h"

namespace p9 {
namespace {

Image Filled(int w, int h, float value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = i % 4 == 3 ? 1.0f : value;
  return image;
}

// An EXR with OpenImageIO's "textureformat", which its OpenEXR writer stores as the envmap attribute.
void WriteEnvExr(const std::string& path, const Image& image, const char* textureformat) {
  StagedFiles files;
  ASSERT_EQ(StageImageFile(files, path, image, {ExrPixels::kHalf, textureformat}), "");
  ASSERT_EQ(files.Commit(), "");
}

using CubemapTest = MaterialSystemTest;

TEST_F(CubemapTest, SixFacesWithSourceSuffixes) {
  const char* suffixes[] = {"rt", "lf", "bk", "ft", "up", "dn"};
  for (int face = 0; face < 6; ++face)
    ASSERT_EQ(WriteImageFile(File(std::string("skybox/sky_day") + suffixes[face] + ".png"), Filled(4, 4, static_cast<float>(face) / 5.0f)), "");
  ITexture* sky = materials->FindTexture("skybox/SKY_DAY", TEXTURE_GROUP_SKYBOX);
  ASSERT_FALSE(sky->IsError());
  EXPECT_TRUE(sky->IsCubeMap());
  EXPECT_EQ(sky->GetMappingWidth(), 4);
  const std::string saved = (game / "face0.png").string();
  ASSERT_TRUE(sky->SaveToFile(saved.c_str()));  // face 0 = D3DCUBEMAP_FACE_POSITIVE_X = "rt"
  ImageFile file;
  ASSERT_EQ(ReadImage(saved, file), "");
  EXPECT_FLOAT_EQ(file.image.At(0, 0)[0], 0.0f);
}

TEST_F(CubemapTest, MismatchedFacesAreAnError) {
  const char* suffixes[] = {"rt", "lf", "bk", "ft", "up", "dn"};
  for (int face = 0; face < 6; ++face) ASSERT_EQ(WriteImageFile(File(std::string("bad") + suffixes[face] + ".png"), Filled(face == 3 ? 8 : 4, 4, 0)), "");
  EXPECT_TRUE(materials->FindTexture("bad", TEXTURE_GROUP_SKYBOX)->IsError());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("badft.png: cube face is 8x4"), std::string::npos) << warnings[0];
}

TEST_F(CubemapTest, ExrCubeEnvironment) {
  Image strip(4, 24);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) strip.At(x, face * 4 + y)[0] = static_cast<float>(face), strip.At(x, face * 4 + y)[3] = 1;
  WriteEnvExr(File("env/cube.exr"), strip, "CubeFace Environment");
  ITexture* cube = materials->FindTexture("env/cube", TEXTURE_GROUP_CUBE_MAP);
  ASSERT_FALSE(cube->IsError()) << warnings.front();
  EXPECT_TRUE(cube->IsCubeMap());
  EXPECT_EQ(cube->GetMappingWidth(), 4);
}

TEST_F(CubemapTest, LatLongExrBecomesACube) {
  WriteEnvExr(File("env/sky.exr"), Filled(16, 8, 2.0f), "LatLong Environment");
  ITexture* cube = materials->FindTexture("env/sky", TEXTURE_GROUP_CUBE_MAP);
  EXPECT_TRUE(cube->IsCubeMap());
  EXPECT_EQ(cube->GetMappingWidth(), 4);
  // A plain 2:1 EXR is a 2D texture unless a cubemap is asked for.
  ASSERT_EQ(WriteImageFile(File("env/plain.exr"), Filled(16, 8, 1.0f)), "");
  EXPECT_FALSE(materials->FindTexture("env/plain", TEXTURE_GROUP_WORLD)->IsCubeMap());
  EXPECT_TRUE(materials->FindTexture("env/plain", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP)->IsCubeMap());
}

TEST_F(CubemapTest, ParallaxFlagGivesACubemapTextureThatIsStillATexture) {
  test::VtfSpec spec;
  spec.flags = TEXTUREFLAGS_ENVMAP;
  WriteVtf("maps/c0.vtf", spec, std::vector<std::byte>(6 * 64, std::byte{0x80}));
  ITexture* plain = materials->FindTexture("maps/c0", TEXTURE_GROUP_CUBE_MAP);
  EXPECT_EQ(GetCubemapInterface(plain), nullptr);
  ITexture* texture = materials->FindTexture("maps/c0", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP);
  ICubemapTexture* cubemap = GetCubemapInterface(texture);
  ASSERT_NE(cubemap, nullptr);
  EXPECT_EQ(cubemap->GetTexture(), texture);
  EXPECT_TRUE(texture->IsCubeMap());
  EXPECT_NE(texture->GetFlags() & TEXTUREFLAGS_PARALLAX_CUBEMAP, 0u);
  EXPECT_NE(texture->GetTextureHandle(), plain->GetTextureHandle());
  EXPECT_EQ(materials->FindTexture("MAPS/C0", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP), texture);

  CubemapParallaxParams params;
  params.origin = {100, 0, 64};
  params.mode = ParallaxMode::kObb;
  params.apply_to = CUBEMAP_APPLY_BRUSHES | CUBEMAP_APPLY_STATIC_PROPS;
  params.priority = 3;
  params.influence = PriorityVolume::kSphere;
  params.influence_radius = 10;
  params.require_inside = true;
  cubemap->SetParallaxParams(params);
  EXPECT_EQ(cubemap->GetSampleOrigin(), glm::vec3(100, 0, 64));
  EXPECT_EQ(cubemap->GetParallaxMode(), ParallaxMode::kObb);
  EXPECT_EQ(cubemap->GetParallaxParams().priority, 3);
  EXPECT_TRUE(cubemap->AppliesTo(CUBEMAP_APPLY_STATIC_PROPS));
  EXPECT_FALSE(cubemap->AppliesTo(CUBEMAP_APPLY_DYNAMIC_PROPS));
  EXPECT_TRUE(cubemap->IsPointInPriorityVolume({105, 0, 64}));
  EXPECT_TRUE(cubemap->IsInPriorityVolume({100, 10, 64}));
  EXPECT_FALSE(cubemap->IsPointInPriorityVolume({111, 0, 64}));
  EXPECT_FALSE(cubemap->MayApplyAt({111, 0, 64}));
  EXPECT_TRUE(cubemap->MayApplyAt({101, 0, 64}));
}

TEST_F(CubemapTest, ObbAndNoPriorityVolume) {
  test::VtfSpec spec;
  spec.flags = TEXTUREFLAGS_ENVMAP;
  WriteVtf("c1.vtf", spec, std::vector<std::byte>(6 * 64, std::byte{0}));
  ICubemapTexture* cubemap = GetCubemapInterface(materials->FindTexture("c1", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP));
  ASSERT_NE(cubemap, nullptr);
  CubemapParallaxParams params;
  EXPECT_FALSE(cubemap->IsPointInPriorityVolume({0, 0, 0}));
  EXPECT_TRUE(cubemap->MayApplyAt({0, 0, 0}));  // require_inside is off
  // A box 20 x 10 x 4 centred on (10, 0, 0), rotated 90 degrees about Z: world x spans 5..15
  // (the box's 10-wide axis), world y spans -10..10.
  params.influence = PriorityVolume::kObb;
  params.influence_obb = {glm::vec4(0, 1.0f / 20, 0, 0.5f), glm::vec4(-1.0f / 10, 0, 0, 1.5f), glm::vec4(0, 0, 1.0f / 4, 0.5f)};
  cubemap->SetParallaxParams(params);
  EXPECT_TRUE(cubemap->IsPointInPriorityVolume({10, 0, 0}));
  EXPECT_TRUE(cubemap->IsPointInPriorityVolume({14.9f, 9.9f, 1.9f}));
  EXPECT_FALSE(cubemap->IsPointInPriorityVolume({4.9f, 0, 0}));
  EXPECT_FALSE(cubemap->IsPointInPriorityVolume({10, 10.1f, 0}));
  EXPECT_FALSE(cubemap->IsPointInPriorityVolume({10, 0, 2.1f}));
  EXPECT_EQ(ToUnitBox(params.influence_obb, {15, 10, 2}), glm::vec3(1, 0, 1));
}

TEST_F(CubemapTest, MissingParallaxCubemapIsAnErrorCubeThatStillCarriesItsData) {
  ITexture* texture = materials->FindTexture("maps/none", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP);
  EXPECT_TRUE(texture->IsError());
  EXPECT_TRUE(texture->IsCubeMap());
  EXPECT_NE(texture, materials->GetErrorTexture());
  ICubemapTexture* cubemap = GetCubemapInterface(texture);
  ASSERT_NE(cubemap, nullptr);  // map load fills it before buildcubemaps has made the faces
  CubemapParallaxParams params;
  params.origin = {1, 2, 3};
  cubemap->SetParallaxParams(params);
  EXPECT_EQ(cubemap->GetSampleOrigin(), glm::vec3(1, 2, 3));
  EXPECT_EQ(materials->FindTexture("MAPS/NONE", TEXTURE_GROUP_CUBE_MAP, true, TEXTUREFLAGS_PARALLAX_CUBEMAP), texture);
  EXPECT_EQ(warnings.size(), 1u);
  // Once the faces exist (buildcubemaps wrote them), a reload keeps the object and its data.
  test::VtfSpec spec;
  spec.flags = TEXTUREFLAGS_ENVMAP;
  WriteVtf("maps/none.vtf", spec, std::vector<std::byte>(6 * 64, std::byte{0x40}));
  ASSERT_TRUE(materials->ReloadTexture(texture));
  EXPECT_FALSE(texture->IsError());
  EXPECT_TRUE(texture->IsCubeMap());
  EXPECT_EQ(GetCubemapInterface(texture)->GetSampleOrigin(), glm::vec3(1, 2, 3));
  EXPECT_FALSE(materials->ReloadTexture(materials->GetErrorTexture()));
  // Without the flag a missing texture is still the shared error texture.
  EXPECT_EQ(materials->FindTexture("maps/other", TEXTURE_GROUP_CUBE_MAP), materials->GetErrorTexture());
}

}  // namespace
}  // namespace p9
