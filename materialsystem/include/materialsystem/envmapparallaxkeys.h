// A material's parallax-corrected cubemap keys, read once for every place that asks whether a
// material is corrected: BSP load (engine/bspload.cpp), the shaders (stdshaders/envmap.cpp),
// `parallax9 compare` (engine/compilediff.cpp) and `parallax9 inspect MAP.bsp` (docs/bsp.md,
// "Parallax keys: two conventions").
//
// It lives in the material system, not in the stdshaders headers, because Source keeps the reading
// of VMT text into typed vars there (CreateVectorMaterialVarFromKeyValue in materialsystem's
// cmaterial.cpp), and the engine, the tools and the shaders all link it already; a header-only
// copy in stdshaders_headers would be compiled into each of them.
//
// Two conventions write the keys into VBSP's patched VMTs:
//   * the Valve Developer Community's "Parallax Corrected Cubemaps" (shipped by Momentum Mod):
//     $envMapParallaxOBB1..3 and $envMapOrigin only; its shader corrects when all four are defined
//     (Momentum's lightmappedgeneric_dx9_helper.cpp, IsDefined() on each);
//   * Mapbase: the same four and "$envMapParallax" "1"; its shader corrects when
//     $envmapparallax's integer value is above 0.
// The rule: correction is on when the four keys are defined and valid, unless $envmapparallax is
// present and its integer value (Source's GetIntValue) is 0 or less.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace p9 {

struct VmtMaterial;

enum class EnvmapParallaxConvention { kNone, kVdc, kMapbase };
// "none", "vdc", "mapbase" (inspect's "convention").
std::string_view EnvmapParallaxConventionName(EnvmapParallaxConvention convention);

// Rows count as orthogonal when the cosine of the angle between any two is at most
// kObbRowCosineTolerance (0.06 degrees from square; the shader's clamp of a point outside the box
// is then off by at most 0.1% of its distance from the box) plus what rounding every value to
// kObbRowRounding (Mapbase's VBSP prints rows with "%f": 6 decimals) can add: sqrt(3) *
// kObbRowRounding * (1 / |row_i| + 1 / |row_j|) (0.028 for a 16384-unit cube, 2e-6 for a 1-unit one).
inline constexpr double kObbRowCosineTolerance = 1e-3;
inline constexpr double kObbRowRounding = 5e-7;

struct EnvmapParallaxKeys {
  EnvmapParallaxConvention convention = EnvmapParallaxConvention::kNone;
  // world -> unit box [0,1]^3 (unit = rows * (world, 1)) and the sample origin; identity and 0
  // when not corrected.
  std::array<glm::dvec4, 3> rows{glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0)};
  glm::dvec3 origin{0.0};
  // One sentence each, naming the key and quoting its value: a malformed, missing or degenerate
  // key (the material is then not corrected), or rows that are not orthogonal (it still is, as
  // the shader draws it). The caller adds where the material is.
  std::vector<std::string> problems;

  bool Corrected() const { return convention != EnvmapParallaxConvention::kNone; }
};

// The material's text for a key (matched case-insensitively), nullopt when it does not define it.
using MaterialKeyText = std::function<std::optional<std::string>(std::string_view key)>;

// The one decision (see the top of this file).
[[nodiscard]] EnvmapParallaxKeys ReadEnvmapParallaxKeys(const MaterialKeyText& key_text);
// The same over a resolved VMT (LoadVmt: includes, insert and replace applied).
[[nodiscard]] EnvmapParallaxKeys ReadEnvmapParallaxKeys(const VmtMaterial& material);

// A VMT vector of exactly `count` (1..4) finite numbers: "[a b c d]", spaces or tabs around it
// allowed, as Source's material vars read vectors (a value without brackets is not a vector
// there). "{...}" (a 0-255 colour) is not a row. nullopt otherwise; unused components are 0.
[[nodiscard]] std::optional<glm::dvec4> ParseVmtVector(std::string_view text, int count);

}  // namespace p9
