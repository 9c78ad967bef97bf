// The lightmap bake (engine/lightmap.h) and the light model it shares with the pixel shader, against
// hand-computed lighting (VRAD's direct formulas worked by hand), against its own page read back
// the way a bilinear sampler reads it, and with shadows and sky traced.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "engine/lightmap.h"
#include "map_builders.h"
#include "scenelights.h"

namespace p9 {
namespace {

constexpr double kPi = std::numbers::pi;

InstanceLight Point(glm::vec3 position, std::array<float, 3> attenuation = {0, 0, 1}, std::array<float, 3> colour = {1.0f, 0.5f, 0.25f}) {
  InstanceLight l;
  l.position = {position.x, position.y, position.z};
  l.color = colour;
  l.attenuation = attenuation;
  return l;
}

// A spot at (0, 0, 100) pointing straight down: inner 30, outer 45 degrees, exponent 2, no falloff.
InstanceLight Spot() {
  InstanceLight l = Point({0, 0, 100}, {1, 0, 0}, {1, 1, 1});
  l.kind = LightKind::kSpot;
  l.direction = {0, 0, -1};
  l.inner_cos = static_cast<float>(std::cos(30 * kPi / 180)), l.outer_cos = static_cast<float>(std::cos(45 * kPi / 180));
  l.exponent = 2;
  return l;
}

InstanceLight Sun(glm::dvec3 travel, std::array<float, 3> colour = {2, 2, 2}) {
  InstanceLight l;
  l.kind = LightKind::kDirectional;
  const glm::dvec3 d = glm::normalize(travel);
  l.direction = {static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)};
  l.color = colour;
  return l;
}

// The per-pixel context with a uniform ambient cube, and the bake's matching lighting.
InstanceContext PerPixel(const std::vector<InstanceLight>& lights, float ambient = 0.1f) {
  InstanceContext c;
  for (auto& face : c.ambient_cube) face = {ambient, ambient, ambient};
  c.lights = lights;
  return c;
}
BakeLighting Bake(const std::vector<InstanceLight>& lights, float ambient = 0.1f, bool sky = false) {
  return {lights, {ambient, ambient, ambient}, sky};
}

// Bilinear filtering of the page at uv, clamped (the sampler's state), texel centres at +0.5.
glm::dvec3 Bilinear(const Lightmap& page, glm::vec2 uv) {
  const double x = double{uv.x} * page.width - 0.5, y = double{uv.y} * page.height - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    i = std::clamp(i, 0, page.width - 1), j = std::clamp(j, 0, page.height - 1);
    const float* t = &page.texels[(static_cast<std::size_t>(j) * static_cast<std::size_t>(page.width) + static_cast<std::size_t>(i)) * 4];
    return glm::dvec3(t[0], t[1], t[2]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// The page at world point p of triangle k (its barycentric uv).
glm::dvec3 PageAt(const std::vector<LightmapTriangle>& triangles, const Lightmap& page, std::size_t k, const glm::dvec3& p) {
  const auto& t = triangles[k];
  const glm::dvec3 a(t.position[0]), e1 = glm::dvec3(t.position[1]) - a, e2 = glm::dvec3(t.position[2]) - a, q = p - a;
  const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2), d20 = glm::dot(q, e1), d21 = glm::dot(q, e2);
  const double den = d00 * d11 - d01 * d01, v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  const glm::dvec2 uv = (1 - v - w) * glm::dvec2(page.uvs[k][0]) + v * glm::dvec2(page.uvs[k][1]) + w * glm::dvec2(page.uvs[k][2]);
  return Bilinear(page, glm::vec2(uv));
}

LightmapTriangle Tri(glm::vec3 a, glm::vec3 b, glm::vec3 c, int face = -1) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  return {{a, b, c}, {n, n, n}, face};
}
// A square in z = `z` from lo to hi (x, y), facing +z (or -z), two triangles of one face.
void Square(std::vector<LightmapTriangle>& out, glm::vec2 lo, glm::vec2 hi, float z, bool up, int face) {
  const glm::vec3 a(lo.x, lo.y, z), b(hi.x, lo.y, z), c(hi.x, hi.y, z), d(lo.x, hi.y, z);
  if (up) {
    out.push_back(Tri(a, b, c, face)), out.push_back(Tri(a, c, d, face));
  } else {
    out.push_back(Tri(a, c, b, face)), out.push_back(Tri(a, d, c, face));
  }
}

TEST(LightModel, APointLightIsColourTimesLambertOverTheAttenuationPolynomial) {
  // 100 units below a light with (c, l, q) = (1, 0.01, 0.0001): 1 / (1 + 1 + 1), normal up.
  const InstanceLight l = Point({0, 0, 100}, {1, 0.01f, 0.0001f});
  const glm::dvec3 up = LightContribution(l, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(up.x, 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(up.y, 0.5 / 3.0, 1e-6);
  EXPECT_NEAR(up.z, 0.25 / 3.0, 1e-6);
  // 100 units along x at the same height, normal (0.6, 0, 0.8): d = 141.42, cos = (-60 + 80) / d.
  const double d = 100.0 * std::sqrt(2.0);
  const glm::dvec3 tilted = LightContribution(l, {100, 0, 0}, {0.6, 0, 0.8});
  EXPECT_NEAR(tilted.x, (20.0 / d) / (1 + 0.01 * d + 0.0001 * d * d), 1e-6);
  // Facing away: nothing; closer than 1 unit: d counts as 1 (VRAD), 1 / (1 + 0.01 + 0.0001).
  EXPECT_EQ(LightContribution(l, {0, 0, 0}, {0, 0, -1}).x, 0.0);
  EXPECT_NEAR(LightContribution(l, {0, 0, 99.5}, {0, 0, 1}).x, 1.0 / 1.0101, 1e-6);
}

TEST(LightModel, ASpotIsFullInsideItsInnerConeFringedBetweenAndDarkOutside) {
  const InstanceLight s = Spot();
  // Straight below: the axis cosine 1, Lambert 1.
  EXPECT_NEAR(LightContribution(s, {0, 0, 0}, {0, 0, 1}).x, 1.0, 1e-6);
  // 20 degrees off the axis (inside the inner cone): cos 20 (Lambert on the floor) x cos 20 (VRAD's
  // spot factor).
  const double c20 = std::cos(20 * kPi / 180);
  EXPECT_NEAR(LightContribution(s, {100 * std::tan(20 * kPi / 180), 0, 0}, {0, 0, 1}).x, c20 * c20, 1e-6);
  // 40 degrees: between the cones, the fringe ((cos 40 - cos 45) / (cos 30 - cos 45))^2 too.
  const double c40 = std::cos(40 * kPi / 180), c45 = std::cos(45 * kPi / 180), c30 = std::cos(30 * kPi / 180);
  const double fringe = std::pow((c40 - c45) / (c30 - c45), 2.0);
  EXPECT_NEAR(LightContribution(s, {100 * std::tan(40 * kPi / 180), 0, 0}, {0, 0, 1}).x, c40 * c40 * fringe, 1e-6);
  // 50 degrees: outside the outer cone.
  EXPECT_EQ(LightContribution(s, {100 * std::tan(50 * kPi / 180), 0, 0}, {0, 0, 1}).x, 0.0);
}

TEST(LightModel, TheSunHasNoFalloff) {
  const InstanceLight sun = Sun({0, -1, -1});  // travelling down at 45 degrees
  EXPECT_NEAR(LightContribution(sun, {5000, 9000, -300}, {0, 0, 1}).x, 2.0 * std::sqrt(0.5), 1e-6);
  EXPECT_EQ(LightContribution(sun, {0, 0, 0}, {0, 0, -1}).x, 0.0);
}

TEST(LightModel, OnlyTheFirstFourLightsCountPerPixel) {
  std::vector<InstanceLight> lights(6, Point({0, 0, 100}));
  const double one = DiffuseLighting(PerPixel({lights[0]}, 0), {0, 0, 0}, {0, 0, 1}).x;
  EXPECT_NEAR(DiffuseLighting(PerPixel(lights, 0), {0, 0, 0}, {0, 0, 1}).x, 4 * one, 1e-9);
}

// ---- Entity keys (CollectLights) ----

VmfEntity Entity(int id, const std::string& classname, std::vector<VmfKeyValue> keys) {
  VmfEntity e;
  e.id = id, e.classname = classname, e.keys = std::move(keys);
  return e;
}

SceneLights Collect(std::vector<VmfEntity> entities, Diagnostics& d) {
  VmfMap map = test::EmptyMap("lights.vmf");
  map.entities = std::move(entities);
  return CollectLights(map, d);
}

TEST(LightKeys, ColourIsGammaToLinearTimesBrightnessAndTheQuadraticIsRightAt100Units) {
  // "_light" "128 255 64 200", quadratic 1: VRAD's intensity (128/255)^2.2 * 255 * 200/255 * 100^2,
  // and a luxel 100 units away facing it gets that over 100^2 and over 255.
  Diagnostics d;
  const SceneLights s = Collect({Entity(1, "light", {{"origin", "0 0 100"}, {"_light", "128 255 64 200"}, {"_quadratic_attn", "1"}})}, d);
  ASSERT_TRUE(d.Empty()) << d.ToString();
  ASSERT_EQ(s.lights.size(), 1u);
  const glm::dvec3 at100 = LightContribution(s.lights[0], {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(at100.x, std::pow(128.0 / 255.0, 2.2) * 200.0 / 255.0, 1e-6);
  EXPECT_NEAR(at100.y, 200.0 / 255.0, 1e-6);
  EXPECT_NEAR(at100.z, std::pow(64.0 / 255.0, 2.2) * 200.0 / 255.0, 1e-6);
  // No attenuation keys at all: constant 1 (no falloff); Hammer's "_lightHDR" "-1 -1 -1 1" means
  // "as _light", and "_lightscaleHDR" scales.
  const SceneLights hdr = Collect({Entity(2, "light", {{"origin", "0 0 100"}, {"_light", "255 255 255 255"}, {"_lightHDR", "-1 -1 -1 1"},
                                                      {"_lightscaleHDR", "3"}})}, d);
  EXPECT_NEAR(LightContribution(hdr.lights[0], {0, 0, -900}, {0, 0, 1}).x, 3.0, 1e-6);
  const SceneLights own = Collect({Entity(3, "light", {{"origin", "0 0 100"}, {"_light", "255 255 255 255"}, {"_lightHDR", "255 255 255 51"}})}, d);
  EXPECT_NEAR(LightContribution(own.lights[0], {0, 0, 0}, {0, 0, 1}).x, 0.2, 1e-6);
}

TEST(LightKeys, FiftyPercentDistanceHalvesTheLightThereAsVradFitsIt) {
  // VRAD fits the denominator a d^2 + b d + c through 1 at 0, 2 at d50 and 256 at d0, then scales it
  // to be exactly 2 at d50; the quadratic key is ignored. d50 100, d0 25000: the fit is increasing
  // from the start (2a + b >= 0), so 1/256 of the light is left at d0.
  Diagnostics d;
  auto one = [&](const char* d50, const char* d0) {
    return Collect({Entity(1, "light", {{"origin", "0 0 0"}, {"_light", "255 255 255 255"}, {"_fifty_percent_distance", d50},
                                        {"_zero_percent_distance", d0}, {"_quadratic_attn", "1"}})}, d).lights.at(0);
  };
  auto at = [](const InstanceLight& l, double z) { return LightContribution(l, {0, 0, -z}, {0, 0, 1}).x; };
  const InstanceLight slow = one("100", "25000");
  EXPECT_NEAR(at(slow, 100), 0.5, 1e-5);
  EXPECT_NEAR(at(slow, 25000), 1.0 / 256.0, 1e-6);
  EXPECT_NEAR(slow.attenuation[0], 1.0, 1e-5);
  // d50 100, d0 300: through (100, 2) the fit would first fall (2a + b < 0), so VRAD moves the
  // midpoint towards the chord (1 + 255 * 100 / 300 = 86) in twentieths: 2a + b >= 0 needs the
  // midpoint at 28.95 or more (with c = 1: a = (258 - 3 y) / 60000, b = (y - 1 - 10000 a) / 100),
  // first reached at 0.35 of the way, y = 31.4; then the whole is scaled by 2 / 31.4.
  const InstanceLight fast = one("100", "300");
  const double y = 2 + 0.35 * 84, a = (258 - 3 * y) / 60000, b = (y - 1 - 10000 * a) / 100, scale = 2 / y;
  EXPECT_NEAR(fast.attenuation[0], scale, 1e-5);
  EXPECT_NEAR(fast.attenuation[1], b * scale, 1e-5);
  EXPECT_NEAR(fast.attenuation[2], a * scale, 1e-7);
  EXPECT_NEAR(at(fast, 100), 0.5, 1e-5);
  EXPECT_NEAR(at(fast, 300), y / 512.0, 1e-4);
  // _zero_percent_distance below the fifty: twice the fifty (VRAD's warning case).
  EXPECT_EQ(one("100", "50").attenuation, one("100", "200").attenuation);
  EXPECT_TRUE(d.Empty()) << d.ToString();
}

TEST(LightKeys, ASpotsConesAndAxisAndTheSunsDirectionAndAmbient) {
  Diagnostics d;
  const SceneLights s = Collect({Entity(1, "light_spot", {{"origin", "0 0 100"}, {"angles", "-90 0 0"}, {"pitch", "-90"}, {"_inner_cone", "30"}, {"_cone", "45"},
                                                          {"_exponent", "2"}, {"_light", "255 255 255 255"}, {"_constant_attn", "1"}}),
                                 Entity(2, "light_environment", {{"angles", "0 90 0"}, {"pitch", "-45"}, {"_light", "255 255 255 255"}, {"_ambient", "255 255 255 51"}})},
                                d);
  ASSERT_TRUE(d.Empty()) << d.ToString();
  ASSERT_EQ(s.lights.size(), 2u);
  const InstanceLight& spot = s.lights[0];
  EXPECT_EQ(spot.kind, LightKind::kSpot);
  EXPECT_NEAR(spot.direction[2], -1.0, 1e-6);  // pitch -90: straight down
  EXPECT_NEAR(spot.inner_cos, std::cos(30 * kPi / 180), 1e-6);
  EXPECT_NEAR(spot.outer_cos, std::cos(45 * kPi / 180), 1e-6);
  EXPECT_EQ(spot.exponent, 2.0f);
  const InstanceLight& sun = s.lights[1];
  EXPECT_EQ(sun.kind, LightKind::kDirectional);
  EXPECT_NEAR(sun.direction[1], std::sqrt(0.5), 1e-6);  // yaw 90: along +y, pitch -45: and down
  EXPECT_NEAR(sun.direction[2], -std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(s.sky_ambient[0], 0.2, 1e-6);
  EXPECT_NEAR(s.ambient[4][0], 0.2, 1e-6);
}

TEST(LightSelection, TheSunFirstThenTheBrightestHereAndNoneBeyondItsDistance) {
  // At the origin: a near dim lamp (10 / 50^2 = 0.004), a far bright one (1000 / 300^2 = 0.011),
  // one whose _distance (100) stops short of the origin (200 away), and the sun.
  InstanceLight near = Point({0, 0, 50}, {0, 0, 1}, {10, 10, 10}), far = Point({300, 0, 0}, {0, 0, 1}, {1000, 1000, 1000});
  InstanceLight cut = Point({0, 200, 0}, {0, 0, 1}, {1e6f, 1e6f, 1e6f});
  cut.range = 100;
  const InstanceLight sun = Sun({0, 0, -1}, {0.01f, 0.01f, 0.01f});
  const std::vector<InstanceLight> chosen = StrongestLights({near, far, cut, sun}, glm::dvec3(0.0), 4);
  ASSERT_EQ(chosen.size(), 3u);
  EXPECT_EQ(chosen[0], sun);
  EXPECT_EQ(chosen[1], far);
  EXPECT_EQ(chosen[2], near);
  // Within its distance it is the brightest after the sun.
  EXPECT_EQ(StrongestLights({near, far, cut, sun}, glm::dvec3(0, 150, 0), 2)[1], cut);
}

TEST(LightKeys, BadValuesAreReportedWithTheEntityAndKey) {
  Diagnostics d;
  const SceneLights s = Collect({Entity(7, "light", {{"origin", "0 0 0"}, {"_light", "255 x 0"}, {"_quadratic_attn", "q"}})}, d);
  EXPECT_EQ(d.ErrorCount(), 2u);
  EXPECT_NE(d.ToString().find("lights.vmf: error: light entity 7: \"_light\" '255 x 0'"), std::string::npos) << d.ToString();
  EXPECT_NE(d.ToString().find("\"_quadratic_attn\" 'q' is not a number"), std::string::npos) << d.ToString();
  EXPECT_EQ(s.lights.size(), 1u);  // still a (black) light
}

// ---- The bake ----

// Random points inside each triangle, read back bilinearly at their interpolated uv, against the
// per-pixel lighting evaluated at the point itself.
double WorstRelativeError(const std::vector<LightmapTriangle>& triangles, const InstanceContext& c, const Lightmap& page) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0;
  for (std::size_t k = 0; k < triangles.size(); ++k)
    for (int s = 0; s < 200; ++s) {
      double a = unit(rng), b = unit(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const double w0 = 1 - a - b;
      const auto& t = triangles[k];
      const glm::dvec3 p = w0 * glm::dvec3(t.position[0]) + a * glm::dvec3(t.position[1]) + b * glm::dvec3(t.position[2]);
      const glm::dvec3 n = glm::normalize(w0 * glm::dvec3(t.normal[0]) + a * glm::dvec3(t.normal[1]) + b * glm::dvec3(t.normal[2]));
      const glm::vec2 uv = glm::vec2(w0 * glm::dvec2(page.uvs[k][0]) + a * glm::dvec2(page.uvs[k][1]) + b * glm::dvec2(page.uvs[k][2]));
      const glm::dvec3 truth = DiffuseLighting(c, p, n), read = Bilinear(page, uv);
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(read[ch] - truth[ch]) / std::max(truth[ch], 0.05));
    }
  return worst;
}

// A floor and a wall whose charts are packed side by side (a read that strayed into the
// neighbour's luxels would be off by the whole light), and a sliver off the floor's edge whose
// shadow falls on nothing.
std::vector<LightmapTriangle> FloorAndWall() {
  const glm::vec3 up(0, 0, 1), away(0, -1, 0);
  return {{{glm::vec3(-256, -256, 0), glm::vec3(256, -256, 0), glm::vec3(256, 256, 0)}, {up, up, up}},
          {{glm::vec3(-256, -256, 0), glm::vec3(256, 256, 0), glm::vec3(-256, 256, 0)}, {up, up, up}},
          {{glm::vec3(-256, 300, 0), glm::vec3(256, 300, 0), glm::vec3(256, 300, 256)}, {away, away, away}},
          {{glm::vec3(-100, -400, 10), glm::vec3(-99, -400, 10), glm::vec3(-99.5f, -399, 10)}, {up, up, up}}};
}

const std::vector<InstanceLight> kTwoLights{Point({40, -30, 96}, {0, 0, 1}, {900, 450, 225}), Point({-100, 50, 150}, {1, 0.02f, 0}, {0.5f, 0.5f, 1})};

TEST(Lightmap, UnoccludedThePageReadBilinearlyIsThePerPixelLightingEverywhere) {
  const auto triangles = FloorAndWall();
  const LightmapResult result = BakeLightmap(triangles, Bake(kTwoLights));
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_EQ(result.lightmap->luxel_size, 2.0f);
  EXPECT_LT(WorstRelativeError(triangles, PerPixel(kTwoLights), *result.lightmap), 1e-3);
}

TEST(Lightmap, EveryLightIsBakedNotOnlyFour) {
  std::vector<InstanceLight> six;
  for (int i = 0; i < 6; ++i) six.push_back(Point({-200.0f + 80.0f * static_cast<float>(i), 0, 100}, {0, 0, 1}, {500, 500, 500}));
  std::vector<LightmapTriangle> floor;
  Square(floor, {-256, -256}, {256, 256}, 0, true, 0);
  const LightmapResult result = BakeLightmap(floor, Bake(six, 0));
  ASSERT_TRUE(result.lightmap) << result.error;
  double sum = 0;
  for (const InstanceLight& l : six) sum += LightContribution(l, {0, 0, 0}, {0, 0, 1}).x;
  EXPECT_NEAR(PageAt(floor, *result.lightmap, 0, {0, 0, 0}).x, sum, 1e-3 * sum);
  // The per-pixel path takes the first four only.
  const double last_two = LightContribution(six[4], {0, 0, 0}, {0, 0, 1}).x + LightContribution(six[5], {0, 0, 0}, {0, 0, 1}).x;
  EXPECT_NEAR(sum - DiffuseLighting(PerPixel(six, 0), {0, 0, 0}, {0, 0, 1}).x, last_two, 1e-9);
}

// A floor 512 units square, and a 128-unit roof 64 units above its centre (facing down).
std::vector<LightmapTriangle> FloorUnderRoof() {
  std::vector<LightmapTriangle> out;
  Square(out, {-256, -256}, {256, 256}, 0, true, 0);
  Square(out, {-64, -64}, {64, 64}, 64, false, 1);
  return out;
}

TEST(Lightmap, ALuxelBehindAnOccluderGetsLessThanThePerPixelPathAndAnOpenOneMatches) {
  const auto triangles = FloorUnderRoof();
  const std::vector<InstanceLight> lamp{Point({0, 0, 200}, {0, 0, 1}, {400, 400, 400})};
  const LightmapResult result = BakeLightmap(triangles, Bake(lamp));
  ASSERT_TRUE(result.lightmap) << result.error;
  const InstanceContext per_pixel = PerPixel(lamp);
  // Under the roof's middle: only the ambient (0.1); the per-pixel path has the lamp too.
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {10, -20, 0}).x, 0.1, 1e-3);
  EXPECT_GT(DiffuseLighting(per_pixel, {10, -20, 0}, {0, 0, 1}).x, 0.1 + 0.001);
  // Out of the roof's shadow (which reaches 64 * 200 / 136 = 94 units from the centre): the same.
  for (const glm::dvec3 p : {glm::dvec3(150, 0, 0), glm::dvec3(-200, 200, 0), glm::dvec3(0, -120, 0)}) {
    const double truth = DiffuseLighting(per_pixel, p, {0, 0, 1}).x;
    EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, p).x, truth, 1e-3 * truth) << p.x << " " << p.y;
  }
  // The roof's top is not part of the world here, but its underside faces away from the lamp.
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 2, {0, 0, 64}).x, 0.1, 1e-3);
}

TEST(Lightmap, TheSunIsShadowedByWhatLiesTowardsIt) {
  const auto triangles = FloorUnderRoof();
  const std::vector<InstanceLight> sun{Sun({0, 0, -1})};  // straight down, colour 2
  const LightmapResult result = BakeLightmap(triangles, Bake(sun, 0));
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {0, 0, 0}).x, 0.0, 1e-6);     // under the roof
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {-50, 60, 0}).x, 0.0, 1e-6);  // its shadow is straight below
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {100, 0, 0}).x, 2.0, 1e-6);   // in the open
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {-200, -200, 0}).x, 2.0, 1e-6);
}

TEST(Lightmap, SkyAmbientIsTheShareOfTheHemisphereThatSeesTheSky) {
  // An open floor sees the whole sky: the ambient colour. A wall standing on a wide floor sees sky
  // only above the horizon: half its cosine-weighted hemisphere.
  std::vector<LightmapTriangle> triangles;
  Square(triangles, {-4096, -4096}, {4096, 4096}, 0, true, 0);
  const glm::vec3 a(-64, 0, 0), b(64, 0, 0), c(64, 0, 128), d(-64, 0, 128);
  triangles.push_back(Tri(a, c, b, 1)), triangles.push_back(Tri(a, d, c, 1));  // facing +y (either way half its hemisphere is sky)
  LightmapOptions options;
  options.luxel_size = 64;  // the floor is large
  const LightmapResult result = BakeLightmap(triangles, Bake({}, 0.5f, true), options);
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {1000, 1000, 0}).x, 0.5, 1e-6);
  EXPECT_NEAR(PageAt(triangles, *result.lightmap, 2, {0, 0, 64}).x, 0.25, 0.02);
  // Without sky ambient (a map without light entities), the ambient is every luxel's as it is.
  const LightmapResult flat = BakeLightmap(triangles, Bake({}, 1.0f, false), options);
  ASSERT_TRUE(flat.lightmap) << flat.error;
  EXPECT_NEAR(PageAt(triangles, *flat.lightmap, 2, {0, 0, 64}).x, 1.0, 1e-6);
}

TEST(Lightmap, TheFloorNextToAWallIsNotShadowedByItAtItsEdge) {
  // A floor meeting a wall at y = 0: the floor's margin luxels lie inside the wall, and with
  // `under` the floor's face runs on 16 units beneath the wall's brush (brushes overlap at a room's
  // edges); either way the floor up to the corner reads as the per-pixel path, unshadowed.
  for (const float under : {0.0f, 16.0f}) {
    std::vector<LightmapTriangle> triangles;
    Square(triangles, {-128, -255}, {128, under}, 0, true, 0);  // luxels at odd y: one 1 unit in
    const glm::vec3 a(-128, 0, 0), b(128, 0, 0), c(128, 0, 256), d(-128, 0, 256);
    triangles.push_back(Tri(a, b, c, 1)), triangles.push_back(Tri(a, c, d, 1));  // facing -y, into the room
    const glm::vec3 e(-128, 16, 0), f(128, 16, 0), g(128, 16, 256), h(-128, 16, 256);
    triangles.push_back(Tri(e, g, f, 2)), triangles.push_back(Tri(e, h, g, 2));  // the brush's back, facing +y
    Square(triangles, {-128, 0}, {128, 16}, 256, true, 3);                        // and its top
    const std::vector<InstanceLight> lamp{Point({0, -128, 128}, {0, 0, 1}, {400, 400, 400})};
    const LightmapResult result = BakeLightmap(triangles, Bake(lamp, 0), LightmapOptions{});
    ASSERT_TRUE(result.lightmap) << result.error;
    for (const double y : {-0.01, -0.5, -1.0, -3.0}) {
      const double truth = DiffuseLighting(PerPixel(lamp, 0), {10, y, 0}, {0, 0, 1}).x;
      EXPECT_NEAR(PageAt(triangles, *result.lightmap, 0, {10, y, 0}).x, truth, 1e-3 * truth) << under << " " << y;
    }
    // The wall itself up to the floor, likewise.
    for (const double z : {0.01, 0.5, 1.0}) {
      const double truth = DiffuseLighting(PerPixel(lamp, 0), {10, 0, z}, {0, -1, 0}).x;
      EXPECT_NEAR(PageAt(triangles, *result.lightmap, 2, {10, 0, z}).x, truth, 1e-3 * truth) << under << " " << z;
    }
  }
}

TEST(Lightmap, ATiltedFaceDoesNotShadowItself) {
  // A quad tilted about two axes (its vertices not on any grid), lit from in front: without the
  // bias its own triangles would catch the rays that start on them.
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 0.3, 0.2)), v = glm::normalize(glm::cross(glm::dvec3(0.1, -0.4, 1), u));
  const glm::dvec3 n = glm::normalize(glm::cross(u, v)), o(13.7, -21.3, 5.1);
  auto at = [&](double a, double b) { return glm::vec3(o + a * u + b * v); };
  std::vector<LightmapTriangle> quad{Tri(at(-200, -200), at(200, -200), at(200, 200), 0), Tri(at(-200, -200), at(200, 200), at(-200, 200), 0)};
  const glm::vec3 lamp_at(o + 150.0 * n + 40.0 * u);
  const std::vector<InstanceLight> lamp{Point(lamp_at, {0, 0, 1}, {400, 400, 400})};
  const LightmapResult result = BakeLightmap(quad, Bake(lamp));
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_LT(WorstRelativeError(quad, PerPixel(lamp), *result.lightmap), 1e-3);
}

TEST(Lightmap, AFlatFaceSharesOneChartAndItsVerticesOneCoordinate) {
  const auto all = FloorAndWall();
  std::vector<LightmapTriangle> quad(all.begin(), all.begin() + 2);  // the floor's two triangles
  const LightmapResult apart = BakeLightmap(quad, Bake(kTwoLights));
  for (auto& t : quad) t.face = 7;
  const LightmapResult together = BakeLightmap(quad, Bake(kTwoLights));
  ASSERT_TRUE(apart.lightmap && together.lightmap);
  EXPECT_EQ(together.lightmap->uvs[0][0], together.lightmap->uvs[1][0]);  // (-256, -256)
  EXPECT_EQ(together.lightmap->uvs[0][2], together.lightmap->uvs[1][1]);  // (256, 256)
  EXPECT_NE(apart.lightmap->uvs[0][0], apart.lightmap->uvs[1][0]);
  EXPECT_LT(WorstRelativeError(quad, PerPixel(kTwoLights), *together.lightmap), 1e-3);
}

TEST(Lightmap, AFaceNumberOnTrianglesThatAreNotFlatChartsThemApart) {
  auto triangles = FloorAndWall();
  for (auto& t : triangles) t.face = 0;
  const LightmapResult result = BakeLightmap(triangles, Bake(kTwoLights));
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_LT(WorstRelativeError(triangles, PerPixel(kTwoLights), *result.lightmap), 1e-3);
}

TEST(Lightmap, CurvedSurfacesBakeTheInterpolatedNormal) {
  const glm::vec3 a = glm::normalize(glm::vec3(-1, 0, 1)), b = glm::normalize(glm::vec3(1, 0, 1)), n(0, 0, 1);
  const std::vector<LightmapTriangle> strip{{{glm::vec3(-64, 0, 0), glm::vec3(64, 0, 0), glm::vec3(0, 128, 0)}, {a, b, n}}};
  const std::vector<InstanceLight> lamp{Point({-200, 64, 64}, {1, 0, 0})};
  const LightmapResult result = BakeLightmap(strip, Bake(lamp, 0.3f));
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_LT(WorstRelativeError(strip, PerPixel(lamp, 0.3f), *result.lightmap), 0.01);
}

TEST(Lightmap, ABudgetTooSmallCoarsensTheLuxelsAndStaysWithinIt) {
  const auto triangles = FloorAndWall();
  LightmapOptions options;
  options.max_luxels = 4096;
  const std::vector<InstanceLight> lamp{Point({0, 0, 96}, {1, 0, 0})};
  const LightmapResult result = BakeLightmap(triangles, Bake(lamp), options);
  ASSERT_TRUE(result.lightmap) << result.error;
  EXPECT_GT(result.lightmap->luxel_size, 2.0f);
  EXPECT_LE(static_cast<std::size_t>(result.lightmap->width) * static_cast<std::size_t>(result.lightmap->height), 2 * options.max_luxels);
  EXPECT_LT(WorstRelativeError(triangles, PerPixel(lamp), *result.lightmap), 0.05);
}

TEST(Lightmap, WhatCannotFitOnePageIsAnErrorNamingTheCount) {
  LightmapOptions options;
  options.max_dimension = 2;  // not even one chart with its margin
  const LightmapResult result = BakeLightmap(FloorAndWall(), Bake(kTwoLights), options);
  EXPECT_FALSE(result.lightmap);
  EXPECT_NE(result.error.find("4 triangles"), std::string::npos) << result.error;
}

TEST(PackCharts, ShelvesTallestFirstInAPowerOfTwoWidth) {
  // 3x5, 4x2, 2x5: 39 luxels, so 8 wide; the 5-tall ones share the first shelf, the 4x2 below.
  const PackedCharts p = PackCharts({{3, 5}, {4, 2}, {2, 5}}, 64);
  ASSERT_TRUE(p.fits);
  EXPECT_EQ(p.width, 8);
  EXPECT_EQ(p.height, 7);
  EXPECT_EQ(p.corner[0], (std::array<int, 2>{0, 0}));
  EXPECT_EQ(p.corner[2], (std::array<int, 2>{3, 0}));
  EXPECT_EQ(p.corner[1], (std::array<int, 2>{0, 5}));
  EXPECT_FALSE(PackCharts({{3, 5}, {4, 2}, {2, 5}}, 6).fits);
}

}  // namespace
}  // namespace p9
