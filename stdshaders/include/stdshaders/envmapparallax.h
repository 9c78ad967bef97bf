// The parallax data a standard shader reads for a cubemap: pixel registers c21..c28 (Mapbase's
// c21 = origin with w = 1 when correction is on, c22..c25 = OBB rows and (0 0 0 1); parallax9's
// c26 = (sphere radius, geometry row, geometry width, geometry rows), c27/c28 = AABB min/max), the
// mode (the shaders' MODE combo) and the geometry texture. Header-only: the engine packs it into
// InstanceContext::extension for models, stdshaders' SET_ENV_CUBEMAP_PARALLAX unpacks it.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <vector>

#include "materialsystem/icubemaptexture.h"
#include "materialsystem/itexture.h"

namespace p9 {

inline constexpr int kEnvmapParallaxFirstRegister = 21;
// The loop bounds the ps_3_0 convex/concave shaders are validated at (their P9_SPEC_CONSTANT
// defaults): 255 planes is one ps_3_0 `loop`; 768 triangles are three nested blocks of 256. The
// compile refuses volumes over them, since a shader would silently skip the rest.
inline constexpr int kMaxParallaxPlanes = 255;
inline constexpr int kMaxParallaxTriangles = 768;
inline constexpr int kEnvmapParallaxRegisterCount = 8;

struct EnvmapParallaxData {
  std::array<float, 4 * kEnvmapParallaxRegisterCount> registers{};  // c21..c28
  int mode = 0;                                                    // ParallaxMode as an int
  ShaderAPITextureHandle_t geometry = INVALID_SHADERAPI_TEXTURE_HANDLE;
};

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
  set(27, params.aabb_min.x, params.aabb_min.y, params.aabb_min.z, 0);
  set(28, params.aabb_max.x, params.aabb_max.y, params.aabb_max.z, 0);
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
inline bool UnpackEnvmapParallaxData(const std::vector<std::byte>& bytes, EnvmapParallaxData& d) {
  if (bytes.size() != sizeof d) return false;
  std::memcpy(&d, bytes.data(), sizeof d);
  return d.mode >= 0 && d.mode <= static_cast<int>(ParallaxMode::kConcave);
}

}  // namespace p9
