#include "scenelights.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/camera.h"

namespace p9 {
namespace {

constexpr double kSunDistance = 1.0e6;  // the sun as a point light this far away

std::optional<std::array<double, 4>> ParseLightValue(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::array<double, 4> v{255, 255, 255, 200};
  int n = 0;
  for (std::string token; n < 4 && in >> token; ++n) {
    const auto number = ParseFiniteNumber(token);
    if (!number) return std::nullopt;
    v[static_cast<std::size_t>(n)] = *number;
  }
  if (n < 3) return std::nullopt;
  return v;
}

std::array<float, 3> Colour(const std::array<double, 4>& v) {
  const double scale = v[3] / 200.0 / 255.0;
  return {static_cast<float>(v[0] * scale), static_cast<float>(v[1] * scale), static_cast<float>(v[2] * scale)};
}

std::optional<std::array<double, 4>> LightKey(const VmfEntity& e, std::string_view key, const std::string& file, Diagnostics& d) {
  const auto text = e.Get(key);
  if (!text) return std::array<double, 4>{255, 255, 255, 200};
  auto value = ParseLightValue(*text);
  if (!value) d.Error({file, 0, 0}, e.classname + " entity " + std::to_string(e.id) + ": \"" + std::string(key) + "\" " + QuoteForMessage(*text) +
                                      " is not \"r g b [brightness]\"");
  return value;
}

std::optional<glm::dvec3> Vector(const VmfEntity& e, std::string_view key) {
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

}  // namespace

SceneLights CollectLights(const VmfMap& map, Diagnostics& diagnostics) {
  SceneLights out;
  for (const VmfEntity& e : map.entities) {
    const bool point = EqualsIgnoreCase(e.classname, "light") || EqualsIgnoreCase(e.classname, "light_spot");
    const bool sun = EqualsIgnoreCase(e.classname, "light_environment");
    if (!point && !sun) continue;
    out.any = true;
    const auto colour = LightKey(e, "_light", map.file, diagnostics);
    if (!colour) continue;
    InstanceLight light;
    light.color = Colour(*colour);
    if (point) {
      const auto origin = Vector(e, "origin");
      if (!origin) continue;
      light.position = {static_cast<float>(origin->x), static_cast<float>(origin->y), static_cast<float>(origin->z)};
      const auto distance = ParseFiniteNumber(e.GetOr("_distance", "1024"));
      light.range = static_cast<float>(distance && *distance > 0 ? *distance : 1024.0);
    } else {
      glm::dvec3 angles = Vector(e, "angles").value_or(glm::dvec3(0.0));
      if (const auto pitch = ParseFiniteNumber(e.GetOr("pitch", ""))) angles.x = -*pitch;  // Hammer's sun pitch is negated
      const glm::dvec3 from = -AngleVectors(angles).forward * kSunDistance;  // the light travels along forward
      light.position = {static_cast<float>(from.x), static_cast<float>(from.y), static_cast<float>(from.z)};
      if (const auto ambient = LightKey(e, "_ambient", map.file, diagnostics))
        for (auto& face : out.ambient) face = Colour(*ambient);
    }
    out.lights.push_back(light);
  }
  if (!out.any)
    for (auto& face : out.ambient) face = {1, 1, 1};
  return out;
}

std::vector<InstanceLight> StrongestLights(const std::vector<InstanceLight>& lights, const glm::dvec3& point, std::size_t max) {
  std::vector<std::pair<double, InstanceLight>> ranked;
  for (const InstanceLight& l : lights) {
    const glm::dvec3 d = glm::dvec3(l.position[0], l.position[1], l.position[2]) - point;
    const double distance2 = std::max(d.x * d.x + d.y * d.y + d.z * d.z, 1.0);
    const double strength = (l.color[0] + l.color[1] + l.color[2]) / (l.range == 0 ? 1.0 : distance2);
    ranked.emplace_back(l.range == 0 ? 1e30 : strength, l);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<InstanceLight> out;
  for (std::size_t i = 0; i < ranked.size() && i < max; ++i) out.push_back(ranked[i].second);
  return out;
}

}  // namespace p9
