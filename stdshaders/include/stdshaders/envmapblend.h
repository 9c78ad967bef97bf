// Per-pixel blending of up to four cubemap samples (`--blend K`, docs/blending.md): what one
// sample of a blended draw puts in the registers, and the per-instance data the engine packs into
// InstanceContext::extension for stdshaders' SET_ENV_CUBEMAP_BLEND. Header-only, like
// envmapparallax.h, whose single-sample layout (c21..c30) blending leaves untouched.
//
// Registers of slot k (docs/stdshaders.md, "Blended draws"):
//   vertex c16+3k .. c18+3k  world -> influence unit space [0,1]^3 (the vertex shader passes the
//                            unit position to the pixel shader: it is affine, so it interpolates
//                            exactly, and ps_2_b's 32 constants need not hold the rows)
//   pixel  c20+6k            (sample origin, influence shape: 0 box, 1 sphere)
//          c21+6k            (world units per influence unit on each axis, 1 / blenddistance)
//          c22+6k .. c25+6k  the slot's correction (see MakeEnvmapBlendSlot), c25+6k.w = 1 on the
//                            draw's own (K = 1) sample, which takes the weight no influence covers
//   pixel  c4                each slot's place in the blending order (0 = first)
//          c44..c47 (ps_3_0) the same as one-hot rows: row i is 1 on the slot whose place is i
// Samplers: slot 0 on s2 (the single-sample shaders' cubemap sampler), slots 1..3 on s6..s8; the
// map's geometry texture stays on s5.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "stdshaders/envmapparallax.h"

namespace p9 {

inline constexpr int kMaxBlendSamples = 4;       // ps_3_0
inline constexpr int kMaxBlendSamplesPs20b = 2;  // ps_2_b: 32 constants hold two slots of six
inline constexpr int kBlendFirstPixelRegister = 20;
inline constexpr int kBlendSlotPixelRegisters = 6;
inline constexpr int kBlendPlacesPixelRegister = kBlendFirstPixelRegister + kMaxBlendSamples * kBlendSlotPixelRegisters;  // c44..c47
inline constexpr int kBlendFirstVertexRegister = 16;
inline constexpr int kBlendSlotVertexRegisters = 3;
// The convex/concave loop bounds blended ps_3_0 shaders are validated at: four slots of these stay
// under ps_3_0's 65,535 executed instructions. A sample with more geometry is not blended.
inline constexpr int kMaxBlendPlanes = 64;
inline constexpr int kMaxBlendTriangles = 192;

// Whether samples in `modes` (ParallaxMode values, one per slot) have a blended combo: ps_2_b takes
// two slots of none/sphere/aabb/obb; ps_3_0 four, of which at most one convex (with at most two
// others) or concave (with at most one other), the combos that fit its 512 instruction slots
// (the SKIP lines of stdshaders_blend_ps30.glsl, which the validator's estimates set).
[[nodiscard]] inline bool BlendComboFits(const std::vector<int>& modes, bool ps30) {
  const int count = static_cast<int>(modes.size());
  const int convex = static_cast<int>(std::count(modes.begin(), modes.end(), static_cast<int>(ParallaxMode::kConvex)));
  const int concave = static_cast<int>(std::count(modes.begin(), modes.end(), static_cast<int>(ParallaxMode::kConcave)));
  if (count < 1) return false;
  if (!ps30) return count <= kMaxBlendSamplesPs20b && convex + concave == 0;
  if (count > kMaxBlendSamples || convex + concave > 1) return false;
  return !(convex == 1 && count > 3) && !(concave == 1 && count > 2);
}

// Slot k's cube sampler: s2, then s6, s7, s8.
inline Sampler_t BlendCubeSampler(int slot) {
  return static_cast<Sampler_t>(slot == 0 ? SHADER_SAMPLER2 : SHADER_SAMPLER5 + slot);
}

enum class InfluenceShape : int { kBox = 0, kSphere = 1 };

// A sample's influence as the shaders see it: unit = rows * (world, 1) maps it into [0,1]^3 (a
// sphere into the ball of radius 1/2 about (1/2,1/2,1/2)); `scale` is world units per unit on each
// axis, so (1/2 - |unit - 1/2|) * scale is the distance inside the boundary. A sample with no
// volume at all covers everywhere (rows 0, unit always 1/2, weight 1). `volume` orders samples of
// equal priority (smaller first); infinite for the everywhere case.
struct BlendInfluence {
  InfluenceShape shape = InfluenceShape::kBox;
  ObbMatrix rows{glm::vec4(0, 0, 0, 0.5f), glm::vec4(0, 0, 0, 0.5f), glm::vec4(0, 0, 0, 0.5f)};
  glm::vec3 scale{1.0f};
  double volume = std::numeric_limits<double>::infinity();
  bool everywhere = true;
  // World-space bounds of the influence (for "meets the draw's bounds"); unused when everywhere.
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
};

namespace blend_detail {
inline BlendInfluence Box(const ObbMatrix& rows) {
  BlendInfluence b;
  b.shape = InfluenceShape::kBox;
  b.rows = rows;
  b.everywhere = false;
  double volume = 1;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4& r = rows[static_cast<std::size_t>(i)];
    const double length = std::sqrt(double(r.x) * r.x + double(r.y) * r.y + double(r.z) * r.z);
    b.scale[i] = static_cast<float>(1.0 / std::max(length, 1e-18));
    volume *= b.scale[i];
  }
  b.volume = volume;
  // Corners of the unit box back in world space: world = M^-1 (unit - t), M's rows orthogonal.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (int c = 0; c < 8; ++c) {
    glm::dvec3 p(0.0);
    for (int i = 0; i < 3; ++i) {
      const glm::vec4& r = rows[static_cast<std::size_t>(i)];
      const double u = ((c >> i) & 1) - double(r.w);
      const double inv2 = double(b.scale[i]) * b.scale[i];
      p += glm::dvec3(r.x, r.y, r.z) * (u * inv2);
    }
    lo = glm::min(lo, glm::vec3(p));
    hi = glm::max(hi, glm::vec3(p));
  }
  b.bounds_min = lo, b.bounds_max = hi;
  return b;
}
inline BlendInfluence Sphere(const glm::vec3& centre, float radius) {
  BlendInfluence b;
  b.shape = InfluenceShape::kSphere;
  b.everywhere = false;
  const float k = 1.0f / (2.0f * radius);
  for (int i = 0; i < 3; ++i) {
    glm::vec4 row(0.0f);
    row[i] = k;
    row.w = 0.5f - centre[i] * k;
    b.rows[static_cast<std::size_t>(i)] = row;
  }
  b.scale = glm::vec3(2.0f * radius);
  b.volume = 4.0 / 3.0 * 3.14159265358979323846 * double(radius) * radius * radius;
  b.bounds_min = centre - glm::vec3(radius), b.bounds_max = centre + glm::vec3(radius);
  return b;
}
inline ObbMatrix BoundsRows(const glm::vec3& lo, const glm::vec3& hi) {
  ObbMatrix rows{};
  for (int i = 0; i < 3; ++i) {
    const float extent = std::max(hi[i] - lo[i], 1e-6f);
    glm::vec4 row(0.0f);
    row[i] = 1.0f / extent;
    row.w = -lo[i] / extent;
    rows[static_cast<std::size_t>(i)] = row;
  }
  return rows;
}
}  // namespace blend_detail

// A parallax volume used as an influence grows by the blend distance on every side: its own walls
// and floor lie on the volume's boundary, where an influence's weight is 0, and the band is meant
// to lie beyond them (docs/blending.md, "Influence").
inline ObbMatrix GrowBox(const ObbMatrix& rows, float by) {
  ObbMatrix out = rows;
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::vec4& r = rows[i];
    const double length = 1.0 / std::max(std::sqrt(double(r.x) * r.x + double(r.y) * r.y + double(r.z) * r.z), 1e-18);
    const double grow = by / length, k = 1.0 / (1.0 + 2.0 * grow);
    out[i] = glm::vec4(glm::dvec4(r.x * k, r.y * k, r.z * k, (r.w + grow) * k));
  }
  return out;
}

// The influence of a sample: its `influence` sphere (as given), else its parallax volume grown by
// its blend distance (the `influence volume`, or with `influence none` the sphere of its radius,
// its box, or the bounds of its convex/concave volume), else everywhere (mode none, no volume).
inline BlendInfluence MakeBlendInfluence(const CubemapParallaxParams& p) {
  using blend_detail::Box;
  const float grow = std::max(p.blend_distance, 0.0f);
  if (p.influence == PriorityVolume::kSphere && p.influence_radius > 0) return blend_detail::Sphere(p.origin, p.influence_radius);
  if (p.influence == PriorityVolume::kObb) return Box(GrowBox(p.influence_obb, grow));
  switch (p.mode) {
    case ParallaxMode::kSphere: return p.sphere_radius > 0 ? blend_detail::Sphere(p.origin, p.sphere_radius + grow) : BlendInfluence{};
    case ParallaxMode::kObb: return Box(GrowBox(p.obb, grow));
    case ParallaxMode::kAabb:
    case ParallaxMode::kConvex:
    case ParallaxMode::kConcave: return Box(GrowBox(blend_detail::BoundsRows(p.aabb_min, p.aabb_max), grow));
    case ParallaxMode::kNone: break;
  }
  return {};
}

// Blending order: higher priority first, then the smaller influence, then the lower index (the
// caller's tie-break). True when a goes before b.
inline bool BlendsBefore(const CubemapParallaxParams& a, const CubemapParallaxParams& b) {
  if (a.priority != b.priority) return a.priority > b.priority;
  return MakeBlendInfluence(a).volume < MakeBlendInfluence(b).volume;
}

struct EnvmapBlendSlot {
  std::array<float, 4 * kBlendSlotPixelRegisters> pixel{};
  std::array<float, 4 * kBlendSlotVertexRegisters> vertex{};
  int mode = 0;
  ShaderAPITextureHandle_t cubemap = INVALID_SHADERAPI_TEXTURE_HANDLE;
};

struct EnvmapBlendData {
  int count = 0;  // slots in use, 1..kMaxBlendSamples, in blending order
  std::array<EnvmapBlendSlot, kMaxBlendSamples> slots{};
  ShaderAPITextureHandle_t geometry = INVALID_SHADERAPI_TEXTURE_HANDLE;
};

// One slot's registers. The correction registers (c22+6k .. c25+6k) by mode:
//   sphere: (radius, 0, 0, 0)
//   aabb:   (min, 0), (max, 0)
//   obb:    (row i xyz, u(origin)_i) for i = 1..3, then (1 / |row i|^2, base)
//   convex, concave: (geometry row, hull row or -1, geometry width, geometry rows)
inline EnvmapBlendSlot MakeEnvmapBlendSlot(const CubemapParallaxParams& p, ShaderAPITextureHandle_t cubemap, const ITexture* geometry,
                                           bool base) {
  EnvmapBlendSlot s;
  s.mode = static_cast<int>(p.mode);
  s.cubemap = cubemap;
  const BlendInfluence influence = MakeBlendInfluence(p);
  auto set = [&](int reg, float x, float y, float z, float w) {
    const std::size_t at = static_cast<std::size_t>(4 * reg);
    s.pixel[at] = x, s.pixel[at + 1] = y, s.pixel[at + 2] = z, s.pixel[at + 3] = w;
  };
  set(0, p.origin.x, p.origin.y, p.origin.z, static_cast<float>(influence.shape));
  // Everywhere: unit is always 1/2, so the distance inside is scale / 2; 4 / scale makes it 2 -> 1.
  const float inverse_blend = influence.everywhere ? 4.0f : 1.0f / std::max(p.blend_distance, 1e-3f);
  set(1, influence.scale.x, influence.scale.y, influence.scale.z, inverse_blend);
  switch (p.mode) {
    case ParallaxMode::kSphere: set(2, p.sphere_radius, 0, 0, 0); break;
    case ParallaxMode::kAabb:
      set(2, p.aabb_min.x, p.aabb_min.y, p.aabb_min.z, 0);
      set(3, p.aabb_max.x, p.aabb_max.y, p.aabb_max.z, 0);
      break;
    case ParallaxMode::kObb: {
      const ObbShaderTerms t = MakeObbShaderTerms(p.obb, p.origin);
      for (int i = 0; i < 3; ++i) {
        const glm::vec4& row = p.obb[static_cast<std::size_t>(i)];
        set(2 + i, row.x, row.y, row.z, t.unit_origin[i]);
      }
      set(5, t.inverse_row_length2.x, t.inverse_row_length2.y, t.inverse_row_length2.z, 0);
      break;
    }
    case ParallaxMode::kConvex:
    case ParallaxMode::kConcave:
      set(2, static_cast<float>(p.geometry_row), static_cast<float>(p.mode == ParallaxMode::kConcave ? ConcaveHullRow(p) : -1),
          geometry != nullptr ? static_cast<float>(geometry->GetActualWidth()) : 1.0f,
          geometry != nullptr ? static_cast<float>(geometry->GetActualHeight()) : 1.0f);
      break;
    case ParallaxMode::kNone: break;
  }
  s.pixel[4 * 5 + 3] = base ? 1.0f : 0.0f;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4& row = influence.rows[static_cast<std::size_t>(i)];
    s.vertex[static_cast<std::size_t>(4 * i)] = row.x, s.vertex[static_cast<std::size_t>(4 * i + 1)] = row.y;
    s.vertex[static_cast<std::size_t>(4 * i + 2)] = row.z, s.vertex[static_cast<std::size_t>(4 * i + 3)] = row.w;
  }
  return s;
}

// The register slot of each sample: the samples of `d` (in blending order) sorted by mode, stably,
// as the blend combos expect; element k is the index into d.slots of the sample in register slot
// k (k < d.count). SET_ENV_CUBEMAP_BLEND and the engine's trace both use it.
inline std::array<int, kMaxBlendSamples> BlendSlotsByMode(const EnvmapBlendData& d) {
  std::array<int, kMaxBlendSamples> by_mode{0, 1, 2, 3};
  std::stable_sort(by_mode.begin(), by_mode.begin() + std::clamp(d.count, 0, kMaxBlendSamples),
                   [&](int a, int b) { return d.slots[static_cast<std::size_t>(a)].mode < d.slots[static_cast<std::size_t>(b)].mode; });
  return by_mode;
}

// Extension bytes: a tag word first, so the parallax command and the blend command each refuse
// the other's data by more than its size.
inline constexpr std::uint32_t kEnvmapBlendTag = 0x444e4c42;  // "BLND"

inline std::vector<std::byte> PackEnvmapBlendData(const EnvmapBlendData& d) {
  std::vector<std::byte> bytes(sizeof kEnvmapBlendTag + sizeof d);
  std::memcpy(bytes.data(), &kEnvmapBlendTag, sizeof kEnvmapBlendTag);
  std::memcpy(bytes.data() + sizeof kEnvmapBlendTag, &d, sizeof d);
  return bytes;
}

[[nodiscard]] inline bool IsEnvmapBlendData(const std::vector<std::byte>& bytes) {
  std::uint32_t tag = 0;
  if (bytes.size() != sizeof tag + sizeof(EnvmapBlendData)) return false;
  std::memcpy(&tag, bytes.data(), sizeof tag);
  return tag == kEnvmapBlendTag;
}

// False when `bytes` is not one packed EnvmapBlendData with 1..4 slots of known modes.
[[nodiscard]] inline bool UnpackEnvmapBlendData(const std::vector<std::byte>& bytes, EnvmapBlendData& d) {
  if (!IsEnvmapBlendData(bytes)) return false;
  std::memcpy(&d, bytes.data() + sizeof kEnvmapBlendTag, sizeof d);
  if (d.count < 1 || d.count > kMaxBlendSamples) return false;
  for (int i = 0; i < d.count; ++i)
    if (d.slots[static_cast<std::size_t>(i)].mode < 0 || d.slots[static_cast<std::size_t>(i)].mode > static_cast<int>(ParallaxMode::kConcave))
      return false;
  return true;
}

}  // namespace p9
