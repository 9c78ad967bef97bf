// The GLSL correction functions on the device against the double-precision reference: inputs in
// RGBA32F textures (one pixel per input), each mode's function writing (direction, fade) to an
// RGBA32F target, compared per pixel by the angle between the directions. Also: the prototype's
// failing case answered right by the shader, and no NaN/Inf over a grid of extreme inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "device_harness.h"
#include "mathlib/parallax.h"
#include "texturepack/fetch.h"
#include "texturepack/pack.h"

namespace p9 {
namespace {

using glm::dvec3;

constexpr int kSize = 64;  // inputs per render: kSize x kSize

// MODE: 0 none, 1 sphere, 2 aabb, 3 obb, 4 convex, 5 concave (p9::ParallaxMode's order).
constexpr const char* kPs = R"(#version 450
#define P9_PARALLAX_GEOMETRY
#include "common/parallax_correct.inc"
layout(binding = 0) uniform sampler2D Positions;
layout(binding = 1) uniform sampler2D Reflections;
layout(binding = 2) uniform sampler2D Geometry;
layout(std140, binding = 1) uniform PSConstants {
  layout(offset = 0) vec4 g_Origin;
  layout(offset = 16) vec4 g_Obb1;
  layout(offset = 32) vec4 g_Obb2;
  layout(offset = 48) vec4 g_Obb3;
  layout(offset = 64) vec4 g_BoxMin;
  layout(offset = 80) vec4 g_BoxMax;
  layout(offset = 96) vec4 g_Params;  // radius, fade distance, geometry row, 0
  layout(offset = 112) vec4 g_Sizes;  // geometry width, rows, input width, height
};
layout(location = 0) out vec4 o;
void main() {
  vec2 uv = gl_FragCoord.xy / g_Sizes.zw;
  vec3 p = textureLod(Positions, uv, 0.0).xyz;
  vec3 r = textureLod(Reflections, uv, 0.0).xyz;
#if MODE == 0
  o = p9ParallaxNone(r);
#elif MODE == 1
  o = p9ParallaxSphere(p, r, g_Origin.xyz, g_Params.x, g_Params.y);
#elif MODE == 2
  o = p9ParallaxAabb(p, r, g_Origin.xyz, g_BoxMin.xyz, g_BoxMax.xyz, g_Params.y);
#elif MODE == 3
  o = p9ParallaxObb(p, r, g_Origin.xyz, g_Obb1, g_Obb2, g_Obb3, g_Params.y);
#elif MODE == 4
  o = p9ParallaxConvex(p, r, g_Origin.xyz, Geometry, g_Sizes.xy, int(g_Params.z), g_Params.y);
#else
  o = p9ParallaxConcave(p, r, g_Origin.xyz, Geometry, g_Sizes.xy, int(g_Params.z), 0, g_Params.y);  // row 0: the room's planes, its hull
#endif
}
)";

const char* const kModeNames[] = {"none", "sphere", "aabb", "obb", "convex", "concave"};

// One scene: a box room [lo, hi] with its sample, as every mode sees it (values as floats).
struct Volume {
  glm::vec3 origin, lo, hi;
  std::array<glm::vec4, 3> rows;
  float radius = 150.0f;
  float fade_distance = 8.0f;
  GeometryTexture geometry;  // row 0: the room's planes, row 1: its 12 triangles
};

Volume MakeVolume(dvec3 lo, dvec3 hi, dvec3 origin) {
  Volume v;
  v.origin = glm::vec3(origin);
  v.lo = glm::vec3(lo);
  v.hi = glm::vec3(hi);
  const ObbRows rows = BoxRows(lo, hi);
  for (int i = 0; i < 3; ++i) v.rows[static_cast<std::size_t>(i)] = glm::vec4(rows[static_cast<std::size_t>(i)]);
  GeometryRowInput planes, triangles;
  planes.origin = triangles.origin = origin;
  planes.kind = GeometryKind::kConvexPlanes;
  for (const glm::dvec4& p : BoxPlanes(lo, hi)) planes.planes.push_back(p);
  triangles.kind = GeometryKind::kConcaveTriangles;
  auto corner = [&](int i) { return dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    triangles.triangles.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
    triangles.triangles.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
  }
  const std::vector<GeometryRowInput> rows_in = {planes, triangles};
  auto packed = PackGeometry(rows_in);
  EXPECT_TRUE(packed.ok());
  v.geometry = std::move(*packed.texture);
  return v;
}

// The reference for one input, from the same float values the device reads.
ParallaxResult Reference(int mode, const Volume& v, glm::vec3 pf, glm::vec3 rf) {
  const dvec3 p(pf), r(rf), o(v.origin);
  switch (mode) {
    case 0: return CorrectNone(r);
    case 1: return CorrectSphere(p, r, o, v.radius, v.fade_distance);
    case 2: return CorrectAabb(p, r, o, dvec3(v.lo), dvec3(v.hi), v.fade_distance);
    case 3: return CorrectObb(p, r, o, {glm::dvec4(v.rows[0]), glm::dvec4(v.rows[1]), glm::dvec4(v.rows[2])}, v.fade_distance);
    default: {
      std::vector<RelativePlane> planes;
      std::vector<RelativeEdge> edges;
      for (int i = 0; i < FetchGeometryHeader(v.geometry, 0).count; ++i) planes.push_back(glm::dvec4(FetchGeometryPlane(v.geometry, 0, i)));
      for (int e = 0; e < FetchGeometryHeader(v.geometry, 0).edges; ++e) {
        const auto ends = FetchGeometryEdge(v.geometry, 0, e);
        edges.push_back({dvec3(ends[0]), dvec3(ends[1])});
      }
      if (mode == 4) return CorrectConvex(p, r, o, planes, edges, v.fade_distance);
      std::vector<RelativeTriangle> triangles;
      for (int i = 0; i < FetchGeometryHeader(v.geometry, 1).count; ++i) {
        const auto t = FetchGeometryTriangle(v.geometry, 1, i);
        triangles.push_back({dvec3(t[0]), dvec3(t[1]), dvec3(t[2])});
      }
      return CorrectConcave(p, r, o, triangles, planes, edges, v.fade_distance);
    }
  }
}

struct Inputs {
  std::vector<glm::vec3> positions, reflections;  // kSize * kSize each
};

class ParallaxRender : public test::DeviceTest {
 public:
  void SetUp() override {
    DeviceTest::SetUp();
    for (int mode = 0; mode < 6; ++mode)
      ps[mode] = PixelShader(std::string("parallax_") + kModeNames[mode], kPs,
                             {{"MODE", std::to_string(mode)}, {"P9_MAX_PLANES", "8"}, {"P9_MAX_TRIANGLES", "16"}});
  }

  // (direction, fade) per input for `mode`, from the device.
  std::vector<glm::vec4> Run(int mode, const Volume& v, const Inputs& in) {
    const test::FloatTextureInput textures[] = {{SHADER_SAMPLER0, kSize, kSize, test::Texels(in.positions)},
                                                {SHADER_SAMPLER1, kSize, kSize, test::Texels(in.reflections)},
                                                {SHADER_SAMPLER2, v.geometry.width, v.geometry.rows, v.geometry.texels}};
    const int row = mode == 5 ? 1 : 0;
    const test::PixelConstants constants{0,
                                         {v.origin.x, v.origin.y, v.origin.z, 1.0f,
                                          v.rows[0].x, v.rows[0].y, v.rows[0].z, v.rows[0].w,
                                          v.rows[1].x, v.rows[1].y, v.rows[1].z, v.rows[1].w,
                                          v.rows[2].x, v.rows[2].y, v.rows[2].z, v.rows[2].w,
                                          v.lo.x, v.lo.y, v.lo.z, 0.0f,
                                          v.hi.x, v.hi.y, v.hi.z, 0.0f,
                                          v.radius, v.fade_distance, static_cast<float>(row), 0.0f,
                                          static_cast<float>(v.geometry.width), static_cast<float>(v.geometry.rows),
                                          static_cast<float>(kSize), static_cast<float>(kSize)}};
    return Draw(ps[mode], kSize, kSize, textures, constants);
  }

  ShaderHandle ps[6]{};
};

const dvec3 kLo(-200, -100, 0), kHi(200, 100, 128), kOrigin(30, -20, 64);

// Inside points (random, on faces, edges and corners, up to 8 units outside) with random and
// axis-parallel reflections; input 0 is the prototype's failing case.
Inputs RoomInputs(dvec3 shift, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), d(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 2);
  Inputs in;
  auto add = [&](dvec3 p, dvec3 r) {
    in.positions.push_back(glm::vec3(p + shift));
    in.reflections.push_back(glm::vec3(r));
  };
  add(dvec3(kHi.x + 1, 0, 64), glm::normalize(dvec3(0.05, 1, 0)));
  while (in.positions.size() < static_cast<std::size_t>(kSize * kSize)) {
    dvec3 p = kLo + (kHi - kLo) * dvec3(unit(rng), unit(rng), unit(rng));
    const int kind = static_cast<int>(in.positions.size() % 8);
    // Snap 1, 2 or 3 coordinates onto faces (faces, edges, corners), or push up to 8 units out.
    for (int c = 0; c < 3 && kind >= 4; ++c)
      if (c < kind - 4 || kind == 7) p[c] = pick(rng) == 0 ? kLo[c] : kHi[c];
    if (kind == 3) p += 8.0 * dvec3(d(rng), d(rng), d(rng));
    dvec3 r(d(rng), d(rng), d(rng));
    if (kind == 1) r = dvec3(0.0), r[pick(rng)] = d(rng) < 0 ? -1.0 : 1.0;  // axis-parallel
    if (kind == 2) r[pick(rng)] = 0.0;                                      // parallel to one face pair
    if (glm::length(r) < 1e-6) r = dvec3(0, 0, 1);
    add(p, r);
  }
  return in;
}

struct ErrorStats {
  double max_angle = 0.0, p99_angle = 0.0, max_fade = 0.0;
  int compared = 0;
};

ErrorStats Compare(int mode, const Volume& v, const Inputs& in, const std::vector<glm::vec4>& device) {
  std::vector<double> angles;
  ErrorStats stats;
  for (std::size_t i = 0; i < device.size(); ++i) {
    const ParallaxResult ref = Reference(mode, v, in.positions[i], in.reflections[i]);
    const dvec3 gpu(device[i]);
    // A concave miss is a far point on both sides; compare its direction like any other.
    angles.push_back(AngleBetween(gpu, ref.direction));
    stats.max_fade = std::max(stats.max_fade, std::abs(static_cast<double>(device[i].w) - ref.fade));
  }
  std::sort(angles.begin(), angles.end());
  stats.compared = static_cast<int>(angles.size());
  stats.max_angle = angles.back();
  stats.p99_angle = angles[angles.size() * 99 / 100];
  return stats;
}

// Documented bounds (docs/parallax.md): the angle between the device's and the reference's
// direction, over inside, on-face, edge, corner and outside inputs, rooms up to 40000 units from
// the world origin. Sphere: tangent rays from points clamped onto the sphere (sqrt of a
// cancelled discriminant). OBB: Mapbase's rows carry the world translation in w, so
// dot(row, (origin, 1)) cancels in float far from the world origin.
constexpr double kMaxAngle[6] = {0.0, 2e-4, 1e-5, 5e-3, 1e-5, 1e-5};
constexpr double kMaxFadeError = 2e-4;

void CheckRoom(ParallaxRender& test, dvec3 shift, const char* name) {
  const Volume v = MakeVolume(kLo + shift, kHi + shift, kOrigin + shift);
  const Inputs in = RoomInputs(shift, 1234);
  for (int mode = 0; mode < 6; ++mode) {
    const auto device = test.Run(mode, v, in);
    const ErrorStats stats = Compare(mode, v, in, device);
    std::cout << name << " " << kModeNames[mode] << ": " << stats.compared << " inputs, max angle " << stats.max_angle
              << " rad, p99 " << stats.p99_angle << " rad, max fade error " << stats.max_fade << "\n";
    EXPECT_LE(stats.max_angle, kMaxAngle[mode]) << name << " " << kModeNames[mode];
    EXPECT_LE(stats.max_fade, kMaxFadeError) << name << " " << kModeNames[mode];
  }
}

TEST_F(ParallaxRender, BoxRoomMatchesTheReference) { CheckRoom(*this, dvec3(0.0), "room"); }

TEST_F(ParallaxRender, BoxRoomAtTheMapEdgeMatchesTheReference) {
  // The same room near Source's ±16384 limit (and beyond on z).
  CheckRoom(*this, dvec3(16000.25, -15999.75, 16383.5), "room at (16000, -16000, 16384)");
  CheckRoom(*this, dvec3(-40000.5, 30000.25, -20000.0), "room at (-40000, 30000, -20000)");
}

TEST_F(ParallaxRender, ShaderAnswersThePrototypesFailingCaseRight) {
  // Input 0: 1 unit outside the +x wall, reflecting out and along it. The shader's exit is the
  // clamped point on the wall; the prototype's plane choice lands 20 units away behind the point.
  const Volume v = MakeVolume(kLo, kHi, kOrigin);
  const Inputs in = RoomInputs(dvec3(0.0), 1234);
  const auto device = Run(4, v, in);
  const dvec3 truth = dvec3(kHi.x, 0, 64) - kOrigin;
  EXPECT_LT(AngleBetween(dvec3(device[0]), truth), 1e-5);
  std::vector<glm::dvec4> planes;
  for (int i = 0; i < 6; ++i) planes.push_back(glm::dvec4(FetchGeometryPlane(v.geometry, 0, i)));
  const ParallaxResult proto = CorrectConvexPrototype(dvec3(in.positions[0]) - kOrigin, dvec3(in.reflections[0]), dvec3(0.0), planes);
  EXPECT_GT(AngleBetween(proto.direction, truth), 0.1) << "the prototype's choice should be wrong here";
}

TEST_F(ParallaxRender, NoNanOrInfOverExtremeInputs) {
  const Volume v = MakeVolume(kLo, kHi, kOrigin);
  const float coords[] = {0.0f, -200.0f, 200.0f, 128.0f, -100.0f, 100.0f, 16384.0f, -16384.0f, 32768.0f, -32768.0f,
                          1.0e5f, -1.0e6f, 30.0f, -20.0f, 64.0f, 1.0e-30f};
  const float dirs[] = {0.0f, 1.0f, -1.0f, 1.0e-30f, -1.0e-30f, 1.0e-7f, 1.0e6f, -1.0e6f, 0.5f, 1.0e-38f};
  std::mt19937 rng(99);
  std::uniform_int_distribution<std::size_t> pc(0, std::size(coords) - 1), pd(0, std::size(dirs) - 1);
  int total_bad = 0;
  for (int round = 0; round < 4; ++round) {
    Inputs in;
    for (int i = 0; i < kSize * kSize; ++i) {
      in.positions.emplace_back(coords[pc(rng)], coords[pc(rng)], coords[pc(rng)]);
      in.reflections.emplace_back(dirs[pd(rng)], dirs[pd(rng)], dirs[pd(rng)]);
    }
    for (int mode = 0; mode < 6; ++mode) {
      const auto device = Run(mode, v, in);
      int bad = 0;
      for (std::size_t i = 0; i < device.size(); ++i) {
        const bool finite = std::isfinite(device[i].x) && std::isfinite(device[i].y) && std::isfinite(device[i].z) &&
                            std::isfinite(device[i].w);
        const ParallaxResult ref = Reference(mode, v, in.positions[i], in.reflections[i]);
        const bool ref_finite = std::isfinite(ref.direction.x) && std::isfinite(ref.direction.y) && std::isfinite(ref.direction.z);
        if ((!finite || !ref_finite) && bad++ < 5)
          ADD_FAILURE() << kModeNames[mode] << " input " << i << ": p (" << in.positions[i].x << ", " << in.positions[i].y << ", "
                        << in.positions[i].z << ") r (" << in.reflections[i].x << ", " << in.reflections[i].y << ", "
                        << in.reflections[i].z << ") -> (" << device[i].x << ", " << device[i].y << ", " << device[i].z << ", "
                        << device[i].w << ")";
      }
      total_bad += bad;
    }
  }
  std::cout << "extreme grid: " << 4 * 6 * kSize * kSize << " evaluations, " << total_bad << " NaN/Inf\n";
  EXPECT_EQ(total_bad, 0);
}

}  // namespace
}  // namespace p9
