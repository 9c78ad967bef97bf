// A compiled map drawn with its own light: VRAD's luxels in the linear output pixel for pixel
// (white walls, so a wall pixel is its lightmap), HDR chosen over LDR, the bumped face's flat
// lightmap, displacements through their own lightmap coordinates, unlit faces fullbright, models
// lit by their leaf's ambient samples blended as the engine blends them, and brush entities drawn at their origin and
// angles. The expected values come from the fixture's literals (bsp_lighting_fixture.h) and the
// test's own ray casting through each pixel, not from the renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include <glm/trigonometric.hpp>

#include "bsp_fixture.h"
#include "bsp_render.h"
#include "engine/bsplighting.h"
#include "engine/bspmap.h"
#include "engine/renderer.h"
#include "scratch_dir.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

using test::CameraOf;
using test::PixelRay;

// The fixture's faces and their extents, built in memory by the fixture's own code (no reader).
BspFile FixtureFaces(test::FixtureLighting lighting) {
  BspFile f;
  test::AddRoom(f, "floor");
  test::AddFixtureLightmaps(f, lighting);
  return f;
}

// The ceiling displacement's triangles as the fixture builds them: the 5 x 5 grid from corner
// (-256, -256) with rows along +x and columns along +y, the centre 16 units down, the cells'
// alternating diagonals (CDispInfo).
std::optional<glm::dvec3> HitCeiling(const glm::dvec3& o, const glm::dvec3& d) {
  auto vertex = [](int r, int c) { return glm::dvec3(-256 + 128 * r, -256 + 128 * c, r == 2 && c == 2 ? 240 : 256); };
  std::optional<glm::dvec3> best;
  double nearest = 1e30;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const bool odd = (r * 5 + c) % 2 == 1;
      const std::array<std::array<glm::dvec3, 3>, 2> tris =
          odd ? std::array<std::array<glm::dvec3, 3>, 2>{{{vertex(r, c), vertex(r + 1, c), vertex(r, c + 1)}, {vertex(r, c + 1), vertex(r + 1, c), vertex(r + 1, c + 1)}}}
              : std::array<std::array<glm::dvec3, 3>, 2>{{{vertex(r, c), vertex(r + 1, c), vertex(r + 1, c + 1)}, {vertex(r, c), vertex(r + 1, c + 1), vertex(r, c + 1)}}};
      for (const auto& t : tris) {  // Moller-Trumbore
        const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0], p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-12) continue;
        const glm::dvec3 s = o - t[0];
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) / det, dist = glm::dot(e2, q) / det;
        if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= nearest) continue;
        nearest = dist, best = o + d * dist;
      }
    }
  return best;
}

// Which face pixel (x, y) shows and where (the room's planes, the ceiling's triangles); -1 where
// it is near an edge, on the floor (which reflects) or nowhere.
std::pair<int, glm::dvec3> PixelFace(const Camera& c, int x, int y) {
  const auto [o, d] = PixelRay(c, x, y);
  double nearest = 1e30;
  int face = -1;
  glm::dvec3 at(0.0);
  const std::array<std::pair<int, glm::dvec4>, 5> planes = {{{2, {1, 0, 0, -256}}, {3, {1, 0, 0, 256}}, {4, {0, 1, 0, -256}}, {5, {0, 1, 0, 256}}, {0, {0, 0, 1, 0}}}};
  for (const auto& [index, plane] : planes) {
    const double denom = glm::dot(glm::dvec3(plane), d);
    if (std::abs(denom) < 1e-9) continue;
    const double dist = (plane.w - glm::dot(glm::dvec3(plane), o)) / denom;
    if (dist > 0 && dist < nearest) nearest = dist, face = index, at = o + d * dist;
  }
  if (const auto ceiling = HitCeiling(o, d); ceiling && glm::length(*ceiling - o) < nearest) face = 1, at = *ceiling;
  const double margin = 3;  // keep clear of the edges, where a pixel may show either face
  auto near_edge = [&](double v) { return std::abs(std::abs(v) - 256) < margin; };
  const bool wall_x = face == 2 || face == 3, wall_y = face == 4 || face == 5;
  if (face <= 0 || (!wall_x && near_edge(at.x)) || (!wall_y && near_edge(at.y)) || (face != 1 && (at.z < margin || at.z > 240 - margin)) ||
      std::abs(at.x) > 256 + 1 || std::abs(at.y) > 256 + 1)
    return {-1, at};
  return {face, at};
}

// The fixture's luxels of `face` bilinearly sampled at luxel coordinate q, linear RGB.
glm::dvec3 Luxels(const BspFile& f, int face, glm::dvec2 q, bool hdr) {
  const BspFace& rec = f.faces[static_cast<std::size_t>(face)];
  const int w = rec.lightmap_texture_size_in_luxels[0], h = rec.lightmap_texture_size_in_luxels[1];
  q = glm::clamp(q, glm::dvec2(0.0), glm::dvec2(w, h));
  const int i = std::min(static_cast<int>(std::floor(q.x)), w - 1), j = std::min(static_cast<int>(std::floor(q.y)), h - 1);
  const double fx = q.x - i, fy = q.y - j;
  auto at = [&](int a, int b) {
    const BspColorRGBExp32 c = test::FixtureLuxel(face, 0, a, b, hdr);
    return glm::dvec3(test::FixtureLuxelLinear(c.r, c.exponent), test::FixtureLuxelLinear(c.g, c.exponent), test::FixtureLuxelLinear(c.b, c.exponent));
  };
  return (at(i, j) * (1 - fx) + at(i + 1, j) * fx) * (1 - fy) + (at(i, j + 1) * (1 - fx) + at(i + 1, j + 1) * fx) * fy;
}

// Where a world point falls in its face's lightmap: the texinfo's vectors for a brush face, the
// grid's corner mapping for the displaced ceiling (corner 0 (-256, -256) at luxel (0, 0), corner
// 1 (256, -256) at (0, h), corner 3 (-256, 256) at (w, 0)).
glm::dvec2 LuxelOf(const BspFile& f, int face, const glm::dvec3& p) {
  const BspFace& rec = f.faces[static_cast<std::size_t>(face)];
  if (face == 1)
    return {(p.y + 256) / 512 * rec.lightmap_texture_size_in_luxels[0], (p.x + 256) / 512 * rec.lightmap_texture_size_in_luxels[1]};
  const glm::dvec2 q = test::FixtureLuxelCoord(f.texinfo[static_cast<std::size_t>(rec.texinfo)], p);
  return q - glm::dvec2(rec.lightmap_texture_mins_in_luxels[0], rec.lightmap_texture_mins_in_luxels[1]);
}

TEST(BspLighting, WallsShowTheirLuxelsInTheLinearOutput) {
  for (const auto lighting : {test::FixtureLighting::kBoth, test::FixtureLighting::kLdr}) {
    const bool hdr = lighting == test::FixtureLighting::kBoth;
    const std::string what = hdr ? "hdr" : "ldr";
    const auto dir = test::ScratchDir("bsp_tests", "luxels_" + what);
    test::BspFixtureOptions o;
    o.lighting = lighting;
    const test::BspFixture fx = test::WriteBspFixture(dir, o);
    Diagnostics d;
    auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), d);
    ASSERT_NE(renderer, nullptr) << d.ToString();
    const BspFile faces = FixtureFaces(lighting);
    std::array<int, 6> seen{};
    for (const char* view : {"view_main", "view_bumped", "view_up"}) {
      const Camera camera = CameraOf(*renderer, view, 96, 72);
      const Image image = renderer->Render(camera, std::nullopt, false).image;
      for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
          const auto [face, at] = PixelFace(camera, x, y);
          if (face < 0) continue;
          const glm::dvec3 want = face == test::kFixtureUnlitFace ? glm::dvec3(1.0) : Luxels(faces, face, LuxelOf(faces, face, at), hdr);
          const float* p = image.At(x, y);
          for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(p[k], want[k], 0.01 + 0.01 * want[k]) << what << " " << view << " pixel " << x << "," << y << " face " << face << " at " << at.x
                                                              << "," << at.y << "," << at.z << " channel " << k;
          ++seen[static_cast<std::size_t>(face)];
        }
    }
    for (int face = 1; face < 6; ++face) EXPECT_GT(seen[static_cast<std::size_t>(face)], 50) << what << " face " << face;
  }
}

TEST(BspLighting, SummaryNamesTheLumpsTheFacesAndTheStyles) {
  struct Case {
    test::FixtureLighting lighting;
    BspLightingSource source;
    int lit;
  };
  for (const Case c : {Case{test::FixtureLighting::kNone, BspLightingSource::kNone, 0}, Case{test::FixtureLighting::kLdr, BspLightingSource::kLdr, 5},
                       Case{test::FixtureLighting::kHdr, BspLightingSource::kHdr, 5}, Case{test::FixtureLighting::kBoth, BspLightingSource::kHdr, 5}}) {
    test::BspFixtureOptions o;
    o.lighting = c.lighting;
    const test::BspFixture fx = test::WriteBspFixture(test::ScratchDir("bsp_tests", "summary_" + std::to_string(static_cast<int>(c.lighting))), o);
    Diagnostics d;
    const auto map = ReadBspMap(fx.bsp, d);
    ASSERT_TRUE(map.has_value()) << d.ToString();
    EXPECT_FALSE(d.HasErrors()) << d.ToString();
    const BspLightingSummary s = SummarizeBspLighting(map->file);
    EXPECT_EQ(s.source, c.source) << static_cast<int>(c.lighting);
    EXPECT_EQ(s.faces_lit, c.lit) << "six faces, one unlit";
    EXPECT_EQ(s.styles, c.lighting == test::FixtureLighting::kNone ? std::vector<int>{} : std::vector<int>({0, 5}));
  }
}

// The fixture's samples of `leaf` blended at `p` as the engine does (Mod_LeafAmbientColorAtPos):
// each weighted by 1 / (squared distance + 1), its position mins + (maxs - mins) * byte / 255.
std::array<glm::dvec3, 6> BlendedCube(int leaf, const glm::dvec3& p) {
  struct Sample {
    int index;
    glm::dvec3 bytes;
  };
  const glm::dvec3 lo = leaf == 1 ? glm::dvec3(0, -256, 0) : glm::dvec3(-256, -256, 0), hi = leaf == 1 ? glm::dvec3(256, 256, 256) : glm::dvec3(0, 256, 256);
  const std::vector<Sample> samples = leaf == 1 ? std::vector<Sample>{{0, {100, 128, 32}}, {1, {255, 0, 255}}} : std::vector<Sample>{{0, {128, 128, 128}}};
  std::array<glm::dvec3, 6> sum{};
  double total = 0;
  for (const Sample& s : samples) {
    const glm::dvec3 at = lo + (hi - lo) * (s.bytes / 255.0);
    const double w = 1.0 / (glm::dot(p - at, p - at) + 1.0);
    const BspCompressedLightCube cube = test::FixtureCube(leaf, s.index, true);
    for (std::size_t k = 0; k < 6; ++k) {
      const BspColorRGBExp32& e = cube.color[k];
      sum[k] += w * glm::dvec3(test::FixtureLuxelLinear(e.r, e.exponent), test::FixtureLuxelLinear(e.g, e.exponent), test::FixtureLuxelLinear(e.b, e.exponent));
    }
    total += w;
  }
  for (glm::dvec3& v : sum) v /= total;
  return sum;
}

// c5..c10: the ambient cube (SETPIXELSHADERAMBIENTLIGHTCUBE), +X -X +Y -Y +Z -Z.
void ExpectAmbientCube(const RenderedView& view, const std::string& material, const std::array<glm::dvec3, 6>& want, const std::string& what) {
  int draws = 0;
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    if (view.draws[i].material != material) continue;
    ++draws;
    for (int k = 0; k < 6; ++k) {
      const TracedConstant* c = test::PixelConstant(view.trace[i], 5 + k);
      ASSERT_NE(c, nullptr) << what << " c" << 5 + k;
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c->value[static_cast<std::size_t>(ch)], want[static_cast<std::size_t>(k)][ch], 1e-5) << what << " face " << k;
    }
  }
  EXPECT_GT(draws, 0) << what;
}

TEST(BspLighting, APropTakesItsLeafsAmbientSamplesBlended) {
  const auto dir = test::ScratchDir("bsp_tests", "leaf_ambient");
  test::BspFixtureOptions o;
  o.lighting = test::FixtureLighting::kBoth;
  o.tree = true, o.prop = true;
  const test::BspFixture fx = test::WriteBspFixture(dir, o);
  Diagnostics d;
  auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  const Camera camera = CameraOf(*renderer, "view_main", 32, 24);
  // The cube's lighting origin is its bounds' centre, 8 units above its origin. At (100, 100, 32) it
  // is in leaf 1 (x >= 0), whose two samples blend; the HDR lumps, as the map has both.
  ExpectAmbientCube(renderer->Render(camera, std::nullopt, true), "p9/cube", BlendedCube(1, {100, 100, 32}), "leaf 1");
  ASSERT_TRUE(renderer->GetScene().MoveProp("p9_cube", glm::vec3(-100, 100, 24)));
  ExpectAmbientCube(renderer->Render(camera, std::nullopt, true), "p9/cube", BlendedCube(2, {-100, 100, 32}), "leaf 2 (one sample)");
  ASSERT_TRUE(renderer->GetScene().MoveProp("p9_cube", glm::vec3(240, -240, 230)));
  ExpectAmbientCube(renderer->Render(camera, std::nullopt, true), "p9/cube", BlendedCube(1, {240, -240, 238}), "leaf 1, far corner");
}

TEST(BspLighting, ABrushEntityIsDrawnAtItsOriginAndAngles) {
  const auto dir = test::ScratchDir("bsp_tests", "brush_entity");
  test::BspFixtureOptions o;
  o.brush_entity = true;
  const test::BspFixture fx = test::WriteBspFixture(dir, o);
  Diagnostics d;
  auto renderer = Renderer::Open(test::FixtureSetup(fx, dir / "cache"), d);
  ASSERT_NE(renderer, nullptr) << d.ToString();
  // Model space x 4..36, y -8..8, z 0; yaw 90 then the origin (0, 0, 100): x -8..8, y 4..36, z 100.
  glm::dvec3 lo(1e30), hi(-1e30);
  int panel = 0;
  for (const auto& t : renderer->GetScene().Triangles())
    for (const glm::vec3& v : t)
      if (std::abs(v.z - 100.0f) < 1e-3f) lo = glm::min(lo, glm::dvec3(v)), hi = glm::max(hi, glm::dvec3(v)), ++panel;
  ASSERT_EQ(panel, 6) << "the panel's two triangles, at z = 100";
  EXPECT_NEAR(lo.x, -8, 1e-4);
  EXPECT_NEAR(hi.x, 8, 1e-4);
  EXPECT_NEAR(lo.y, 4, 1e-4);
  EXPECT_NEAR(hi.y, 36, 1e-4);
  // Its draw belongs to the func_brush, not to worldspawn.
  const RenderedView view = renderer->Render(CameraOf(*renderer, "view_up", 32, 24), std::nullopt, true);
  bool drawn = false;
  for (const SceneDraw& draw : view.draws)
    if (draw.entity.classname == "func_brush") drawn = draw.entity.targetname == "p9_panel" && draw.entity.id == 40;
  EXPECT_TRUE(drawn) << "a draw owned by func_brush p9_panel (hammerid 40)";
}

}  // namespace
}  // namespace p9

namespace p9 {
namespace {

// World lights as the shaders' lights (dworldlight_t -> InstanceLight), field by field: VRAD's
// 0..255 intensity over 255, the three attenuation terms, a spot's cones and axis, the sky light
// as the directional sun; sky ambient is the leaf samples' business.
TEST(BspLighting, WorldLightsBecomeTheShadersLights) {
  BspWorldLight point;
  point.type = BspEmitType::kPoint;
  point.origin = {10, 20, 30}, point.intensity = {510, 255, 0};
  point.constant_attn = 0.5f, point.linear_attn = 0.25f, point.quadratic_attn = 0.125f, point.radius = 300;
  const std::optional<InstanceLight> p = InstanceLightFromWorldLight(point);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, LightKind::kPoint);
  EXPECT_EQ(p->color, (std::array<float, 3>{2.0f, 1.0f, 0.0f}));
  EXPECT_EQ(p->position, (std::array<float, 3>{10, 20, 30}));
  EXPECT_EQ(p->attenuation, (std::array<float, 3>{0.5f, 0.25f, 0.125f}));
  EXPECT_EQ(p->range, 300.0f);

  BspWorldLight spot = point;
  spot.type = BspEmitType::kSpotlight;
  spot.normal = {0, 0, -1}, spot.stopdot = 0.9f, spot.stopdot2 = 0.7f, spot.exponent = 2;
  const std::optional<InstanceLight> s = InstanceLightFromWorldLight(spot);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->kind, LightKind::kSpot);
  EXPECT_EQ(s->direction, (std::array<float, 3>{0, 0, -1}));
  EXPECT_EQ(s->inner_cos, 0.9f);
  EXPECT_EQ(s->outer_cos, 0.7f);
  EXPECT_EQ(s->exponent, 2.0f);

  BspWorldLight sun;
  sun.type = BspEmitType::kSkylight;
  sun.normal = {0.6f, 0, -0.8f}, sun.intensity = {255, 255, 255};
  const std::optional<InstanceLight> d = InstanceLightFromWorldLight(sun);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->kind, LightKind::kDirectional);
  EXPECT_EQ(d->direction, (std::array<float, 3>{0.6f, 0, -0.8f}));
  EXPECT_EQ(d->color, (std::array<float, 3>{1, 1, 1}));

  BspWorldLight ambient;
  ambient.type = BspEmitType::kSkyAmbient;
  EXPECT_FALSE(InstanceLightFromWorldLight(ambient).has_value());
}

// A model's lights in a compiled map are the map's world lights (the HDR lump when it has one),
// never its light entities; the sky ambient light is left out.
TEST(BspLighting, AModelTakesTheStrongestWorldLightsOfTheChosenLumps) {
  BspFile f;
  test::AddRoom(f, "floor");
  test::AddFixtureLightmaps(f, test::FixtureLighting::kBoth);
  test::AddFixtureTree(f, test::FixtureLighting::kBoth);
  BspWorldLight near_light, far_light, sky_ambient;
  near_light.origin = {100, 100, 100}, near_light.intensity = {255, 255, 255}, near_light.quadratic_attn = 1;
  far_light = near_light, far_light.origin = {-250, -250, 250};
  sky_ambient.type = BspEmitType::kSkyAmbient;
  f.hdr.worldlights = {far_light, near_light, sky_ambient};
  f.ldr.worldlights = {far_light};
  const BspModelLighting lighting(f, BspLightingSource::kHdr);
  EXPECT_EQ(lighting.WorldLights().size(), 2u) << "the sky ambient light is left out";
  InstanceContext instance;
  lighting.Light({100, 100, 32}, {}, instance);
  ASSERT_FALSE(instance.lights.empty());
  EXPECT_EQ(instance.lights[0].position, (std::array<float, 3>{100, 100, 100})) << "the nearer light is the strongest";
  const std::array<glm::dvec3, 6> want = BlendedCube(1, {100, 100, 32});
  for (std::size_t k = 0; k < 6; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(instance.ambient_cube[k][static_cast<std::size_t>(c)], want[k][c], 1e-5) << "face " << k;
}

}  // namespace
}  // namespace p9

namespace p9 {
namespace {

// The page's texel a vertex reads (its uv is a texel centre).
glm::vec3 TexelAt(const Lightmap& page, const glm::vec2& uv) {
  const int x = static_cast<int>(uv.x * static_cast<float>(page.width)), y = static_cast<int>(uv.y * static_cast<float>(page.height));
  const float* t = &page.texels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(page.width) + static_cast<std::size_t>(x)) * 4];
  return {t[0], t[1], t[2]};
}

// SURF_NOLIGHT faces are fullbright even with luxels of their own, as the engine draws them; a
// face whose styles lack style 0 is black (nothing static lights it).
TEST(BspLighting, NoLightFacesAreFullbrightAndFacesWithoutStyleZeroBlack) {
  BspFile f = FixtureFaces(test::FixtureLighting::kLdr);
  f.texinfo[static_cast<std::size_t>(f.faces[3].texinfo)].flags |= kSurfNoLight;
  f.faces[0].styles = {5, 255, 255, 255};  // the floor: only a switchable style
  BuildTexdataStrings(f);
  const std::vector<BspDrawFace> faces = BuildBspFaces(f);
  std::string error;
  const std::optional<BspLightmapPage> page = BuildBspLightmap(f, faces, error);
  ASSERT_TRUE(page.has_value()) << error;
  int checked = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (faces[i].face != 3 && faces[i].face != 0 && faces[i].face != 2) continue;
    for (const glm::vec2& uv : page->uvs[i]) {
      const glm::vec3 t = TexelAt(page->page, uv);
      const glm::vec3 want = faces[i].face == 3 ? glm::vec3(1.0f) : glm::vec3(0.0f);
      if (faces[i].face == 2) {
        EXPECT_LT(t.x, 1.0f) << "a lit face reads its own luxels";
        EXPECT_GT(t.x, 0.0f) << "a lit face reads its own luxels";
      } else {
        EXPECT_EQ(t, want) << (faces[i].face == 3 ? "SURF_NOLIGHT" : "no style 0");
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
  EXPECT_EQ(page->summary.faces_lit, 3) << "six faces: one unlit, one SURF_NOLIGHT, one without style 0";
}

}  // namespace
}  // namespace p9
