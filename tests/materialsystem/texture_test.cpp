// FindTexture over VTF and image files, the error texture, reference counting, procedural
// textures and render targets, on the OSMesa device.
#include <OpenImageIO/imageio.h>

#include "imagefiles.h"
#include "ms_fixture.h"

namespace p9 {
namespace {

static_assert(TEXTUREFLAGS_POINTSAMPLE == 0x1 && TEXTUREFLAGS_HINT_DXT5 == 0x20 && TEXTUREFLAGS_SRGB == 0x40);
static_assert(TEXTUREFLAGS_NOMIP == 0x100 && TEXTUREFLAGS_ENVMAP == 0x4000 && TEXTUREFLAGS_RENDERTARGET == 0x8000);
static_assert(TEXTUREFLAGS_SINGLECOPY == 0x40000 && TEXTUREFLAGS_NODEPTHBUFFER == 0x800000 && TEXTUREFLAGS_SSBUMP == 0x8000000);
static_assert(TEXTUREFLAGS_BORDER == 0x20000000 && TEXTUREFLAGS_PARALLAX_CUBEMAP == 0x40000000);

std::vector<std::byte> Rgba(int pixels, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  std::vector<std::byte> out;
  for (int i = 0; i < pixels; ++i)
    for (auto c : {r, g, b, a}) out.push_back(static_cast<std::byte>(c));
  return out;
}

Image Solid(int w, int h, float r, float g, float b, float a = 1.0f) {
  Image image(w, h);
  for (int i = 0; i < w * h; ++i) {
    image.pixels[static_cast<std::size_t>(i) * 4 + 0] = r;
    image.pixels[static_cast<std::size_t>(i) * 4 + 1] = g;
    image.pixels[static_cast<std::size_t>(i) * 4 + 2] = b;
    image.pixels[static_cast<std::size_t>(i) * 4 + 3] = a;
  }
  return image;
}

Image Load(const std::string& path) {
  ImageFile file;
  EXPECT_EQ(ReadImage(path, file), "");
  return file.image;
}

using FindTextureTest = MaterialSystemTest;

TEST_F(FindTextureTest, VtfResolvesCaseInsensitivelyWithEitherSlash) {
  test::VtfSpec spec;
  spec.mips = 3;
  spec.flags = TEXTUREFLAGS_CLAMPS;
  WriteVtf("dev/dev_measuregeneric01b.vtf", spec, Rgba(1 + 4 + 16, 255, 0, 0, 255));
  ITexture* texture = materials->FindTexture("DEV\\DEV_MEASUREGENERIC01B", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(texture->IsError());
  EXPECT_EQ(materials->FindTexture("materials/dev/Dev_MeasureGeneric01b.vtf", TEXTURE_GROUP_WORLD), texture);
  EXPECT_STREQ(texture->GetName(), "DEV/DEV_MEASUREGENERIC01B");
  EXPECT_EQ(texture->GetMappingWidth(), 4);
  EXPECT_EQ(texture->GetActualHeight(), 4);
  EXPECT_TRUE(texture->IsMipmapped());
  EXPECT_FALSE(texture->IsCubeMap());
  EXPECT_FALSE(texture->IsTranslucent());
  EXPECT_EQ(texture->GetFlags(), TEXTUREFLAGS_CLAMPS);
  EXPECT_NE(texture->GetTextureHandle(), INVALID_SHADERAPI_TEXTURE_HANDLE);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(materials->IsTextureLoaded("dev/dev_measuregeneric01b"));
}

TEST_F(FindTextureTest, EachVtfFormatUploads) {
  const std::pair<VtfImageFormat, int> formats[] = {
      {VtfImageFormat::kDXT1, 8},    {VtfImageFormat::kDXT3, 16}, {VtfImageFormat::kDXT5, 16},     {VtfImageFormat::kBGR888, 48},
      {VtfImageFormat::kBGRA8888, 64}, {VtfImageFormat::kRGBA8888, 64}, {VtfImageFormat::kI8, 16}, {VtfImageFormat::kIA88, 32},
      {VtfImageFormat::kRGBA16161616F, 128}};
  for (const auto& [format, bytes] : formats) {
    test::VtfSpec spec;
    spec.format = format;
    spec.flags = format == VtfImageFormat::kDXT5 ? std::uint32_t{TEXTUREFLAGS_EIGHTBITALPHA} : 0u;
    const std::string name = std::string("formats/") + VtfFormatName(format);
    WriteVtf(name + ".vtf", spec, std::vector<std::byte>(static_cast<std::size_t>(bytes), std::byte{0x3C}));
    ITexture* texture = materials->FindTexture(name, TEXTURE_GROUP_WORLD);
    EXPECT_FALSE(texture->IsError()) << name;
    EXPECT_EQ(texture->IsTranslucent(), format == VtfImageFormat::kDXT5) << name;
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST_F(FindTextureTest, DxtTextureSavesDecoded) {
  test::VtfSpec spec;
  spec.format = VtfImageFormat::kDXT5;
  test::Bytes block;
  block.U8(255), block.U8(255), block.U16(0), block.U32(0);  // alpha 1
  block.U16(0x07E0), block.U16(0), block.U32(0);              // green
  WriteVtf("dxt5.vtf", spec, block.data);
  const std::string saved = (game / "dxt5.png").string();
  ASSERT_TRUE(materials->FindTexture("dxt5", TEXTURE_GROUP_WORLD)->SaveToFile(saved.c_str()));
  const Image image = Load(saved);
  EXPECT_FLOAT_EQ(image.At(3, 3)[1], 1.0f);
  EXPECT_FLOAT_EQ(image.At(3, 3)[0], 0.0f);
}

TEST_F(FindTextureTest, CubeVtfAndAnimationFrames) {
  test::VtfSpec cube;
  cube.flags = TEXTUREFLAGS_ENVMAP;
  cube.format = VtfImageFormat::kDXT1;
  WriteVtf("maps/cubemap.vtf", cube, std::vector<std::byte>(6 * 8, std::byte{0}));
  EXPECT_TRUE(materials->FindTexture("maps/cubemap", TEXTURE_GROUP_CUBE_MAP)->IsCubeMap());
  test::VtfSpec animated;
  animated.frames = 3;
  WriteVtf("animated.vtf", animated, Rgba(48, 1, 2, 3, 4));
  ITexture* texture = materials->FindTexture("animated", TEXTURE_GROUP_WORLD);
  EXPECT_EQ(texture->GetNumAnimationFrames(), 3);
  EXPECT_NE(texture->GetTextureHandle(0), texture->GetTextureHandle(2));
}

TEST_F(FindTextureTest, ImageFilesThroughOpenImageIo) {
  for (const char* ext : {"png", "tga", "jpg", "hdr", "exr"}) {
    const std::string name = std::string("img_") + ext;
    ASSERT_EQ(WriteImageFile(File(name + "." + ext), Solid(8, 4, 0.5f, 0.25f, 1.0f)), "");
    ITexture* texture = materials->FindTexture(name, TEXTURE_GROUP_WORLD);
    EXPECT_FALSE(texture->IsError()) << ext;
    EXPECT_EQ(texture->GetMappingWidth(), 8) << ext;
    EXPECT_TRUE(texture->IsMipmapped()) << ext;
  }
  ASSERT_EQ(WriteImageFile(File("alpha.png"), Solid(2, 2, 1, 1, 1, 0.5f)), "");
  EXPECT_TRUE(materials->FindTexture("alpha", TEXTURE_GROUP_WORLD)->IsTranslucent());
  ASSERT_EQ(WriteImageFile(File("nomip.png"), Solid(4, 4, 1, 1, 1)), "");
  EXPECT_FALSE(materials->FindTexture("nomip", TEXTURE_GROUP_WORLD, true, TEXTUREFLAGS_NOMIP)->IsMipmapped());
  EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST_F(FindTextureTest, VtfIsTriedBeforeOtherExtensions) {
  ASSERT_EQ(WriteImageFile(File("both.png"), Solid(8, 8, 1, 1, 1)), "");
  test::VtfSpec spec;
  WriteVtf("both.vtf", spec, Rgba(16, 0, 0, 0, 255));
  EXPECT_EQ(materials->FindTexture("both", TEXTURE_GROUP_WORLD)->GetMappingWidth(), 4);
}

TEST_F(FindTextureTest, EarlierSearchPathWins) {
  const auto second = game / "second";
  std::filesystem::create_directories(second / "materials");
  ASSERT_EQ(WriteImageFile((second / "materials" / "shared.png").string(), Solid(2, 2, 1, 1, 1)), "");
  ASSERT_EQ(WriteImageFile(File("shared.png"), Solid(4, 4, 1, 1, 1)), "");
  materials->AddSearchPath(second.string());
  ASSERT_EQ(WriteImageFile((second / "materials" / "only_second.png").string(), Solid(2, 2, 1, 1, 1)), "");
  EXPECT_EQ(materials->FindTexture("shared", TEXTURE_GROUP_WORLD)->GetMappingWidth(), 4);
  EXPECT_FALSE(materials->FindTexture("only_second", TEXTURE_GROUP_WORLD)->IsError());
}

TEST_F(FindTextureTest, MissingTextureIsTheErrorCheckerWithOneWarning) {
  ITexture* texture = materials->FindTexture("DEV/NOPE", TEXTURE_GROUP_WORLD);
  EXPECT_TRUE(texture->IsError());
  EXPECT_EQ(texture, materials->GetErrorTexture());
  EXPECT_EQ(materials->FindTexture("dev/nope", TEXTURE_GROUP_WORLD), texture);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'DEV/NOPE'"), std::string::npos) << warnings[0];
  EXPECT_EQ(materials->FindTexture("quiet", TEXTURE_GROUP_WORLD, false)->IsError(), true);
  EXPECT_EQ(warnings.size(), 1u);
  const std::string saved = (game / "error.png").string();
  ASSERT_TRUE(texture->SaveToFile(saved.c_str()));
  const Image image = Load(saved);
  ASSERT_EQ(image.width, 32);
  EXPECT_FLOAT_EQ(image.At(0, 0)[0], 1.0f);  // pink
  EXPECT_FLOAT_EQ(image.At(0, 0)[1], 0.0f);
  EXPECT_FLOAT_EQ(image.At(0, 0)[2], 1.0f);
  EXPECT_FLOAT_EQ(image.At(4, 0)[0], 0.0f);  // black
  EXPECT_FLOAT_EQ(image.At(4, 4)[2], 1.0f);
}

TEST_F(FindTextureTest, MalformedVtfWarnsWithTheReason) {
  test::SaveBytes(File("broken.vtf"), std::vector<std::byte>(10, std::byte{'V'}));
  EXPECT_TRUE(materials->FindTexture("broken", TEXTURE_GROUP_WORLD)->IsError());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("broken.vtf: bad signature"), std::string::npos) << warnings[0];
}

TEST_F(FindTextureTest, ReferenceCountingAndUncache) {
  ASSERT_EQ(WriteImageFile(File("kept.png"), Solid(2, 2, 1, 1, 1)), "");
  ASSERT_EQ(WriteImageFile(File("dropped.png"), Solid(2, 2, 1, 1, 1)), "");
  ITexture* kept = materials->FindTexture("kept", TEXTURE_GROUP_WORLD);
  ITexture* dropped = materials->FindTexture("dropped", TEXTURE_GROUP_WORLD);
  kept->IncrementReferenceCount();
  dropped->IncrementReferenceCount();
  dropped->DecrementReferenceCount();
  EXPECT_EQ(kept->GetReferenceCount(), 1);
  EXPECT_EQ(materials->TextureCount(), 2);
  EXPECT_EQ(materials->UncacheUnusedTextures(), 1);
  EXPECT_TRUE(materials->IsTextureLoaded("kept"));
  EXPECT_FALSE(materials->IsTextureLoaded("dropped"));
  EXPECT_EQ(materials->FindTexture("kept", TEXTURE_GROUP_WORLD), kept);
}

class Gradient final : public ITextureRegenerator {
 public:
  void RegenerateTextureBits(ITexture* /*texture*/, Image& bits) override {
    for (int y = 0; y < bits.height; ++y)
      for (int x = 0; x < bits.width; ++x) bits.At(x, y)[0] = static_cast<float>(x) / 3.0f, bits.At(x, y)[3] = 1.0f;
    ++calls;
  }
  int calls = 0;
};

TEST_F(FindTextureTest, ProceduralTextureRegenerates) {
  ITexture* texture = materials->CreateProceduralTexture("proc", TEXTURE_GROUP_OTHER, 4, 4, ImageFormat::kRGBA8, TEXTUREFLAGS_NOMIP);
  EXPECT_TRUE(texture->IsProcedural());
  EXPECT_EQ(materials->CreateProceduralTexture("PROC", TEXTURE_GROUP_OTHER, 4, 4, ImageFormat::kRGBA8, 0), texture);
  EXPECT_EQ(materials->FindTexture("proc", TEXTURE_GROUP_OTHER), texture);
  EXPECT_NE(texture->GetFlags() & TEXTUREFLAGS_PROCEDURAL, 0u);
  Gradient gradient;
  texture->SetTextureRegenerator(&gradient);
  texture->Download();
  EXPECT_EQ(gradient.calls, 1);
  const std::string saved = (game / "proc.png").string();
  ASSERT_TRUE(texture->SaveToFile(saved.c_str()));
  EXPECT_NEAR(Load(saved).At(3, 0)[0], 1.0f, 1e-6);
  texture->SetTextureRegenerator(nullptr);
}

TEST_F(FindTextureTest, NamedRenderTargets) {
  ITexture* target = materials->CreateNamedRenderTargetTextureEx("_rt_Test", 8, 8, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA8,
                                                                 MATERIAL_RT_DEPTH_SEPARATE);
  EXPECT_TRUE(target->IsRenderTarget());
  EXPECT_NE(target->GetFlags() & TEXTUREFLAGS_RENDERTARGET, 0u);
  EXPECT_NE(target->GetDepthTextureHandle(), INVALID_SHADERAPI_TEXTURE_HANDLE);
  EXPECT_EQ(materials->CreateNamedRenderTargetTextureEx("_rt_test", 8, 8, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA8), target);
  const float green[4] = {0, 1, 0, 1};
  api->SetRenderTarget(target->GetTextureHandle(), 0, target->GetDepthTextureHandle());
  api->ClearBuffers(true, true, green, 1.0f);
  const std::string saved = (game / "rt.png").string();
  ASSERT_TRUE(target->SaveToFile(saved.c_str()));
  EXPECT_FLOAT_EQ(Load(saved).At(7, 7)[1], 1.0f);
  api->SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  ASSERT_EQ(WriteImageFile(File("taken.png"), Solid(2, 2, 1, 1, 1)), "");
  ITexture* file = materials->FindTexture("taken", TEXTURE_GROUP_WORLD);
  EXPECT_EQ(materials->CreateNamedRenderTargetTextureEx("taken", 8, 8, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA8), file);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'taken' already exists"), std::string::npos) << warnings[0];
  ITexture* cube = materials->CreateNamedRenderTargetTextureEx("_rt_cube", 4, 4, RT_SIZE_NO_CHANGE, ImageFormat::kRGBA16F,
                                                               MATERIAL_RT_DEPTH_NONE, TEXTUREFLAGS_ENVMAP);
  EXPECT_TRUE(cube->IsCubeMap());
  EXPECT_EQ(cube->GetDepthTextureHandle(), INVALID_SHADERAPI_TEXTURE_HANDLE);
}

}  // namespace
}  // namespace p9
