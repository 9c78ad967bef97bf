// The parallax data a standard shader reads for a cubemap: pixel registers c21..c30 (Mapbase's
// c21 = origin with w = 1 when correction is on, c22..c25 = OBB rows and (0 0 0 1); parallax9's
// c26 = (sphere radius, geometry row, geometry width, geometry rows), c27/c28 = AABB min/max
// (c27.w = the concave volume's hull row, -1 for none),
// c29/c30 = the OBB's per-draw terms), the
// mode (the shaders' MODE combo) and the geometry texture. Header-only: the engine packs it into
// InstanceContext::extension for models, stdshaders' SET_ENV_CUBEMAP_PARALLAX unpacks it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <vector>

#include "materialsystem/icubemaptexture.h"
#include "materialsystem/itexture.h"

namespace p9 {

inline constexpr int kEnvmapParallaxFirstRegister = 21;
// The loop bounds the ps_3_0 convex/concave shaders are validated at (their P9_SPEC_CONSTANT
// defaults): 255 planes is one ps_3_0 `loop`; 768 triangles are four blocks of 192 (the fewest
// equal blocks of at most 255, parallax_correct.inc). The compile refuses volumes over them,
// since a shader would silently skip the rest.
inline constexpr int kMaxParallaxPlanes = 255;
inline constexpr int kMaxParallaxTriangles = 768;
inline constexpr int kEnvmapParallaxRegisterCount = 10;  // c21..c30
// A concave volume is clamped to (and fades with) its convex hull only when the hull has at most
// this many planes: 768 triangles and a 64-plane hull are ~58,000 executed ps_3_0 instructions,
// under the 65,535 budget; a 255-plane hull on top would not be (docs/parallax.md, "Loop bounds").
inline constexpr int kMaxConcaveHullPlanes = 64;

// The hull row a concave sample's shader clamps with, -1 for none (no hull, or over the bound).
inline int ConcaveHullRow(const CubemapParallaxParams& params) {
  return params.hull_row >= 0 && params.hull_count > 0 && params.hull_count <= kMaxConcaveHullPlanes ? params.hull_row : -1;
}

struct EnvmapParallaxData {
  std::array<float, 4 * kEnvmapParallaxRegisterCount> registers{};  // c21..c30
  int mode = 0;                                                    // ParallaxMode as an int
  ShaderAPITextureHandle_t geometry = INVALID_SHADERAPI_TEXTURE_HANDLE;
};

// The OBB's per-draw terms (c29, c30), computed once on the CPU in double rather than per pixel in
// float: u(origin) = the rows applied to (origin, 1), whose world translation in w cancels the
// origin's large terms, and 1 / |row_i|^2, which maps the unit-box clamp back to world units.
struct ObbShaderTerms {
  glm::vec3 unit_origin{0.0f};
  glm::vec3 inverse_row_length2{0.0f};
};

inline ObbShaderTerms MakeObbShaderTerms(const ObbMatrix& rows, const glm::vec3& origin) {
  ObbShaderTerms t;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4& row = rows[static_cast<std::size_t>(i)];
    const double x = row.x, y = row.y, z = row.z;
    t.unit_origin[i] = static_cast<float>(x * origin.x + y * origin.y + z * origin.z + static_cast<double>(row.w));
    t.inverse_row_length2[i] = static_cast<float>(1.0 / std::max(x * x + y * y + z * z, 1e-18));
  }
  return t;
}

// The registers for `params`; `geometry` is the sample's geometry texture (may be null).
inline EnvmapParallaxData MakeEnvmapParallaxData(const CubemapParallaxParams& params, const ITexture* geometry) {
  EnvmapParallaxData d;
  const bool on = params.mode != ParallaxMode::kNone;
  auto set = [&](int reg, float x, float y, float z, float w) {
    const std::size_t at = static_cast<std::size_t>(4 * (reg - kEnvmapParallaxFirstRegister));
    d.registers[at] = x, d.registers[at + 1] = y, d.registers[at + 2] = z, d.registers[at + 3] = w;
  };
  set(21, params.origin.x, params.origin.y, params.origin.z, on ? 1.0f : 0.0f);
  for (int i = 0; i < 3; ++i) {
    const glm::vec4& row = params.obb[static_cast<std::size_t>(i)];
    set(22 + i, row.x, row.y, row.z, row.w);
  }
  set(25, 0, 0, 0, 1);
  const float width = geometry != nullptr ? static_cast<float>(geometry->GetActualWidth()) : 1.0f;
  const float rows = geometry != nullptr ? static_cast<float>(geometry->GetActualHeight()) : 1.0f;
  set(26, params.sphere_radius, static_cast<float>(params.geometry_row), width, rows);
  set(27, params.aabb_min.x, params.aabb_min.y, params.aabb_min.z, static_cast<float>(ConcaveHullRow(params)));
  set(28, params.aabb_max.x, params.aabb_max.y, params.aabb_max.z, 0);
  const ObbShaderTerms obb = MakeObbShaderTerms(params.obb, params.origin);
  set(29, obb.unit_origin.x, obb.unit_origin.y, obb.unit_origin.z, 0);
  set(30, obb.inverse_row_length2.x, obb.inverse_row_length2.y, obb.inverse_row_length2.z, 0);
  d.mode = static_cast<int>(params.mode);
  d.geometry = geometry != nullptr ? geometry->GetTextureHandle() : INVALID_SHADERAPI_TEXTURE_HANDLE;
  return d;
}

inline std::vector<std::byte> PackEnvmapParallaxData(const EnvmapParallaxData& d) {
  std::vector<std::byte> bytes(sizeof d);
  std::memcpy(bytes.data(), &d, sizeof d);
  return bytes;
}

// False when `bytes` is not one packed EnvmapParallaxData.
[[nodiscard]] inline bool UnpackEnvmapParallaxData(const std::vector<std::byte>& bytes, EnvmapParallaxData& d) {
  if (bytes.size() != sizeof d) return false;
  std::memcpy(&d, bytes.data(), sizeof d);
  return d.mode >= 0 && d.mode <= static_cast<int>(ParallaxMode::kConcave);
}

}  // namespace p9
