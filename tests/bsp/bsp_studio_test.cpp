// Studio models in a compiled map: the sprp lump's static props drawn from their .mdl/.vvd/.dx90.vtx
// in the pakfile, at their origins and angles (the block is asymmetric on every axis, and each prop
// is turned about one: the expected boxes are worked out by hand from Source's AngleMatrix), with
// the skin the lump asks for, lit by VRAD's sp_hdr_N.vhv colours, reflecting their cubemap sample,
// and present in buildcubemaps' captures. Pixels are checked against the test's own ray casting.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>

#include "bsp_fixture.h"
#include "bsp_render.h"
#include "engine/renderer.h"
#include "reference/reference.h"
#include "scratch_dir.h"
#include "trace_lookup.h"

namespace p9 {
namespace {

using test::CameraOf;
using test::PixelRay;

struct Box {
  glm::dvec3 lo, hi;
  // World axis (0..2, sign) of model +X, +Y, +Z: the turn, by hand.
  std::array<std::pair<int, int>, 3> axis;
};

// Model box x 0..32, y 0..16, z 0..8 at each prop's origin and angles (bsp_fixture.h):
//  0: yaw 90 at (100, 100, 0): +X -> +Y, +Y -> -X, +Z -> +Z;
//  1: pitch 90 at (-100, 100, 40): forward looks down, +X -> -Z, +Y -> +Y, +Z -> +X;
//  2: roll 90 at (100, -100, 0): +X -> +X, +Y (left) -> +Z, +Z (up) -> -Y.
const std::array<Box, 3> kBoxes = {{{{84, 100, 0}, {100, 132, 8}, {{{1, 1}, {0, -1}, {2, 1}}}},
                                    {{-100, 100, 8}, {-92, 116, 40}, {{{2, -1}, {1, 1}, {0, 1}}}},
                                    {{100, -108, 0}, {132, -100, 16}, {{{0, 1}, {2, 1}, {1, -1}}}}}};

struct Hit {
  int box = -1;
  double t = 0;
  int world_axis = 0, sign = 0;  // the face's outward normal
};

// Slab intersection of the ray with every box; the nearest.
Hit CastBoxes(const glm::dvec3& o, const glm::dvec3& d) {
  Hit best;
  best.t = 1e30;
  for (int b = 0; b < 3; ++b) {
    const Box& box = kBoxes[static_cast<std::size_t>(b)];
    double near = -1e30, far = 1e30;
    int axis = 0, sign = 0;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (o[k] < box.lo[k] || o[k] > box.hi[k]) near = 1e30;
        continue;
      }
      double t0 = (box.lo[k] - o[k]) / d[k], t1 = (box.hi[k] - o[k]) / d[k];
      int s = -1;
      if (t0 > t1) std::swap(t0, t1), s = 1;
      if (t0 > near) near = t0, axis = k, sign = s;
      far = std::min(far, t1);
    }
    if (near <= far && near > 0 && near < best.t) best = {b, near, axis, sign};
  }
  return best;
}

// The model face (CubeMesh order +X -X +Y -Y +Z -Z) that shows as world face (axis, sign) of box b.
int ModelFace(int b, int axis, int sign) {
  for (int m = 0; m < 3; ++m)
    if (kBoxes[static_cast<std::size_t>(b)].axis[static_cast<std::size_t>(m)].first == axis)
      return 2 * m + (kBoxes[static_cast<std::size_t>(b)].axis[static_cast<std::size_t>(m)].second == sign ? 0 : 1);
  return -1;
}

// Which box and face pixel (x, y) shows, when its centre and four corners agree; nullopt near an edge.
std::optional<Hit> PixelHit(const Camera& c, int x, int y) {
  const auto [o, d] = PixelRay(c, x, y);
  const Hit centre = CastBoxes(o, d);
  for (const auto& [dx, dy] : {std::pair{0.05, 0.05}, {0.95, 0.05}, {0.05, 0.95}, {0.95, 0.95}}) {
    const auto [co, cd] = PixelRay(c, x + dx, y + dy);
    const Hit corner = CastBoxes(co, cd);
    if (corner.box != centre.box || (centre.box >= 0 && (corner.world_axis != centre.world_axis || corner.sign != centre.sign)))
      return std::nullopt;
  }
  return centre;
}

struct StudioMap {
  std::filesystem::path dir;
  test::BspFixture fx;
  Diagnostics d;
  std::unique_ptr<Renderer> renderer;
};

// The fixture with the studio blocks, VRAD's lighting and the tree, written into a scratch folder
// of its own and opened as `parallax9 render MAP.bsp --game GAME` opens it; `rebuild`: with its
// cubemaps built by parallax9's buildcubemaps at 128 texels.
std::unique_ptr<StudioMap> OpenStudioMap(const std::string& name, bool rebuild = false) {
  auto m = std::make_unique<StudioMap>();
  m->dir = test::ScratchDir("bsp_tests", name);
  test::BspFixtureOptions o;
  o.studio = true;
  o.lighting = test::FixtureLighting::kBoth;
  o.tree = true;
  m->fx = test::WriteBspFixture(m->dir, o);
  RenderSetup setup = test::FixtureSetup(m->fx, m->dir / "cache");
  setup.rebuild_cubemaps = rebuild;
  if (rebuild) setup.cubemap_size = 128;
  m->renderer = Renderer::Open(setup, m->d);
  return m;
}

TEST(BspStudio, StaticPropsStandAtTheirOriginsAndAnglesAsAngleMatrixTurnsThem) {
  const auto map = OpenStudioMap("studio_turns");
  ASSERT_NE(map->renderer, nullptr) << map->d.ToString();
  Renderer& renderer = *map->renderer;
  const Diagnostics& d = map->d;
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_EQ(d.ToString().find("not drawn"), std::string::npos) << d.ToString();
  const auto triangles = renderer.GetScene().Triangles();
  for (std::size_t b = 0; b < kBoxes.size(); ++b) {
    glm::dvec3 lo(1e30), hi(-1e30);
    int corners = 0;
    for (const auto& t : triangles)
      for (const glm::vec3& v : t)
        if (glm::all(glm::greaterThan(glm::dvec3(v), kBoxes[b].lo - 0.01)) && glm::all(glm::lessThan(glm::dvec3(v), kBoxes[b].hi + 0.01)))
          lo = glm::min(lo, glm::dvec3(v)), hi = glm::max(hi, glm::dvec3(v)), ++corners;
    EXPECT_EQ(corners, 36) << "prop " << b << ": the block's 12 triangles";
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(lo[k], kBoxes[b].lo[k], 1e-3) << "prop " << b << " axis " << k;
      EXPECT_NEAR(hi[k], kBoxes[b].hi[k], 1e-3) << "prop " << b << " axis " << k;
    }
  }
}

TEST(BspStudio, TheirPixelsAreTheirProjectedSilhouettes) {
  const auto map = OpenStudioMap("studio_silhouette");
  ASSERT_NE(map->renderer, nullptr) << map->d.ToString();
  Renderer& renderer = *map->renderer;
  std::array<int, 3> covered{};
  for (int view = 0; view < 3; ++view) {
    const Camera camera = CameraOf(renderer, "view_prop" + std::to_string(view), 128, 96);
    const Image positions = renderer.Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
    int checked = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        const std::optional<Hit> hit = PixelHit(camera, x, y);
        if (!hit) continue;
        ++checked;
        const float* p = &positions.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x)) * 4];
        const glm::dvec3 drawn(p[0], p[1], p[2]);
        if (hit->box >= 0) {
          ++covered[static_cast<std::size_t>(hit->box)];
          const auto [o, dir_] = PixelRay(camera, x, y);
          EXPECT_LT(glm::length(drawn - (o + dir_ * hit->t)), 0.1) << "view " << view << " pixel " << x << "," << y << " on prop " << hit->box;
        } else {
          for (const Box& b : kBoxes)
            EXPECT_FALSE(glm::all(glm::greaterThan(drawn, b.lo - 0.5)) && glm::all(glm::lessThan(drawn, b.hi + 0.5)))
                << "view " << view << " pixel " << x << "," << y << " shows a prop where its ray misses them all";
        }
      }
    EXPECT_GT(checked, camera.width * camera.height * 8 / 10) << "view " << view;
  }
  for (int b = 0; b < 3; ++b) EXPECT_GT(covered[static_cast<std::size_t>(b)], 60) << "prop " << b << " is in view";
}

TEST(BspStudio, APropVradLitShowsItsHdrVertexColours) {
  const auto map = OpenStudioMap("studio_vhv");
  ASSERT_NE(map->renderer, nullptr) << map->d.ToString();
  Renderer& renderer = *map->renderer;
  const Diagnostics& d = map->d;
  // Props 1 and 2 have no .vhv of their own.
  EXPECT_NE(d.ToString().find("2 static props have no sp_hdr_N.vhv vertex light in the pakfile"), std::string::npos) << d.ToString();
  const Camera camera = CameraOf(renderer, "view_prop0", 64, 48);
  const Image image = renderer.Render(camera, std::nullopt, false).image;
  int faces_seen = 0;
  std::array<bool, 6> seen{};
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const std::optional<Hit> hit = PixelHit(camera, x, y);
      if (!hit || hit->box != 0) continue;
      const int face = ModelFace(0, hit->world_axis, hit->sign);
      ASSERT_GE(face, 0);
      seen[static_cast<std::size_t>(face)] = true;
      const double want = test::BlockFaceLight(face);  // the white base times the decoded byte, nothing else
      const float* p = &image.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x)) * 4];
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(p[ch], want, 0.005 * want + 1e-3) << "pixel " << x << "," << y << " face " << face;
    }
  for (bool s : seen) faces_seen += s ? 1 : 0;
  EXPECT_GE(faces_seen, 2) << "faces of different bytes in view";
}

TEST(BspStudio, TheSkinPicksTheMaterialAndTheChromeOneReflectsItsSample) {
  const auto map = OpenStudioMap("studio_skin");
  ASSERT_NE(map->renderer, nullptr) << map->d.ToString();
  Renderer& renderer = *map->renderer;
  const RenderedView view = renderer.Render(CameraOf(renderer, "view_main", 32, 24), std::nullopt, true);
  std::map<int, std::string> material_of;  // static prop index -> its draw's material
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    const SceneDraw& draw = view.draws[i];
    if (draw.entity.classname != "static_prop") continue;
    material_of[draw.entity.id] = draw.material;
    const TracedTexture* cube = test::CubeTexture(view.trace[i]);
    if (draw.material == "models/p9/block_chrome") {
      ASSERT_NE(cube, nullptr) << "the chrome skin samples a cubemap";
      EXPECT_NE(cube->name.find(map->fx.cubemap), std::string::npos) << cube->name;
      const TracedConstant* origin = test::PixelConstant(view.trace[i], 21);  // c21: the sample's origin
      ASSERT_NE(origin, nullptr);
      EXPECT_NEAR(origin->value[0], 0, 1e-4);
      EXPECT_NEAR(origin->value[1], 0, 1e-4);
      EXPECT_NEAR(origin->value[2], 64, 1e-4);
    } else {
      EXPECT_EQ(cube, nullptr) << draw.material;
    }
  }
  EXPECT_EQ(material_of[0], "models/p9/block") << "skin 0, found in the second $cdmaterials folder";
  EXPECT_EQ(material_of[1], "models/p9/block_chrome") << "m_Skin 1";
  EXPECT_EQ(material_of[2], "models/p9/block");
}

TEST(BspStudio, BuildcubemapsCapturesTheStaticProps) {
  const auto map = OpenStudioMap("studio_capture", true);
  ASSERT_NE(map->renderer, nullptr) << map->d.ToString();
  const std::filesystem::path& dir = map->dir;
  std::string error;
  const auto cube = CubeImage::Read(dir / "cache" / "cubemaps" / "c0_0_64.exr", &error);
  ASSERT_TRUE(cube) << error;
  // From the sample's origin, the direction to prop 0's top face centre meets the block's top
  // (model +Z, its byte 120), where without it the floor would show.
  const glm::dvec3 origin(0, 0, 64), top(92, 116, 8);
  const Hit hit = CastBoxes(origin, glm::normalize(top - origin + glm::dvec3(0, 0, 0.5)));
  ASSERT_EQ(hit.box, 0);
  const int face = ModelFace(0, hit.world_axis, hit.sign);
  const glm::vec3 seen = cube->Sample(top - origin + glm::dvec3(0, 0, 0.5));
  EXPECT_NEAR(seen.r, test::BlockFaceLight(face), 0.01 * test::BlockFaceLight(face)) << "face " << face;
  EXPECT_NEAR(seen.g, test::BlockFaceLight(face), 0.01 * test::BlockFaceLight(face));
}

}  // namespace
}  // namespace p9
