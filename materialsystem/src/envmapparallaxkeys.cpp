// ReadEnvmapParallaxKeys: the VDC and Mapbase conventions, decided once (see the header).
#include "materialsystem/envmapparallaxkeys.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "materialsystem/vmt.h"
#include "tier1/diagnostic.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

constexpr const char* kRowKeys[3] = {"$envmapparallaxobb1", "$envmapparallaxobb2", "$envmapparallaxobb3"};
constexpr const char* kOriginKey = "$envmaporigin";
constexpr const char* kSwitchKey = "$envmapparallax";

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string Quoted(std::string_view key, std::string_view value) { return "\"" + std::string(key) + "\" " + QuoteForMessage(value); }

// Mapbase's shader: params[ENVMAPPARALLAX]->GetIntValue() > 0. A value that is not a number is a
// string var, whose GetIntValue is 0.
bool SwitchOn(std::string_view text, std::vector<std::string>& problems) {
  const std::optional<double> value = ParseFiniteNumber(Trim(text));
  if (!value) {
    problems.push_back(Quoted(kSwitchKey, text) + " is not a number (Source reads it as 0): not corrected");
    return false;
  }
  return std::trunc(*value) > 0;
}

// The cosine each pair of rows may reach and still count as orthogonal (kObbRowCosineTolerance).
void CheckOrthogonal(const EnvmapParallaxKeys& keys, std::vector<std::string>& problems) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const glm::dvec3 a(keys.rows[static_cast<std::size_t>(i)]), b(keys.rows[static_cast<std::size_t>(j)]);
      const double la = glm::length(a), lb = glm::length(b);
      const double cosine = std::abs(glm::dot(a, b)) / (la * lb);
      const double tolerance = kObbRowCosineTolerance + std::sqrt(3.0) * kObbRowRounding * (1.0 / la + 1.0 / lb);
      if (cosine <= tolerance) continue;
      const double degrees = std::acos(std::min(cosine, 1.0)) * 180.0 / 3.14159265358979323846;
      problems.push_back(std::string(kRowKeys[i]) + " and " + kRowKeys[j] + " are not orthogonal (" + Number(degrees) +
                         " degrees apart, cosine " + Number(cosine) + " over the tolerance " + Number(tolerance) +
                         "): a sheared box; the shader's clamp of points outside it assumes orthogonal rows, so their reflections are wrong");
    }
}

// The three rows and the origin (all present) into `keys`; false after a problem for each bad one.
bool ReadVectors(const std::array<std::optional<std::string>, 4>& text, EnvmapParallaxKeys& keys) {
  bool valid = true;
  for (std::size_t i = 0; i < 4; ++i) {
    const bool row = i < 3;
    const std::string_view key = row ? kRowKeys[i] : kOriginKey;
    const std::optional<glm::dvec4> v = ParseVmtVector(*text[i], row ? 4 : 3);
    if (!v) {
      keys.problems.push_back(Quoted(key, *text[i]) + (row ? " is not four numbers [a b c d]" : " is not three numbers [x y z]") +
                              ": not corrected");
    } else if (row && glm::dvec3(*v) == glm::dvec3(0.0)) {
      keys.problems.push_back(Quoted(key, *text[i]) + " has no direction (a box of no size): not corrected");
    } else {
      if (row) keys.rows[i] = *v;
      else keys.origin = glm::dvec3(*v);
      continue;
    }
    valid = false;
  }
  return valid;
}

}  // namespace

std::string_view EnvmapParallaxConventionName(EnvmapParallaxConvention convention) {
  switch (convention) {
    case EnvmapParallaxConvention::kVdc: return "vdc";
    case EnvmapParallaxConvention::kMapbase: return "mapbase";
    case EnvmapParallaxConvention::kNone: break;
  }
  return "none";
}

std::optional<glm::dvec4> ParseVmtVector(std::string_view text, int count) {
  text = Trim(text);
  if (count < 1 || count > 4 || text.size() < 2 || text.front() != '[' || text.back() != ']') return std::nullopt;
  std::string_view inner = text.substr(1, text.size() - 2);
  glm::dvec4 out(0.0);
  int n = 0;
  while (!(inner = Trim(inner)).empty()) {
    const std::size_t end = std::min(inner.find_first_of(" \t"), inner.size());
    const std::optional<double> value = ParseFiniteNumber(inner.substr(0, end));
    if (!value || n == count) return std::nullopt;
    out[n++] = *value;
    inner.remove_prefix(end);
  }
  return n == count ? std::optional<glm::dvec4>(out) : std::nullopt;
}

EnvmapParallaxKeys ReadEnvmapParallaxKeys(const MaterialKeyText& key_text) {
  EnvmapParallaxKeys keys;
  const std::optional<std::string> on = key_text(kSwitchKey);
  std::array<std::optional<std::string>, 4> text;  // the three rows, then the origin
  bool any = false;
  for (std::size_t i = 0; i < 4; ++i) any = (text[i] = key_text(i < 3 ? kRowKeys[i] : kOriginKey)).has_value() || any;
  if (on ? !SwitchOn(*on, keys.problems) : !any) return keys;
  std::string missing;
  for (std::size_t i = 0; i < 4; ++i)
    if (!text[i]) missing += std::string(missing.empty() ? "" : ", ") + "\"" + (i < 3 ? kRowKeys[i] : kOriginKey) + "\"";
  if (!missing.empty())
    keys.problems.push_back((on ? Quoted(kSwitchKey, *on) + " is set" : std::string("VDC-style keys are set")) + " but " + missing +
                            (missing.find(',') == std::string::npos ? " is" : " are") + " missing: not corrected");
  else if (ReadVectors(text, keys))
    keys.convention = on ? EnvmapParallaxConvention::kMapbase : EnvmapParallaxConvention::kVdc;
  if (!keys.Corrected()) {
    EnvmapParallaxKeys none;  // identity rows and origin 0, with the problems
    none.problems = std::move(keys.problems);
    return none;
  }
  CheckOrthogonal(keys, keys.problems);
  return keys;
}

EnvmapParallaxKeys ReadEnvmapParallaxKeys(const VmtMaterial& material) {
  return ReadEnvmapParallaxKeys([&material](std::string_view key) -> std::optional<std::string> {
    if (const std::optional<std::string_view> v = material.Find(key)) return std::string(*v);
    return std::nullopt;
  });
}

}  // namespace p9
