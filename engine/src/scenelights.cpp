#include "scenelights.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/lightmap.h"

namespace p9 {
namespace {

struct Reader {
  const VmfEntity& e;
  const std::string& file;
  Diagnostics& d;

  void Bad(std::string_view key, std::string_view text, std::string_view what) const {
    d.Error({file, 0, 0}, e.classname + " entity " + std::to_string(e.id) + ": \"" + std::string(key) + "\" " + QuoteForMessage(text) + " " + std::string(what));
  }
  // A number key; missing or empty: `fallback`.
  double Number(std::string_view key, double fallback = 0) const {
    const auto text = e.Get(key);
    if (!text || text->empty()) return fallback;
    const auto n = ParseFiniteNumber(*text);
    if (!n) Bad(key, *text, "is not a number");
    return n.value_or(fallback);
  }
  std::optional<glm::dvec3> Vector(std::string_view key) const {
    std::istringstream in{std::string(e.GetOr(key, ""))};
    glm::dvec3 v(0.0);
    for (int i = 0; i < 3; ++i) {
      std::string token;
      if (!(in >> token)) return std::nullopt;
      const auto n = ParseFiniteNumber(token);
      if (!n) return std::nullopt;
      v[i] = *n;
    }
    return v;
  }
  // LightForString: "r g b [brightness]" (or one grey value; with 8 numbers the HDR four), each
  // 0-255 colour from gamma 2.2 to linear and times brightness / 255; the linear value a luxel
  // gets is that over 255 (TexLightToLinear). Negative (Hammer's "-1 -1 -1 1", "same as LDR"):
  // nullopt, so the caller falls back. Unreadable: reported, nullopt.
  std::optional<glm::dvec3> Colour(std::string_view key) const {
    const auto text = e.Get(key);
    if (!text) return std::nullopt;
    std::istringstream in{std::string(*text)};
    std::vector<double> v;
    for (std::string token; in >> token;) {
      const auto n = ParseFiniteNumber(token);
      if (!n) {
        Bad(key, *text, "is not \"r g b [brightness]\"");
        return std::nullopt;
      }
      v.push_back(*n);
    }
    if (v.size() == 8) v.resize(4);  // LDR then HDR: this is the HDR pass
    if (v.size() != 1 && v.size() != 3 && v.size() != 4) {
      Bad(key, *text, "is not \"r g b [brightness]\"");
      return std::nullopt;
    }
    if (std::any_of(v.begin(), v.end(), [](double x) { return x < 0; })) return std::nullopt;
    auto linear = [](double c) { return std::pow(c / 255.0, 2.2); };
    glm::dvec3 c(linear(v[0]));
    if (v.size() >= 3) c = {linear(v[0]), linear(v[1]), linear(v[2])};
    if (v.size() == 4) c *= v[3] / 255.0;
    return c;
  }
  // The HDR key when valid, else the LDR one, times the HDR scale (VRAD with -hdr).
  glm::dvec3 HdrColour(std::string_view hdr, std::string_view ldr, std::string_view scale, const glm::dvec3& fallback) const {
    std::optional<glm::dvec3> c = Colour(hdr);
    if (!c) c = Colour(ldr);
    return c.value_or(fallback) * Number(scale, 1.0);
  }
};

std::array<float, 3> Float3(const glm::dvec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

// SetupLightNormalFromProps (public/map_utils.cpp): "angle" -1 up, -2 down, else the yaw (0:
// angles' yaw); "pitch" (0: angles' pitch) tilts it, positive up.
glm::dvec3 LightNormal(const Reader& r) {
  const glm::dvec3 angles = r.Vector("angles").value_or(glm::dvec3(0.0));
  double angle = r.Number("angle"), pitch = r.Number("pitch");
  glm::dvec3 out(0.0);
  if (angle == -1) {
    out = {0, 0, 1};
  } else if (angle == -2) {
    out = {0, 0, -1};
  } else {
    if (angle == 0) angle = angles.y;
    out = {std::cos(glm::radians(angle)), std::sin(glm::radians(angle)), 0};
  }
  if (pitch == 0) pitch = angles.x;
  return {out.x * std::cos(glm::radians(pitch)), out.y * std::cos(glm::radians(pitch)), std::sin(glm::radians(pitch))};
}

// SolveInverseQuadratic (mathlib): a, b, c with a x^2 + b x + c = y through three points.
bool SolveInverseQuadratic(double x1, double y1, double x2, double y2, double x3, double y3, double& a, double& b, double& c) {
  const double det = (x1 - x2) * (x1 - x3) * (x2 - x3);
  if (det == 0.0) return false;
  a = (x3 * (-y1 + y2) + x2 * (y1 - y3) + x1 * (-y2 + y3)) / det;
  b = (x3 * x3 * (y1 - y2) + x1 * x1 * (y2 - y3) + x2 * x2 * (-y1 + y3)) / det;
  c = (x1 * x3 * (-x1 + x3) * y2 + x2 * x2 * (x3 * y1 - x1 * y3) + x2 * (-(x3 * x3 * y1) + x1 * x1 * y3)) / det;
  return true;
}

// SetLightFalloffParams (utils/vrad/lightmap.cpp): the falloff, and the colour's scale.
void Falloff(const Reader& r, InstanceLight& light, glm::dvec3& colour) {
  const double d50 = r.Number("_fifty_percent_distance");
  if (d50 != 0) {
    double d0 = r.Number("_zero_percent_distance");
    if (d0 < d50) d0 = 2.0 * d50;
    // SolveInverseQuadraticMonotonic through (0, 1), (d50, 2), (d0, 256): the denominator is
    // increasing here, so the midpoint moves towards the chord until the slope 2a + b is >= 0.
    double a = 0, b = 1, c = 0;
    for (int step = 0; step <= 20; ++step) {
      const double blend = 0.05 * step, y2 = (1 - blend) * 2.0 + blend * (1.0 + 255.0 * d50 / d0);
      if (!SolveInverseQuadratic(0, 1, d50, y2, d0, 256, a, b, c) || 2 * a + b >= 0) break;
    }
    const double scale = 2.0 / (c + d50 * (b + d50 * a));  // exactly half the light at d50
    light.attenuation = Float3({c * scale, b * scale, a * scale});
    return;
  }
  constexpr double kEpsilon = 0.01;  // VRAD's EQUAL_EPSILON
  auto key = [&](std::string_view k) { const double v = r.Number(k); return v < kEpsilon ? 0.0 : v; };
  double c = key("_constant_attn"), l = key("_linear_attn"), q = key("_quadratic_attn");
  if (c == 0 && l == 0 && q == 0) c = 1;
  light.attenuation = Float3({c, l, q});
  colour *= c + 100 * l + 100 * 100 * q;  // "scale intensity for unit 100 distance"
}

// ParseLightSpot: the cones in degrees (inner default 10, outer default the inner, neither past
// 90); both 180: a point light.
void SpotCones(const Reader& r, InstanceLight& light) {
  double inner = r.Number("_inner_cone");
  if (inner == 0) inner = 10;
  double outer = r.Number("_cone");
  if (outer == 0) outer = inner;
  outer = std::max(outer, inner);
  if (inner == 180 && outer == 180) {
    light.kind = LightKind::kPoint;
    return;
  }
  light.inner_cos = static_cast<float>(std::cos(glm::radians(std::min(inner, 90.0))));
  light.outer_cos = static_cast<float>(std::cos(glm::radians(std::min(outer, 90.0))));
  light.exponent = static_cast<float>(r.Number("_exponent"));
}

}  // namespace

SceneLights CollectLights(const VmfMap& map, Diagnostics& diagnostics) {
  SceneLights out;
  bool sun = false;
  for (const VmfEntity& e : map.entities) {
    const bool point = EqualsIgnoreCase(e.classname, "light"), spot = EqualsIgnoreCase(e.classname, "light_spot");
    const bool environment = EqualsIgnoreCase(e.classname, "light_environment");
    if (!point && !spot && !environment) continue;
    out.any = true;
    const Reader r{e, map.file, diagnostics};
    glm::dvec3 colour = r.HdrColour("_lightHDR", "_light", "_lightscaleHDR", glm::dvec3(0.0));
    InstanceLight light;
    light.direction = Float3(glm::normalize(LightNormal(r)));
    if (environment) {
      if (sun) continue;  // VRAD: the first light_environment is the sun
      sun = true;
      light.kind = LightKind::kDirectional;
      const glm::dvec3 ambient = r.HdrColour("_ambientHDR", "_ambient", "_AmbientScaleHDR", 0.5 * colour);
      for (auto& face : out.ambient) face = Float3(ambient);
      out.sky_ambient = Float3(ambient);
    } else {
      const auto origin = r.Vector("origin");
      if (!origin) {
        r.Bad("origin", e.GetOr("origin", ""), "is not \"x y z\"");
        continue;
      }
      light.position = Float3(*origin);
      light.kind = spot ? LightKind::kSpot : LightKind::kPoint;
      if (spot) SpotCones(r, light);
      Falloff(r, light, colour);
      light.range = static_cast<float>(std::max(r.Number("_distance"), 0.0));
    }
    light.color = Float3(colour);
    out.lights.push_back(light);
  }
  if (!out.any)
    for (auto& face : out.ambient) face = {1, 1, 1};
  return out;
}

std::vector<InstanceLight> StrongestLights(const std::vector<InstanceLight>& lights, const glm::dvec3& point, std::size_t max) {
  std::vector<std::pair<double, InstanceLight>> ranked;
  for (const InstanceLight& l : lights) {
    if (l.kind == LightKind::kDirectional) {
      ranked.emplace_back(1e30, l);
      continue;
    }
    const glm::dvec3 to = glm::dvec3(l.position[0], l.position[1], l.position[2]) - point;
    if (l.range > 0 && glm::length(to) > l.range) continue;
    // Its light on a surface facing it (the normal towards the light).
    const double d = glm::length(to);
    const glm::dvec3 facing = d > 0 ? to / d : glm::dvec3(0, 0, 1);
    const glm::dvec3 c = LightContribution(l, point, facing);
    ranked.emplace_back(c.x + c.y + c.z, l);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<InstanceLight> out;
  for (std::size_t i = 0; i < ranked.size() && i < max; ++i) out.push_back(ranked[i].second);
  return out;
}

}  // namespace p9
