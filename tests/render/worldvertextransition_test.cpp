// WorldVertexTransition on the device: a displacement wall at x = 64 filling the view of a camera
// at the origin (fov 90, so the wall's y and z run -64..64 across the image), its vertex alphas
// 255 (r + c) / 8 over the 5 x 5 grid: 0 at corner 0 (y = 64, z = 64, the image's top left), 255 at
// the opposite corner, 127.5 at the other two. The alpha is linear over the flat grid, so the
// interpolated alpha at a wall point is (128 - y - z) / 256 whatever the triangulation. The map has
// no lights (fullbright), so a pixel is the blend of the two textures' sRGB-decoded colours by
// that alpha, or by the SDK's $blendmodulatetexture reshaping of it. Both the VMF displacement
// ("alphas" rows) and a compiled map's (CDispVert::m_flAlpha) are drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../materialsystem/vtf_writer.h"
#include "materialsystem/textureflags.h"
#include "render_fixture.h"
#include "scratch_dir.h"
#include "vmf_text.h"
#include "wvt_bsp.h"

namespace p9 {
namespace {

constexpr int kSize = 64;
constexpr std::uint32_t kFirst[3] = {200, 40, 40};   // $basetexture
constexpr std::uint32_t kSecond[3] = {40, 90, 220};  // $basetexture2
// $blendmodulatetexture: g = 51, r = 102, so g - r < 0: the SDK clamps the lower edge to 0.
constexpr std::uint32_t kModulateR = 102, kModulateG = 51;

double SrgbDecode(std::uint32_t byte) {
  const double c = byte / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The displacement's alpha at grid vertex (r, c), 0..255.
double GridAlpha(int r, int c) { return 255.0 * (r + c) / 8.0; }

class WorldVertexTransitionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir("render_tests", std::string("wvt_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(Materials());
    Texture("first", kFirst[0], kFirst[1], kFirst[2]);
    Texture("second", kSecond[0], kSecond[1], kSecond[2]);
    Texture("modulate", kModulateR, kModulateG, 0);
  }
  std::filesystem::path Materials() const { return dir_ / "game" / "materials" / "test"; }

  void Texture(const std::string& name, std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a = 255) {
    test::VtfSpec spec;
    spec.width = spec.height = 2;
    test::Bytes texels;
    for (int i = 0; i < 4; ++i) texels.U8(r), texels.U8(g), texels.U8(b), texels.U8(a);
    test::SaveBytes((Materials() / (name + ".vtf")).string(), test::WriteVtf(spec, texels.data));
  }
  void Material(const std::string& keys) {
    WriteText(Materials() / "blend.vmt", "\"WorldVertexTransition\"\n{\n\t\"$basetexture\" \"test/first\"\n\t\"$basetexture2\" \"test/second\"\n" +
                                             keys + "}\n");
  }

  // The VMF: the wall box with its -x side (id 22) a power-2 displacement, corner 0 at (64, 64, 64).
  std::string VmfText() const {
    std::string solid = BoxSolid(2, {64, -64, -64}, {80, 64, 64}, "test/blend", "32");
    std::string alphas = "\t\t\t\talphas\n\t\t\t\t{\n";
    for (int r = 0; r < 5; ++r) {
      alphas += "\t\t\t\t\t\"row" + std::to_string(r) + "\" \"";
      for (int c = 0; c < 5; ++c) alphas += (c ? " " : "") + std::to_string(GridAlpha(r, c));
      alphas += "\"\n";
    }
    const std::string disp = "\t\t\tdispinfo\n\t\t\t{\n\t\t\t\t\"power\" \"2\"\n\t\t\t\t\"startposition\" \"[64 64 64]\"\n" + alphas + "\t\t\t\t}\n\t\t\t}\n";
    const std::size_t side = solid.find("\"id\" \"22\"");
    const std::size_t at = solid.find("\"smoothing_groups\" \"0\"\n", side);
    solid.insert(at + std::string("\"smoothing_groups\" \"0\"\n").size(), disp);
    return Vmf("", solid);
  }

  // The compiled map: the same wall as one displacement face (wvt_bsp.h), alphas 255 (r + c) / 8.
  std::filesystem::path WriteBsp() const {
    const std::filesystem::path path = dir_ / "map.bsp";
    test::SaveBytes(path.string(), test::WvtDisplacementBsp(255.0f / 8.0f));
    return path;
  }

  Image Render(bool bsp) {
    Diagnostics d;
    std::unique_ptr<Renderer> renderer;
    if (bsp) {
      RenderSetup setup;
      setup.input = WriteBsp();
      setup.games = {dir_ / "game"};
      setup.cache = dir_ / "cache";
      setup.cubemap_size = 16;
      renderer = Renderer::Open(setup, d);
    } else {
      renderer = Open(dir_, VmfText(), d);
    }
    EXPECT_NE(renderer, nullptr) << d.ToString();
    EXPECT_EQ(d.ToString(), "") << "a clean load (the textures found, the shader implemented)";
    if (renderer == nullptr) return Image(1, 1);
    Camera c;
    c.width = c.height = kSize;
    return renderer->Render(c, std::nullopt, false, nullptr, RenderOutput::kColor).image;
  }

  // The interpolated alpha (0..1) at pixel (x, y)'s wall point: y and z there run from 64 at the
  // image's top left to -64 at its bottom right (right = -y, up = +z, half-width 64 at distance 64).
  static double PixelAlpha(int x, int y) {
    const double wall_y = 64.0 - (x + 0.5) * 128.0 / kSize, wall_z = 64.0 - (y + 0.5) * 128.0 / kSize;
    return (128.0 - wall_y - wall_z) / 256.0;
  }

  void ExpectBlend(const Image& image, const std::function<double(double)>& factor, const char* what) {
    for (int y = 1; y < kSize; y += 6)
      for (int x = 1; x < kSize; x += 6) {
        const double f = factor(PixelAlpha(x, y));
        for (int k = 0; k < 3; ++k) {
          const double expected = SrgbDecode(kFirst[k]) * (1.0 - f) + SrgbDecode(kSecond[k]) * f;
          EXPECT_NEAR(image.At(x, y)[k], expected, 4e-3) << what << " at pixel " << x << "," << y << " channel " << k << " (blend " << f << ")";
        }
      }
  }

  // A cube of one colour (bytes 204, 102, 51, read as stored), so the reflection is that colour
  // whatever its direction; flat normal maps whose alphas are 0 ($bumpmap) and 255 ($bumpmap2).
  void ReflectionTextures() {
    test::VtfSpec cube;
    cube.width = cube.height = 1;
    cube.flags = TEXTUREFLAGS_ENVMAP;
    test::Bytes faces;
    for (int f = 0; f < 6; ++f) faces.U8(204), faces.U8(102), faces.U8(51), faces.U8(255);
    test::SaveBytes((Materials() / "cube.vtf").string(), test::WriteVtf(cube, faces.data));
    Texture("flat0", 128, 128, 255, 0);
    Texture("flat255", 128, 128, 255, 255);
  }

  std::filesystem::path dir_;
};

double Linear(double alpha) { return alpha; }

// Source's FANCY_BLENDING: smoothstep(max(0, g - r), min(1, g + r), alpha).
double Modulated(double alpha) {
  const double r = kModulateR / 255.0, g = kModulateG / 255.0;
  const double lo = std::max(0.0, g - r), hi = std::min(1.0, g + r);
  const double t = std::clamp((alpha - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

TEST_F(WorldVertexTransitionTest, VmfAlphasBlendTheTwoTextures) {
  Material("");
  const Image image = Render(false);
  ExpectBlend(image, Linear, "VMF alphas");
  // The corners: each texture alone (within the half pixel the corner pixel's centre is in).
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(image.At(0, 0)[k], SrgbDecode(kFirst[k]), 0.02) << "the alpha 0 corner shows $basetexture";
    EXPECT_NEAR(image.At(kSize - 1, kSize - 1)[k], SrgbDecode(kSecond[k]), 0.02) << "the alpha 255 corner shows $basetexture2";
  }
}

TEST_F(WorldVertexTransitionTest, BspDispVertAlphasBlendTheTwoTextures) {
  Material("");
  const Image image = Render(true);
  ExpectBlend(image, Linear, "CDispVert alphas");
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(image.At(0, 0)[k], SrgbDecode(kFirst[k]), 0.02) << "the alpha 0 corner shows $basetexture";
    EXPECT_NEAR(image.At(kSize - 1, kSize - 1)[k], SrgbDecode(kSecond[k]), 0.02) << "the alpha 255 corner shows $basetexture2";
  }
}

TEST_F(WorldVertexTransitionTest, BlendModulateTextureFollowsTheSdkFormula) {
  Material("\t\"$blendmodulatetexture\" \"test/modulate\"\n");
  const Image image = Render(false);
  ExpectBlend(image, Modulated, "$blendmodulatetexture");
  // Above g + r = 0.6 the blend is all $basetexture2 (the linear blend would not be).
  ASSERT_GT(PixelAlpha(50, 50), 0.65);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.At(50, 50)[k], SrgbDecode(kSecond[k]), 2e-3);
}

// Without $basetexture2 the material draws $basetexture alone, as the SDK's BASETEXTURE2 0 combo.
TEST_F(WorldVertexTransitionTest, WithoutBaseTexture2DrawsTheBaseTextureAlone) {
  WriteText(Materials() / "blend.vmt", "\"WorldVertexTransition\"\n{\n\t\"$basetexture\" \"test/first\"\n}\n");
  ExpectBlend(Render(false), [](double) { return 0.0; }, "no $basetexture2");
}

// $bumpmap2 with $normalmapalphaenvmapmask: the SDK blends the normal maps' alphas (the mask) only
// under FANCY_BLENDING ($blendmodulatetexture); without it the mask stays $bumpmap's (0 here: no
// reflection anywhere), with it the mask is the modulated blend factor.
TEST_F(WorldVertexTransitionTest, Bumpmap2BlendsTheNormalAlphaMaskOnlyWithBlendModulation) {
  ReflectionTextures();
  const std::string keys = "\t\"$envmap\" \"test/cube\"\n\t\"$bumpmap\" \"test/flat0\"\n\t\"$bumpmap2\" \"test/flat255\"\n"
                           "\t\"$normalmapalphaenvmapmask\" \"1\"\n";
  Material(keys);
  ExpectBlend(Render(false), Linear, "$bumpmap2 without modulation: no reflection");
  Material(keys + "\t\"$blendmodulatetexture\" \"test/modulate\"\n");
  const Image image = Render(false);
  const double cube[3] = {0.8, 0.4, 0.2};
  for (int y = 1; y < kSize; y += 6)
    for (int x = 1; x < kSize; x += 6) {
      const double f = Modulated(PixelAlpha(x, y));
      for (int k = 0; k < 3; ++k) {
        const double expected = SrgbDecode(kFirst[k]) * (1.0 - f) + SrgbDecode(kSecond[k]) * f + cube[k] * f;
        EXPECT_NEAR(image.At(x, y)[k], expected, 6e-3) << "modulated mask at pixel " << x << "," << y << " channel " << k;
      }
    }
}

}  // namespace
}  // namespace p9
