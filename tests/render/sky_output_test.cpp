// The 2D sky seen along each axis (which face, which way up, by colours and a corner mark written
// here), a missing sky face, and the output transform: an sRGB texture through a render into the
// PNG and EXR a render writes (docs/output.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bitmap/imageio.h"
#include "engine/renderer.h"
#include "engine/sky.h"
#include "render_fixture.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// An 8x8 texture of `rgb` bytes whose top-left 4x4 quarter is white: the mark.
void WriteMarkedFace(const std::filesystem::path& path, const std::array<int, 3>& rgb) {
  Image image(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) image.At(x, y)[c] = x < 4 && y < 4 ? 1.0f : static_cast<float>(rgb[static_cast<std::size_t>(c)]) / 255.0f;
  for (int i = 0; i < 64; ++i) image.pixels[static_cast<std::size_t>(i) * 4 + 3] = 1.0f;
  ASSERT_EQ(WriteImageFile(path.string(), image), "");
}

// One axis-aligned box as VMF text (Hammer's plane point order, clockwise from outside).
std::string BoxSolid(int id, glm::ivec3 lo, glm::ivec3 hi, const std::string& material) {
  auto p = [](int x, int y, int z) { return "(" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + ")"; };
  const std::string planes[6] = {p(lo.x, hi.y, hi.z) + " " + p(hi.x, hi.y, hi.z) + " " + p(hi.x, lo.y, hi.z),
                                 p(lo.x, lo.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, hi.y, lo.z),
                                 p(lo.x, hi.y, hi.z) + " " + p(lo.x, lo.y, hi.z) + " " + p(lo.x, lo.y, lo.z),
                                 p(hi.x, hi.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, lo.y, hi.z),
                                 p(hi.x, hi.y, hi.z) + " " + p(lo.x, hi.y, hi.z) + " " + p(lo.x, hi.y, lo.z),
                                 p(hi.x, lo.y, lo.z) + " " + p(lo.x, lo.y, lo.z) + " " + p(lo.x, lo.y, hi.z)};
  std::string out = "\tsolid\n\t{\n\t\t\"id\" \"" + std::to_string(id) + "\"\n";
  for (int s = 0; s < 6; ++s)
    out += "\t\tside\n\t\t{\n\t\t\t\"id\" \"" + std::to_string(id * 10 + s) + "\"\n\t\t\t\"plane\" \"" + planes[s] + "\"\n\t\t\t\"material\" \"" +
           material + "\"\n\t\t\t\"uaxis\" \"[0 1 0 0] 0.25\"\n\t\t\t\"vaxis\" \"[0 0 -1 0] 0.25\"\n\t\t\t\"rotation\" \"0\"\n" +
           "\t\t\t\"lightmapscale\" \"16\"\n\t\t\t\"smoothing_groups\" \"0\"\n\t\t}\n";
  return out + "\t}\n";
}

std::string Vmf(const std::string& world_keys, const std::string& solids, const std::string& entities = "") {
  return "world\n{\n\t\"id\" \"1\"\n\t\"classname\" \"worldspawn\"\n" + world_keys + solids + "}\n" + entities;
}

std::unique_ptr<Renderer> Open(const std::filesystem::path& dir, const std::string& vmf_text, Diagnostics& d) {
  WriteText(dir / "map.vmf", vmf_text);
  RenderSetup setup;
  setup.input = dir / "map.vmf";
  setup.games = {dir / "game"};
  setup.cache = dir / "cache";
  setup.cubemap_size = 16;
  return Renderer::Open(setup, d);
}

Camera View(double pitch, double yaw) {
  Camera c;
  c.angles = {pitch, yaw, 0};
  c.width = c.height = 64;
  return c;
}

const float* Pixel(const Image& image, int x, int y) { return image.At(x, y); }

class SkyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir("render_tests", "sky");
    const char* suffixes[6] = {"rt", "lf", "bk", "ft", "up", "dn"};
    for (int i = 0; i < 6; ++i) {
      const std::string name = std::string("skybox/p9sky") + suffixes[i];
      WriteText(dir_ / "game" / "materials" / (name + ".vmt"), "\"Sky\"\n{\n\t\"$basetexture\" \"" + name + "\"\n}\n");
      WriteMarkedFace(dir_ / "game" / "materials" / (name + ".png"), kColours[static_cast<std::size_t>(i)]);
    }
  }
  // rt red, lf green, bk blue, ft yellow, up cyan, dn magenta (bytes 0 or 255: linear 0 or 1).
  static constexpr std::array<std::array<int, 3>, 6> kColours = {{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}}};
  std::filesystem::path dir_;
};

// Looking along each axis with a 90-degree square view, the view is exactly the face: its colour at
// the centre and the mark in the top-left quarter, as gl_warp.cpp's st_to_vec places it (every face
// upright: the side faces with +Z up, up with -X at the top, dn with +X at the top, looking from a
// yaw of 0).
TEST_F(SkyTest, EachAxisShowsItsFaceUprightWithTheMarkTopLeft) {
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSNODRAW")), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  EXPECT_EQ(d.ToString().find("skybox"), std::string::npos) << d.ToString();
  const struct {
    double pitch, yaw;
    int face;
  } views[] = {{0, 0, 0}, {0, 180, 1}, {0, 90, 2}, {0, -90, 3}, {-90, 0, 4}, {90, 0, 5}};
  for (const auto& v : views) {
    const RenderedView view = renderer->Render(View(v.pitch, v.yaw), std::nullopt, false);
    SCOPED_TRACE("pitch " + std::to_string(v.pitch) + " yaw " + std::to_string(v.yaw));
    const auto& rgb = kColours[static_cast<std::size_t>(v.face)];
    for (const auto& [x, y] : {std::pair{48, 48}, std::pair{48, 16}, std::pair{16, 48}})  // outside the mark
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(Pixel(view.image, x, y)[c], rgb[static_cast<std::size_t>(c)] / 255.0, 0.02) << x << "," << y;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(Pixel(view.image, 16, 16)[c], 1.0f, 0.02) << "the mark, top-left";
    EXPECT_EQ(view.draws.front().material, "skybox/p9skyrt") << "the sky is drawn first, rt first";
  }
}

TEST_F(SkyTest, MissingFaceIsOneWarningAndNoSky) {
  std::filesystem::remove(dir_ / "game" / "materials" / "skybox" / "p9skyup.vmt");
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSNODRAW")), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  const std::string text = d.ToString();
  EXPECT_NE(text.find("'skybox/p9skyup' not found; the sky is not drawn"), std::string::npos) << text;
  EXPECT_EQ(text.find("skybox/p9skyup"), text.rfind("skybox/p9skyup")) << "one warning: " << text;
  const RenderedView view = renderer->Render(View(0, 0), std::nullopt, false);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(Pixel(view.image, 32, 32)[c], 0.0f) << "black where the sky would be";
}

// Byte 128 in an sRGB texture is linear ((128/255 + 0.055) / 1.055)^2.4 = 0.21586; unlit
// (UnlitGeneric, $color 1) it reaches the linear buffer as that, the EXR keeps it, and the PNG
// encodes it back to 128.
TEST(OutputTransform, SrgbTextureUnlitWritesItsOwnByteToPngAndLinearToExr) {
  const auto dir = test::ScratchDir("render_tests", "output_transform");
  WriteText(dir / "game" / "materials" / "test" / "grey.vmt", "\"UnlitGeneric\"\n{\n\t\"$basetexture\" \"test/grey\"\n}\n");
  Image grey(4, 4);
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = i % 4 == 3 ? 1.0f : 128.0f / 255.0f;
  ASSERT_EQ(WriteImageFile((dir / "game" / "materials" / "test" / "grey.png").string(), grey), "");
  Diagnostics d;
  auto renderer = Open(dir, Vmf("", BoxSolid(2, {64, -512, -512}, {80, 512, 512}, "test/grey")), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  const RenderedView view = renderer->Render(View(0, 0), std::nullopt, false);
  const double linear = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);
  EXPECT_NEAR(linear, 0.21586, 1e-5);
  EXPECT_NEAR(Pixel(view.image, 32, 32)[0], linear, 1e-3) << "the base texture is decoded to linear";
  ASSERT_EQ(renderer->GetTonemap().scale, 1.0f);
  ASSERT_EQ(WriteImageFile((dir / "out.png").string(), DisplayEncode(view.image, renderer->GetTonemap().scale)), "");
  ASSERT_EQ(WriteImageFile((dir / "out.exr").string(), view.image), "");
  Image png, exr;
  ASSERT_EQ(ReadImageFile((dir / "out.png").string(), png), "");
  ASSERT_EQ(ReadImageFile((dir / "out.exr").string(), exr), "");
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(Pixel(png, 32, 32)[c] * 255.0f, 128.0f, 1.0f) << "channel " << c;
    EXPECT_NEAR(Pixel(exr, 32, 32)[c], linear, 1e-3) << "channel " << c;  // half float: 11 bits
  }
}

}  // namespace
}  // namespace p9
