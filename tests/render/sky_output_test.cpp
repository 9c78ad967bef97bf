// The 2D sky seen along each axis (which face, which way up, by colours and a corner mark written
// here), a missing sky face, and the output transform: an sRGB texture through a render into the
// PNG and EXR a render writes (docs/output.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bitmap/imageio.h"
#include "bspfile/bspfile.h"
#include "engine/renderer.h"
#include "engine/sky.h"
#include "../materialsystem/vtf_writer.h"
#include "render_fixture.h"
#include "vmf_text.h"
#include "scratch_dir.h"

namespace p9 {
namespace {

// An 8x8 texture of `rgb` bytes whose top-left 4x4 quarter is white: the mark.
void WriteMarkedFace(const std::filesystem::path& path, const std::array<int, 3>& rgb) {
  Image image(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) image.At(x, y)[c] = x < 4 && y < 4 ? 1.0f : static_cast<float>(rgb[static_cast<std::size_t>(c)]) / 255.0f;
  for (int i = 0; i < 64; ++i) image.pixels[static_cast<std::size_t>(i) * 4 + 3] = 1.0f;
  ASSERT_EQ(WriteImageFile(path.string(), image), "");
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
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSSKYBOX")), d);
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
    ASSERT_FALSE(view.draws.empty());
    EXPECT_EQ(view.draws.front().material, "skybox/p9skyrt") << "the sky is drawn first, rt first";
  }
}

// buildcubemaps draws its faces through Scene::Draw, so an env_cubemap captures the sky: each
// cube face's centre is the sky face in that direction (D3D's +X -X +Y -Y +Z -Z is rt lf bk ft up
// dn), the EXR strip holding the faces top to bottom.
TEST_F(SkyTest, BuildcubemapsCapturesTheSky) {
  Diagnostics d;
  const std::string cubemap = "entity\n{\n\t\"id\" \"5\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"0 0 0\"\n}\n";
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSSKYBOX"), cubemap), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  Image strip;
  ASSERT_EQ(ReadImageFile((dir_ / "cache" / "cubemaps" / "c0_0_0.exr").string(), strip), "");
  const int size = strip.width;
  ASSERT_EQ(strip.height, 6 * size);
  for (int face = 0; face < 6; ++face) {
    // The face's four quarters: three of its colour and one white (the mark; which one depends on
    // how the cube face is laid out, docs/architecture.md "Cubemap faces").
    int coloured = 0, white = 0;
    for (const auto& [qx, qy] : {std::pair{1, 1}, std::pair{3, 1}, std::pair{1, 3}, std::pair{3, 3}}) {
      const float* p = strip.At(size * qx / 4, face * size + size * qy / 4);
      bool is_colour = true, is_white = true;
      for (int c = 0; c < 3; ++c) {
        is_colour = is_colour && std::abs(p[c] - static_cast<float>(kColours[static_cast<std::size_t>(face)][static_cast<std::size_t>(c)]) / 255.0f) < 0.02f;
        is_white = is_white && std::abs(p[c] - 1.0f) < 0.02f;
      }
      coloured += is_colour ? 1 : 0, white += is_white ? 1 : 0;
    }
    EXPECT_EQ(coloured, 3) << "cube face " << face;
    EXPECT_EQ(white, 1) << "cube face " << face;
  }
}

// sky_hdr_dx9's order: $hdrcompressedtexture (rgb * a * 8, read without sRGB decode) over
// $hdrbasetexture over $basetexture. bk gets a compressed texel (255, 64, 0, 64): linear
// (1 x 64/255 x 8, 64/255 x 64/255 x 8, 0) = (2.0078, 0.5039, 0); ft an $hdrbasetexture of sRGB
// byte 128 grey (0.2159) over its yellow $basetexture.
TEST_F(SkyTest, HdrTexturesInSkyHdrDx9sOrder) {
  const auto materials = dir_ / "game" / "materials" / "skybox";
  // VTFs (RGBA8888), whose bytes reach the device as written (an image file's alpha would be
  // associated with its colour on load).
  test::Bytes rgbs, grey;
  for (int i = 0; i < 16; ++i) rgbs.U8(255), rgbs.U8(64), rgbs.U8(0), rgbs.U8(64), grey.U8(128), grey.U8(128), grey.U8(128), grey.U8(255);
  test::SaveBytes((materials / "p9sky_rgbs.vtf").string(), test::WriteVtf({}, rgbs.data));
  test::SaveBytes((materials / "p9sky_grey.vtf").string(), test::WriteVtf({}, grey.data));
  WriteText(materials / "p9skybk.vmt", "\"Sky\"\n{\n\t\"$basetexture\" \"skybox/p9skybk\"\n\t\"$hdrbasetexture\" \"skybox/p9sky_grey\"\n"
                                       "\t\"$hdrcompressedtexture\" \"skybox/p9sky_rgbs\"\n}\n");
  WriteText(materials / "p9skyft.vmt", "\"Sky\"\n{\n\t\"$basetexture\" \"skybox/p9skyft\"\n\t\"$hdrbasetexture\" \"skybox/p9sky_grey\"\n}\n");
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSSKYBOX")), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  const Image bk = renderer->Render(View(0, 90), std::nullopt, false).image;
  EXPECT_NEAR(Pixel(bk, 40, 40)[0], 8.0 * 64 / 255, 0.01);
  EXPECT_NEAR(Pixel(bk, 40, 40)[1], 8.0 * 64 / 255 * 64 / 255, 0.005);
  EXPECT_NEAR(Pixel(bk, 40, 40)[2], 0.0, 0.001);
  const Image ft = renderer->Render(View(0, -90), std::nullopt, false).image;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(Pixel(ft, 40, 40)[c], 0.21586, 0.002) << c;
}

// Source draws the sky only when a sky surface is in view: a map without any (a closed room of
// ordinary walls) loads no sky material, warns of none, and draws nothing for it.
TEST_F(SkyTest, AMapWithoutSkyFacesDrawsNoSky) {
  std::filesystem::remove(dir_ / "game" / "materials" / "skybox" / "p9skyup.vmt");
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSNODRAW")), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  EXPECT_EQ(d.ToString().find("skybox"), std::string::npos) << d.ToString();
  const RenderedView view = renderer->Render(View(0, 0), std::nullopt, false);
  EXPECT_TRUE(view.draws.empty()) << view.draws.size();
  EXPECT_EQ(Pixel(view.image, 32, 32)[0], 0.0f);
}

TEST_F(SkyTest, MissingFaceIsOneWarningAndNoSky) {
  std::filesystem::remove(dir_ / "game" / "materials" / "skybox" / "p9skyup.vmt");
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("\t\"skyname\" \"p9sky\"\n", BoxSolid(2, {-8, -8, -2000}, {8, 8, -1990}, "TOOLS/TOOLSSKYBOX")), d);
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
// The same through LightmappedGeneric in a map without light entities, which is fullbright (an
// ambient cube of 1, no lights: lighting exactly 1; docs/stdshaders.md "Lighting").
class OutputTransform : public ::testing::TestWithParam<const char*> {};

TEST_P(OutputTransform, SrgbTextureAtLightingOneWritesItsOwnByteToPngAndLinearToExr) {
  const auto dir = test::ScratchDir("render_tests", std::string("output_transform_") + GetParam());
  WriteText(dir / "game" / "materials" / "test" / "grey.vmt", "\"" + std::string(GetParam()) + "\"\n{\n\t\"$basetexture\" \"test/grey\"\n}\n");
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

INSTANTIATE_TEST_SUITE_P(Shaders, OutputTransform, ::testing::Values("UnlitGeneric", "LightmappedGeneric"));

// A BSP of two areas split at x = 1000: the player's side (area 1, no faces: the view sees only
// the sky) and the skybox room (area 2) holding one red quad facing down, x 2052..2062,
// y -5..5 at z = 20, above a sky_camera at (2050, 0, 0) with `scale`. A face the 3D sky draws at
// w = scale (p - origin): with scale 16, x 32..192, y -80..80, z 320.
std::filesystem::path WriteSkyRoomBsp(const std::filesystem::path& dir, const char* scale) {
  BspFile f;
  f.version = 20;
  f.entities.push_back({{{"classname", "worldspawn"}}});
  if (scale != nullptr) f.entities.push_back({{{"classname", "sky_camera"}, {"origin", "2050 0 0"}, {"scale", scale}}});
  const std::array<glm::vec3, 4> corners = {{{2052, -5, 20}, {2062, -5, 20}, {2062, 5, 20}, {2052, 5, 20}}};  // AddRoom's ceiling order
  f.planes = {{{1, 0, 0}, 1000.0f, 0}, {{0, 0, -1}, -20.0f, 0}};
  f.texdata.push_back({});
  f.texdata[0].material = "dev/red";
  f.texdata[0].width = f.texdata[0].height = f.texdata[0].view_width = f.texdata[0].view_height = 8;
  BspTexinfo ti;
  ti.texture_vecs = {glm::vec4(1, 0, 0, 0), glm::vec4(0, -1, 0, 0)};
  ti.lightmap_vecs = {glm::vec4(1.0f / 16, 0, 0, 0), glm::vec4(0, -1.0f / 16, 0, 0)};
  ti.texdata = 0;
  f.texinfo = {ti};
  f.edges.push_back({});
  for (int i = 0; i < 4; ++i) {
    f.vertexes.push_back(corners[static_cast<std::size_t>(i)]);
    f.edges.push_back({{static_cast<std::uint16_t>(i), static_cast<std::uint16_t>((i + 1) % 4)}});
    f.surfedges.push_back(i + 1);
  }
  BspFace face;
  face.planenum = 1, face.firstedge = 0, face.numedges = 4, face.texinfo = 0;
  BspFace sky = face;  // a SURF_SKY face (never drawn), so the sky shows
  sky.texinfo = 1;
  BspTexinfo sky_info = ti;
  sky_info.flags = kSurfSky;
  f.texinfo.push_back(sky_info);
  f.faces = {face, sky};
  BspNode root;
  root.planenum = 0, root.children = {-3, -2};  // x >= 1000: leaf 2 (the room); else leaf 1
  f.nodes = {root};
  BspLeaf solid, player, room;
  solid.contents = 1;
  player.area = 1, room.area = 2;
  room.firstleafface = 0, room.numleaffaces = 1;
  f.leafs = {solid, player, room};
  f.leaf_version = 1;
  f.leaf_faces = {0};
  BuildTexdataStrings(f);
  const std::vector<std::byte> bytes = WriteBsp(f);
  const auto path = dir / "sky3d.bsp";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  WriteText(dir / "game" / "materials" / "dev" / "red.vmt", "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/red\"\n}\n");
  Image red(8, 8);
  for (std::size_t i = 0; i < red.pixels.size(); ++i) red.pixels[i] = i % 4 == 0 || i % 4 == 3 ? 1.0f : 0.0f;
  EXPECT_EQ(WriteImageFile((dir / "game" / "materials" / "dev" / "red.png").string(), red), "");
  return path;
}

std::unique_ptr<Renderer> OpenBsp(const std::filesystem::path& bsp, Diagnostics& d) {
  RenderSetup setup;
  setup.input = bsp;
  setup.games = {bsp.parent_path() / "game"};
  setup.cache = bsp.parent_path() / "cache";
  return Renderer::Open(setup, d);
}

// Looking straight up from (0, 0, 64) facing +X (image top toward -X), the room's quad drawn at
// x 32..192, y -80..80, z 320 covers, in a 64 x 64 view of 90 degrees, the columns 32 -+ 80/256 x 32
// = 22..42 and the rows 32 + 32/256 x 32 = 36 to 32 + 192/256 x 32 = 56; the quad in place, at
// z = 20, x 2052, is out of this view.
TEST(Skybox3D, TheRoomIsDrawnScaledAboutTheSkyCamera) {
  const auto dir = test::ScratchDir("render_tests", "sky3d");
  Diagnostics d;
  auto renderer = OpenBsp(WriteSkyRoomBsp(dir, "16"), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  Camera up = View(-90, 0);
  up.origin = {0, 0, 64};
  const RenderedView view = renderer->Render(up, std::nullopt, false);
  auto red = [&](int x, int y) { return Pixel(view.image, x, y)[0] > 0.9f && Pixel(view.image, x, y)[1] < 0.1f; };
  auto black = [&](int x, int y) { return Pixel(view.image, x, y)[0] < 0.05f && Pixel(view.image, x, y)[1] < 0.05f; };
  EXPECT_TRUE(red(32, 46)) << "the room's quad, scaled 16x about the sky_camera";
  EXPECT_TRUE(red(24, 38) && red(40, 54)) << "its extent";
  EXPECT_TRUE(black(32, 33)) << "x < 32: nearer the sky_camera than the quad starts";
  EXPECT_TRUE(black(32, 20)) << "-X (the image top) is empty";
  EXPECT_TRUE(black(16, 46) && black(48, 46)) << "|y| > 80";
  ASSERT_FALSE(view.draws.empty());
  EXPECT_EQ(view.draws.front().entity.classname, "sky_camera");

  // Scale 32: the quad at x 64..384, y -160..160, z 640: rows 32 + 64/576 x 32 = 35.6 to 32 + 384/576 x 32 = 53.3.
  auto renderer32 = OpenBsp(WriteSkyRoomBsp(test::ScratchDir("render_tests", "sky3d_32"), "32"), d);
  ASSERT_NE(renderer32, nullptr) << d.ToString();
  const RenderedView view32 = renderer32->Render(up, std::nullopt, false);
  EXPECT_GT(Pixel(view32.image, 32, 52)[0], 0.9f);
  EXPECT_LT(Pixel(view32.image, 32, 55)[0], 0.05f) << "past 384 / 576 of the half-view";
}

TEST(Skybox3D, WithoutASkyCameraNothingIsDrawnThere) {
  const auto dir = test::ScratchDir("render_tests", "sky3d_none");
  Diagnostics d;
  auto renderer = OpenBsp(WriteSkyRoomBsp(dir, nullptr), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  Camera up = View(-90, 0);
  up.origin = {0, 0, 64};
  const RenderedView view = renderer->Render(up, std::nullopt, false);
  EXPECT_LT(Pixel(view.image, 32, 46)[0], 0.05f);
}

}  // namespace
}  // namespace p9
