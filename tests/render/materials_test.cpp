// The reflection's shaping terms through LightmappedGeneric on the device, against values computed
// here from the bytes the test writes: a wall at x = 64 facing the camera at the origin, a black
// base texture (so the colour is the reflection alone, the map being fullbright without lights)
// and a cube of one colour (so the reflection does not depend on its direction):
// $envmapmask (a checker) and its transform, $basealphaenvmapmask (inverted, and dropped for a
// base without alpha), $normalmapalphaenvmapmask, $envmapcontrast/$envmapsaturation under the
// SDK's fast-path rule, and $fresnelreflection against (1 - N.V)^5 (1 - F) + F.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "../materialsystem/vtf_writer.h"
#include "materialsystem/textureflags.h"
#include "render_fixture.h"
#include "scratch_dir.h"
#include "vmf_text.h"

namespace p9 {
namespace {

constexpr int kSize = 64;
// The cube's one colour: bytes 204, 102, 51, read as stored (environment maps are not decoded).
constexpr double kCube[3] = {0.8, 0.4, 0.2};

class MaterialsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir("render_tests", std::string("materials_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(Materials());
    test::VtfSpec cube;
    cube.width = cube.height = 1;
    cube.flags = TEXTUREFLAGS_ENVMAP;
    test::Bytes faces;
    for (int f = 0; f < 6; ++f) faces.U8(204), faces.U8(102), faces.U8(51), faces.U8(255);
    test::SaveBytes((Materials() / "cube.vtf").string(), test::WriteVtf(cube, faces.data));
    Texture("black", 0, 0, 0, 255, 0);
  }
  std::filesystem::path Materials() const { return dir_ / "game" / "materials" / "test"; }

  // A 2x2 texture of one RGBA value (bytes), with `flags`.
  void Texture(const std::string& name, std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a, std::uint32_t flags) {
    test::VtfSpec spec;
    spec.width = spec.height = 2;
    spec.flags = flags;
    test::Bytes texels;
    for (int i = 0; i < 4; ++i) texels.U8(r), texels.U8(g), texels.U8(b), texels.U8(a);
    test::SaveBytes((Materials() / (name + ".vtf")).string(), test::WriteVtf(spec, texels.data));
  }

  // An 8x8 mask of 4x4-texel cells, white where (cell u + cell v) is even, black elsewhere.
  void CheckerMask() {
    test::VtfSpec spec;
    spec.width = spec.height = 8;
    test::Bytes texels;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const std::uint32_t v = (x / 4 + y / 4) % 2 == 0 ? 255 : 0;
        texels.U8(v), texels.U8(v), texels.U8(v), texels.U8(255);
      }
    test::SaveBytes((Materials() / "checker.vtf").string(), test::WriteVtf(spec, texels.data));
  }

  // Renders the wall drawn with LightmappedGeneric and `keys` seen at `yaw`.
  Image Render(const std::string& keys, double yaw = 0, const std::string& base = "test/black", const std::string& envmap = "test/cube",
               RenderOutput output = RenderOutput::kColor, const glm::dvec3& eye = glm::dvec3(0)) {
    WriteText(Materials() / "wall.vmt",
              "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"" + base + "\"\n\t\"$envmap\" \"" + envmap + "\"\n" + keys + "}\n");
    Diagnostics d;
    auto renderer = Open(dir_, Vmf("", BoxSolid(2, {64, -8192, -512}, {80, 8192, 512}, "test/wall", "32")), d);
    EXPECT_NE(renderer, nullptr) << d.ToString();
    EXPECT_EQ(d.ToString(), "") << "a clean load";
    if (renderer == nullptr) return Image(1, 1);
    Camera c;
    c.origin = eye;
    c.angles = {0, yaw, 0};
    c.width = c.height = kSize;
    return renderer->Render(c, std::nullopt, false, nullptr, output).image;
  }

  // The world point pixel (x, y) shows and the direction to it (fov 90, square, docs/camera.h).
  static glm::dvec3 Direction(int x, int y, double yaw) {
    const double r = glm::radians(yaw), ndc_x = (x + 0.5) / (kSize / 2.0) - 1, ndc_y = 1 - (y + 0.5) / (kSize / 2.0);
    const glm::dvec3 forward(std::cos(r), std::sin(r), 0), right(std::sin(r), -std::cos(r), 0), up(0, 0, 1);
    return forward + ndc_x * right + ndc_y * up;
  }
  static glm::dvec3 WallPoint(int x, int y, double yaw) {
    const glm::dvec3 d = Direction(x, y, yaw);
    return d * (64.0 / d.x);
  }

  void ExpectReflection(const Image& image, int x, int y, const std::function<double(double)>& expected, double tolerance, const char* what) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(image.At(x, y)[c], expected(kCube[c]), tolerance) << what << " at pixel " << x << "," << y << " channel " << c;
  }

  // A cube whose 16x16 faces have the colours of kFaceColours, in D3D's face order (a face's
  // colour is exact but within half a texel of its edges, where seamless filtering blends).
  void FacesCube() {
    test::VtfSpec cube;
    cube.width = cube.height = 16;
    cube.flags = TEXTUREFLAGS_ENVMAP;
    test::Bytes faces;
    for (const auto& c : kFaceColours)
      for (int i = 0; i < 256; ++i) faces.U8(c[0]), faces.U8(c[1]), faces.U8(c[2]), faces.U8(255);
    test::SaveBytes((Materials() / "faces.vtf").string(), test::WriteVtf(cube, faces.data));
  }
  // +X red, -X green, +Y blue, -Y yellow, +Z cyan, -Z magenta.
  static constexpr std::uint32_t kFaceColours[6][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};

  std::filesystem::path dir_;
};

// The mask's cell at a wall point, or -1 within
// one texel of a cell edge (where bilinear filtering blends the neighbour).
// u = y / 64, v = -z / 64: Hammer's 32 units per texel over the size of the base texture (2x2),
// which VBSP's texdata takes; the mask's 8x8 texels repeat over one unit of uv, 4-texel cells.
int CheckerCell(const glm::dvec3& p, double u_shift = 0) {
  const double u = p.y / 64 + u_shift, v = -p.z / 64;
  const double cu = u * 2 - std::floor(u * 2), cv = v * 2 - std::floor(v * 2);  // position within a cell, 0..1
  if (cu < 0.25 || cu > 0.75 || cv < 0.25 || cv > 0.75) return -1;
  return (static_cast<int>(std::floor(u * 2)) + static_cast<int>(std::floor(v * 2))) % 2 == 0 ? 1 : 0;
}

TEST_F(MaterialsTest, NoMaskReflectsTheCubeEverywhere) {
  const Image image = Render("");
  for (int y = 4; y < kSize; y += 12)
    for (int x = 4; x < kSize; x += 12) ExpectReflection(image, x, y, [](double s) { return s; }, 2e-3, "unmasked");
}

TEST_F(MaterialsTest, CheckerEnvmapMaskLeavesTheReflectionOnlyOnWhiteCells) {
  CheckerMask();
  const Image image = Render("\t\"$envmapmask\" \"test/checker\"\n");
  int white = 0, black = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int cell = CheckerCell(WallPoint(x, y, 0));
      if (cell < 0) continue;
      (cell == 1 ? white : black)++;
      ExpectReflection(image, x, y, [cell](double s) { return cell * s; }, 2e-3, cell == 1 ? "white cell" : "black cell");
    }
  if (const char* dump = std::getenv("P9_DUMP_MASK"); dump != nullptr)
    for (int y = 0; y < kSize; y += 2) {
      std::string row, want;
      for (int x = 0; x < kSize; x += 2) row += image.At(x, y)[0] > 0.4f ? '#' : '.', want += "x.#"[CheckerCell(WallPoint(x, y, 0)) + 1];
      std::printf("%s   %s\n", row.c_str(), want.c_str());
    }
  EXPECT_GT(white, 100);
  EXPECT_GT(black, 100);
}

// $envmapmasktransform moves the mask alone: half a tile along u swaps the cells.
TEST_F(MaterialsTest, EnvmapMaskTransformMovesTheMask) {
  CheckerMask();
  const Image image = Render("\t\"$envmapmask\" \"test/checker\"\n\t\"$envmapmasktransform\" \"center 0 0 scale 1 1 rotate 0 translate .5 0\"\n");
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (const int cell = CheckerCell(WallPoint(x, y, 0), 0.5); cell >= 0)
        ExpectReflection(image, x, y, [cell](double s) { return cell * s; }, 2e-3, "shifted cell");
  const int unshifted = CheckerCell(WallPoint(8, 8, 0));
  ASSERT_GE(unshifted, 0);
  EXPECT_EQ(CheckerCell(WallPoint(8, 8, 0), 0.5), 1 - unshifted) << "the half-tile shift swaps the cell";
}

// LightmappedGeneric multiplies by 1 - base alpha (lightmappedgeneric_ps2_3_x.h: "Reversing alpha
// blows!"), so alpha 64 leaves 191/255 of the reflection.
TEST_F(MaterialsTest, BaseAlphaEnvmapMaskIsInverted) {
  Texture("black_alpha", 0, 0, 0, 64, TEXTUREFLAGS_EIGHTBITALPHA);
  const Image image = Render("\t\"$basealphaenvmapmask\" \"1\"\n", 0, "test/black_alpha");
  ExpectReflection(image, 32, 32, [](double s) { return s * (1 - 64.0 / 255); }, 2e-3, "1 - base alpha");
  EXPECT_FLOAT_EQ(image.At(32, 32)[3], 1.0f) << "the base alpha is no longer opacity";
}

// Both helpers clear the flag for a base texture without an alpha channel: the same texels,
// without EIGHTBITALPHA, reflect fully.
TEST_F(MaterialsTest, BaseAlphaEnvmapMaskNeedsABaseWithAlpha) {
  Texture("black_opaque", 0, 0, 0, 64, 0);
  const Image image = Render("\t\"$basealphaenvmapmask\" \"1\"\n", 0, "test/black_opaque");
  ExpectReflection(image, 32, 32, [](double s) { return s; }, 2e-3, "flag cleared");
}

TEST_F(MaterialsTest, NormalMapAlphaEnvmapMask) {
  Texture("normal_alpha", 128, 128, 255, 64, TEXTUREFLAGS_NORMAL | TEXTUREFLAGS_EIGHTBITALPHA);
  const Image image = Render("\t\"$bumpmap\" \"test/normal_alpha\"\n\t\"$normalmapalphaenvmapmask\" \"1\"\n");
  ExpectReflection(image, 32, 32, [](double s) { return s * 64.0 / 255; }, 2e-3, "normal map alpha");
}

// Contrast lerps towards the square, saturation from the luminance (0.299, 0.587, 0.114); under
// LightmappedGeneric's fast path a contrast other than 0 or 1 with saturation 1 has no effect.
TEST_F(MaterialsTest, ContrastAndSaturationFollowTheFastPathRule) {
  ExpectReflection(Render("\t\"$envmapcontrast\" \".5\"\n"), 32, 32, [](double s) { return s; }, 2e-3, "fast path: contrast .5 ignored");
  ExpectReflection(Render("\t\"$envmapcontrast\" \"1\"\n"), 32, 32, [](double s) { return s * s; }, 2e-3, "contrast 1: squared");
  const Image both = Render("\t\"$envmapcontrast\" \".5\"\n\t\"$envmapsaturation\" \".5\"\n");
  double contrasted[3], grey = 0;
  for (int c = 0; c < 3; ++c) contrasted[c] = 0.5 * (kCube[c] + kCube[c] * kCube[c]);
  grey = 0.299 * contrasted[0] + 0.587 * contrasted[1] + 0.114 * contrasted[2];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(both.At(32, 32)[c], 0.5 * (grey + contrasted[c]), 2e-3) << "channel " << c;
}

// (1 - N.V)^5 (1 - F) + F, N.V from the pixel's own view direction: F at normal incidence, more
// towards grazing.
TEST_F(MaterialsTest, FresnelReflectionAtNormalAndGrazingIncidence) {
  for (const double yaw : {0.0, 75.0}) {
    const Image image = Render("\t\"$fresnelreflection\" \".5\"\n", yaw);
    for (const int x : {24, 32, 56}) {  // at yaw 75, x = 24 looks along the wall: N.V = 0.03
      const glm::dvec3 d = glm::normalize(Direction(x, 32, yaw));
      const double fresnel = std::pow(1 - d.x, 5) * 0.5 + 0.5;  // N = (-1, 0, 0), V = -d
      ExpectReflection(image, x, 32, [fresnel](double s) { return s * fresnel; }, 2e-3, yaw == 0 ? "near normal" : "grazing");
    }
  }
}

// Source's flat normal (128, 128, 255) leaves the picture as it is without $bumpmap, within 1/255,
// away from the cube's face edges (where the texel's 0.2 degree tilt could cross a seam).
TEST_F(MaterialsTest, FlatNormalMapEqualsNoBumpmap) {
  FacesCube();
  Texture("bump_flat", 128, 128, 255, 255, TEXTUREFLAGS_NORMAL);
  const Image plain = Render("", 0, "test/black", "test/faces");
  const Image flat = Render("\t\"$bumpmap\" \"test/bump_flat\"\n", 0, "test/black", "test/faces");
  for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
    for (int x = kSize / 4; x < 3 * kSize / 4; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(flat.At(x, y)[c], plain.At(x, y)[c], 1.0 / 255) << x << "," << y << " channel " << c;
}

// A constant normal map tilted along u and v (about 37 degrees), seen on both big sides of the
// wall: the front (x = 64, normal -x: s x t along the normal, bitangent sign +1) and the back
// (x = 80, normal +x: left-handed, sign -1). The world normal (analysis output 3) is the texel's
// normal in the face's frame (tangent (0, 1, 0) = s, bitangent (0, 0, -1) = t on both sides,
// mathlib/bumpvects.cpp), and the colour is the cube face the reflection about it reaches (its
// major axis), computed here per pixel.
TEST_F(MaterialsTest, TiltedNormalMapTurnsTheReflectionByTheTilt) {
  FacesCube();
  Texture("bump_tilted", 191, 90, 230, 255, TEXTUREFLAGS_NORMAL);
  const glm::dvec3 ts = glm::normalize(glm::dvec3(191, 90, 230) / 255.0 * 2.0 - 1.0);
  const std::string keys = "\t\"$bumpmap\" \"test/bump_tilted\"\n";
  for (const double side : {-1.0, 1.0}) {
    SCOPED_TRACE(side < 0 ? "front (right-handed)" : "back (left-handed)");
    const glm::dvec3 face_normal(side, 0, 0), eye = side < 0 ? glm::dvec3(0) : glm::dvec3(144, 0, 0);
    const double yaw = side < 0 ? 0 : 180;
    const glm::dvec3 n = glm::normalize(glm::dvec3(0, 1, 0) * ts.x + glm::dvec3(0, 0, -1) * ts.y + face_normal * ts.z);
    EXPECT_GT(std::acos(glm::dot(n, face_normal)), glm::radians(30.0)) << "the fixture's tilt";
    EXPECT_GT(n.z, 0.2) << "green below 128 tilts the normal against t (down the wall): up";
    const Image normals = Render(keys, yaw, "test/black", "test/faces", RenderOutput::kWorldNormal, eye);
    const Image colour = Render(keys, yaw, "test/black", "test/faces", RenderOutput::kColor, eye);
    int checked = 0;
    for (int y = 4; y < kSize; y += 8)
      for (int x = 4; x < kSize; x += 8) {
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(normals.At(x, y)[c], n[c], 2e-3) << "normal at " << x << "," << y;
        const glm::dvec3 d = glm::normalize(Direction(x, y, yaw)), r = d - 2 * glm::dot(d, n) * n;
        const glm::dvec3 a = glm::abs(r);
        const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        const double second = axis == 0 ? std::max(a.y, a.z) : axis == 1 ? std::max(a.x, a.z) : std::max(a.x, a.y);
        if (a[axis] - second < 0.1 * a[axis]) continue;  // within a texel or so of a seam
        const int face = 2 * axis + (r[axis] < 0 ? 1 : 0);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(colour.At(x, y)[c], kFaceColours[face][c] / 255.0, 2e-3) << "face " << face << " at " << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 20);
  }
}

// VertexLitGeneric on an OBJ quad (a prop at x = 32 facing the camera, u along +y, v down): the
// scene's tangents (engine/tangents.h: tangent +y, bitangent -z here, the frame of the brush
// front face above), so the same tilted texel gives the same world normal in analysis output 3.
TEST_F(MaterialsTest, ModelNormalMapTurnsTheNormalThroughTheComputedTangents) {
  Texture("bump_tilted", 191, 90, 230, 255, TEXTUREFLAGS_NORMAL);
  WriteText(Materials() / "prop.vmt", "\"VertexLitGeneric\"\n{\n\t\"$basetexture\" \"test/black\"\n\t\"$envmap\" \"env_cubemap\"\n"
                                      "\t\"$bumpmap\" \"test/bump_tilted\"\n}\n");
  // OBJ: counter-clockwise seen from the front (-x), vt with v = 0 at the image bottom.
  WriteText(dir_ / "game" / "models" / "quad.obj", "v 0 -16 -16\nv 0 16 -16\nv 0 16 16\nv 0 -16 16\n"
                                                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn -1 0 0\nusemtl test/prop\n"
                                                   "f 1/1/1 4/4/1 3/3/1 2/2/1\n");
  const std::string prop = "entity\n{\n\t\"id\" \"9\"\n\t\"classname\" \"prop_static\"\n\t\"model\" \"models/quad.obj\"\n"
                           "\t\"origin\" \"32 0 0\"\n\t\"angles\" \"0 0 0\"\n}\n";
  WriteText(Materials() / "wall.vmt", "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"test/black\"\n}\n");
  Diagnostics d;
  auto renderer = Open(dir_, Vmf("", BoxSolid(2, {64, -8192, -512}, {80, 8192, 512}, "test/wall", "32"), prop), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  Camera c;
  c.width = c.height = kSize;
  const Image normals = renderer->Render(c, std::nullopt, false, nullptr, RenderOutput::kWorldNormal).image;
  const glm::dvec3 ts = glm::normalize(glm::dvec3(191, 90, 230) / 255.0 * 2.0 - 1.0);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0, 1, 0) * ts.x + glm::dvec3(0, 0, -1) * ts.y + glm::dvec3(-1, 0, 0) * ts.z);
  // The quad covers y, z in [-16, 16] at x = 32: pixels 24..39 (2 units per pixel at that depth / 2).
  for (const int x : {26, 32, 37})
    for (const int y : {26, 32, 37})
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(normals.At(x, y)[k], n[k], 2e-3) << "normal at " << x << "," << y << " component " << k;
}

// Refract without the refraction: $basetexture x $refracttint (byte 128 decodes to 0.21586), or the
// tint alone without a base, and one warning per material however often it is drawn.
TEST_F(MaterialsTest, RefractDrawsItsTintedBaseWithOneWarning) {
  Texture("grey", 128, 128, 128, 255, 0);
  const double tint[3] = {1.0, 0.5, 0.25};
  for (const bool base : {true, false}) {
    SCOPED_TRACE(base ? "with $basetexture" : "without");
    WriteText(Materials() / "wall.vmt", std::string("\"Refract\"\n{\n") + (base ? "\t\"$basetexture\" \"test/grey\"\n" : "") +
                                            "\t\"$refracttint\" \"[1 .5 .25]\"\n\t\"$normalmap\" \"test/none\"\n}\n");
    Diagnostics d;
    auto renderer = Open(dir_, Vmf("", BoxSolid(2, {64, -8192, -512}, {80, 8192, 512}, "test/wall", "32")), d);
    ASSERT_NE(renderer, nullptr) << d.ToString();
    Camera c;
    c.width = c.height = kSize;
    for (int frame = 0; frame < 2; ++frame) {
      const Image image = renderer->Render(c, std::nullopt, false).image;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.At(32, 32)[k], (base ? 0.21586 : 1.0) * tint[k], 2e-3) << "channel " << k;
    }
    std::string messages = d.ToString();
    messages += renderer->Messages().ToString();
    const std::string warning = "Refract draws its $basetexture x $refracttint";
    ASSERT_NE(messages.find(warning), std::string::npos) << messages;
    EXPECT_EQ(messages.find(warning), messages.rfind(warning)) << "one warning: " << messages;
    EXPECT_EQ(messages.find("error material"), std::string::npos) << messages;
  }
}

}  // namespace
}  // namespace p9
