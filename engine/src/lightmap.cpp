#include "engine/lightmap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <thread>

#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include "shaderapi/commandbuffer.h"

namespace p9 {
namespace {

// A grid of luxels in one plane: luxel (i, j) sits at (s0 + i, t0 + j) luxels along the chart's
// axes from its origin, with a margin so every point of its triangles filters inside the chart.
// A flat chart holds a whole face (its triangles share one plane and one vertex normal); any
// other triangle has a chart of its own, whose normal is interpolated like the rasterizer's.
struct Chart {
  std::vector<std::size_t> triangles;
  bool flat = false;
  glm::dvec3 origin{0.0}, u{0.0}, v{0.0};  // a vertex and the in-plane axes (unit)
  glm::dvec3 normal{0.0, 0.0, 1.0};        // a flat chart's (normalised) vertex normal
  std::array<glm::dvec2, 3> q{};           // a one-triangle chart's vertices in luxels
  int s0 = 0, t0 = 0, width = 1, height = 1;
  int x = 0, y = 0;  // where it lands in the page
  bool degenerate = false;
};

constexpr int kMargin = 1;

glm::dvec2 InPlane(const Chart& c, const glm::vec3& p, double luxel) {
  const glm::dvec3 d = glm::dvec3(p) - c.origin;
  return glm::dvec2(glm::dot(d, c.u), glm::dot(d, c.v)) / luxel;
}

// The plane of the chart's first non-degenerate triangle, and the bounds of all its vertices.
Chart MakeChart(std::vector<std::size_t> members, bool flat, const std::vector<LightmapTriangle>& triangles, double luxel) {
  Chart c;
  c.triangles = std::move(members);
  c.flat = flat;
  for (std::size_t k : c.triangles) {
    const LightmapTriangle& t = triangles[k];
    const glm::dvec3 o(t.position[0]), e1 = glm::dvec3(t.position[1]) - o, e2 = glm::dvec3(t.position[2]) - o;
    const glm::dvec3 n = glm::cross(e1, e2);
    if (!(glm::length(n) > 1e-9 * std::max(glm::dot(e1, e1), glm::dot(e2, e2))) || glm::length(e1) == 0.0) continue;
    c.origin = o, c.u = glm::normalize(e1), c.v = glm::normalize(glm::cross(n, e1));
    break;
  }
  const LightmapTriangle& first = triangles[c.triangles.front()];
  const glm::dvec3 vertex_normal(first.normal[0]);
  c.normal = glm::length(vertex_normal) > 0 ? glm::normalize(vertex_normal) : glm::dvec3(0, 0, 1);
  if (glm::length(c.u) == 0.0) {  // only degenerate triangles: one luxel (with its margin), lit at the centroid
    c.degenerate = true;
    c.origin = (glm::dvec3(first.position[0]) + glm::dvec3(first.position[1]) + glm::dvec3(first.position[2])) / 3.0;
    c.width = c.height = 1 + 2 * kMargin;
    c.s0 = c.t0 = -kMargin;
    return c;
  }
  for (std::size_t v = 0; v < 3; ++v) c.q[v] = InPlane(c, first.position[v], luxel);
  glm::dvec2 lo(0.0), hi(0.0);
  for (std::size_t k : c.triangles)
    for (const glm::vec3& p : triangles[k].position) {
      const glm::dvec2 q = InPlane(c, p, luxel);
      lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
  c.s0 = static_cast<int>(std::floor(lo.x)) - kMargin;
  c.t0 = static_cast<int>(std::floor(lo.y)) - kMargin;
  c.width = static_cast<int>(std::ceil(hi.x)) + kMargin - c.s0 + 1;
  c.height = static_cast<int>(std::ceil(hi.y)) + kMargin - c.t0 + 1;
  return c;
}

// Whether a face's triangles share one vertex normal and one plane (to 10⁻⁴ of their extent), so
// one chart lit with that normal is what the rasterizer would interpolate on every one of them.
bool IsFlat(const std::vector<std::size_t>& members, const std::vector<LightmapTriangle>& triangles) {
  const LightmapTriangle& first = triangles[members.front()];
  const glm::dvec3 normal(first.normal[0]), origin(first.position[0]);
  glm::dvec3 plane(0.0);
  double extent = 0;
  for (std::size_t k : members) {
    const LightmapTriangle& t = triangles[k];
    const glm::dvec3 n = glm::cross(glm::dvec3(t.position[1]) - glm::dvec3(t.position[0]), glm::dvec3(t.position[2]) - glm::dvec3(t.position[0]));
    if (glm::length(n) > glm::length(plane)) plane = n;
    for (std::size_t v = 0; v < 3; ++v) {
      if (glm::length(glm::dvec3(t.normal[v]) - normal) > 1e-5) return false;
      extent = std::max(extent, glm::length(glm::dvec3(t.position[v]) - origin));
    }
  }
  if (!(glm::length(plane) > 0)) return false;
  plane = glm::normalize(plane);
  for (std::size_t k : members)
    for (const glm::vec3& p : triangles[k].position)
      if (std::abs(glm::dot(glm::dvec3(p) - origin, plane)) > 1e-4 * std::max(extent, 1.0)) return false;
  return true;
}

// One chart per face (the triangles of a group, when they are flat), one per triangle otherwise.
std::vector<Chart> MakeCharts(const std::vector<LightmapTriangle>& triangles, double luxel) {
  std::map<int, std::vector<std::size_t>> groups;
  std::vector<Chart> charts;
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    if (triangles[k].face >= 0)
      groups[triangles[k].face].push_back(k);
    else
      charts.push_back(MakeChart({k}, false, triangles, luxel));
  }
  for (auto& [face, members] : groups) {
    if (IsFlat(members, triangles)) {
      charts.push_back(MakeChart(std::move(members), true, triangles, luxel));
    } else {
      for (std::size_t k : members) charts.push_back(MakeChart({k}, false, triangles, luxel));
    }
  }
  return charts;
}

// The position and normal the rasterizer interpolates at chart point (s, t) luxels, extrapolated
// linearly outside the triangle as the chart's margin needs.
std::pair<glm::dvec3, glm::dvec3> ChartPoint(const Chart& c, const LightmapTriangle& t, double s, double tt, double luxel) {
  if (c.degenerate) {
    const glm::dvec3 n = glm::dvec3(t.normal[0]) + glm::dvec3(t.normal[1]) + glm::dvec3(t.normal[2]);
    return {c.origin, glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1)};
  }
  const glm::dvec3 position = c.origin + luxel * (s * c.u + tt * c.v);
  if (c.flat) return {position, c.normal};
  const glm::dvec2 a = c.q[1] - c.q[0], b = c.q[2] - c.q[0], p = glm::dvec2(s, tt) - c.q[0];
  const double det = a.x * b.y - a.y * b.x;
  const double b1 = (p.x * b.y - p.y * b.x) / det, b2 = (a.x * p.y - a.y * p.x) / det;
  glm::dvec3 n = (1.0 - b1 - b2) * glm::dvec3(t.normal[0]) + b1 * glm::dvec3(t.normal[1]) + b2 * glm::dvec3(t.normal[2]);
  if (!(glm::length(n) > 1e-12)) n = glm::cross(c.u, c.v);
  return {position, glm::normalize(n)};
}

}  // namespace

glm::dvec3 LightContribution(const InstanceLight& l, const glm::dvec3& position, const glm::dvec3& n) {
  const glm::dvec3 colour(l.color[0], l.color[1], l.color[2]), axis(l.direction[0], l.direction[1], l.direction[2]);
  if (l.kind == LightKind::kDirectional) return colour * std::max(-glm::dot(n, axis), 0.0);
  const glm::dvec3 to = glm::dvec3(l.position[0], l.position[1], l.position[2]) - position;
  const double length = glm::length(to);
  const glm::dvec3 dir = to / std::max(length, 1.0e-4);
  const double lambert = std::max(glm::dot(n, dir), 0.0);
  const double d = std::max(length, 1.0);  // VRAD: dist = max(dist, 1)
  double falloff = 1.0 / (l.attenuation[0] + d * (l.attenuation[1] + d * l.attenuation[2]));
  if (l.kind == LightKind::kSpot) {
    const double a = -glm::dot(dir, axis);  // the cosine to the spot's axis
    if (!(a > l.outer_cos)) return glm::dvec3(0.0);
    falloff *= a;  // VRAD multiplies a spot's falloff by it
    if (a <= l.inner_cos) {  // the fringe between the cones
      double t = std::clamp((a - l.outer_cos) / (double{l.inner_cos} - l.outer_cos), 0.0, 1.0);
      if (l.exponent != 0.0f && l.exponent != 1.0f) t = std::pow(t, double{l.exponent});
      falloff *= t;
    }
  }
  return colour * (lambert * falloff);
}

glm::dvec3 DiffuseLighting(const InstanceContext& lighting, const glm::dvec3& position, const glm::dvec3& n) {
  // The ambient cube: each axis' face by the sign of the normal, weighted by its square.
  const auto& cube = lighting.ambient_cube;
  auto face = [&](int axis) {
    const auto& c = cube[static_cast<std::size_t>(2 * axis + (n[axis] >= 0.0 ? 0 : 1))];
    return glm::dvec3(c[0], c[1], c[2]);
  };
  glm::dvec3 light = n.x * n.x * face(0) + n.y * n.y * face(1) + n.z * n.z * face(2);
  const std::size_t count = std::min(lighting.lights.size(), static_cast<std::size_t>(kMaxInstanceLights));
  for (std::size_t i = 0; i < count; ++i) light += LightContribution(lighting.lights[i], position, n);
  return light;
}

PackedCharts PackCharts(const std::vector<ChartSize>& charts, int max_dimension) {
  PackedCharts out;
  double total = 0;
  int widest = 1;
  for (const ChartSize& c : charts) {
    total += static_cast<double>(c.width) * c.height;
    widest = std::max({widest, c.width, c.height});
  }
  out.width = 1;
  while (out.width < std::sqrt(total)) out.width *= 2;
  out.width = std::clamp(out.width, widest, std::max(max_dimension, widest));
  // Shelves, tallest charts first.
  std::vector<std::size_t> order(charts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return charts[a].height > charts[b].height; });
  out.corner.resize(charts.size());
  int x = 0, y = 0, shelf = 0;
  for (std::size_t i : order) {
    if (x + charts[i].width > out.width) x = 0, y += shelf, shelf = 0;
    out.corner[i] = {x, y};
    x += charts[i].width;
    shelf = std::max(shelf, charts[i].height);
  }
  out.height = std::max(y + shelf, 1);
  out.fits = widest <= max_dimension && out.height <= max_dimension;
  return out;
}

namespace {

// The world's triangles in Embree, for occlusion only (both sides block).
class Occluders {
 public:
  explicit Occluders(const std::vector<LightmapTriangle>& triangles) {
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) return;
    scene_ = rtcNewScene(device_);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
    for (std::size_t k = 0; k < triangles.size(); ++k)
      for (std::size_t v = 0; v < 3; ++v) {
        for (int c = 0; c < 3; ++c) vertices[9 * k + 3 * v + static_cast<std::size_t>(c)] = triangles[k].position[v][c];
        indices[3 * k + v] = static_cast<unsigned>(3 * k + v);
      }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
  }
  ~Occluders() {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    if (device_ != nullptr) rtcReleaseDevice(device_);
  }
  Occluders(const Occluders&) = delete;
  Occluders& operator=(const Occluders&) = delete;
  bool Ready() const { return scene_ != nullptr; }

  // How far along unit `dir` from `origin` the first triangle is, up to `distance` (else distance).
  double Hit(const glm::dvec3& origin, const glm::dvec3& dir, double distance) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(origin.x), rh.ray.org_y = static_cast<float>(origin.y), rh.ray.org_z = static_cast<float>(origin.z);
    rh.ray.dir_x = static_cast<float>(dir.x), rh.ray.dir_y = static_cast<float>(dir.y), rh.ray.dir_z = static_cast<float>(dir.z);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = static_cast<float>(distance);
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? distance : double{rh.ray.tfar};
  }

  // Whether anything lies on the segment from `origin` along unit `dir` up to `distance`.
  bool Blocked(const glm::dvec3& origin, const glm::dvec3& dir, double distance) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = static_cast<float>(origin.x), ray.org_y = static_cast<float>(origin.y), ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(dir.x), ray.dir_y = static_cast<float>(dir.y), ray.dir_z = static_cast<float>(dir.z);
    ray.tnear = 0.0f;
    ray.tfar = static_cast<float>(distance);
    ray.mask = 0xFFFFFFFFu;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 ClosestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Where a luxel's shadow rays start: its point moved onto the chart's own triangles (a margin
// luxel lies past the face's edge, often inside the neighbouring brush), a little in from the
// edge towards that triangle's centroid, then kShadowBias off the surface along the normal. A
// face may also run on under another brush (brushes overlap at a room's corners): as VRAD pulls a
// sample that is in solid towards its face's centre, a point the centroid cannot see is moved to
// just short of what is in the way, so the luxels the corner's bilinear filter reads see the room.
glm::dvec3 ShadowOrigin(const Occluders& occluders, const Chart& c, const std::vector<LightmapTriangle>& triangles, const glm::dvec3& p, const glm::dvec3& n) {
  constexpr double kInset = 0.125;
  double best = std::numeric_limits<double>::infinity();
  glm::dvec3 on = p, centroid = p;
  for (std::size_t k : c.triangles) {
    const LightmapTriangle& t = triangles[k];
    const glm::dvec3 a(t.position[0]), b(t.position[1]), cc(t.position[2]), middle = (a + b + cc) / 3.0;
    glm::dvec3 q = ClosestOnTriangle(p, a, b, cc);
    const double distance = glm::length(q - p);
    if (distance > 1e-9) {
      const glm::dvec3 inward = middle - q;
      const double room = glm::length(inward);
      if (room > 0) q += inward * (std::min(kInset, room) / room);
    }
    if (distance < best) best = distance, on = q, centroid = middle;
  }
  const glm::dvec3 origin = on + n * kShadowBias, from = centroid + n * kShadowBias, to = origin - from;
  const double length = glm::length(to);
  if (!(length > kInset)) return origin;
  const double clear = occluders.Hit(from, to / length, length);
  return clear >= length ? origin : from + to * (std::max(clear - kInset, 0.0) / length);
}

// kSkyAmbientRays directions spread evenly over the sphere (a Fibonacci spiral).
std::vector<glm::dvec3> SkyDirections() {
  std::vector<glm::dvec3> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSkyAmbientRays; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kSkyAmbientRays, r = std::sqrt(1.0 - z * z), phi = golden * i;
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

struct BakeContext {
  const std::vector<LightmapTriangle>& triangles;
  const BakeLighting& lighting;
  const Occluders& occluders;
  std::vector<glm::dvec3> sky;
};

// VRAD's sky ambient weight: the share of the cosine-weighted hemisphere over n from which a ray
// reaches the sky (GatherSampleAmbientSkySSE: the visible directions' dots over all their dots).
double SkyVisibility(const BakeContext& b, const glm::dvec3& origin, const glm::dvec3& n) {
  double all = 0, seen = 0;
  for (const glm::dvec3& d : b.sky) {
    const double dot = glm::dot(n, d);
    if (!(dot > 1e-3)) continue;
    all += dot;
    if (!b.occluders.Blocked(origin, d, kSkyDistance)) seen += dot;
  }
  return all > 0 ? seen / all : 0.0;
}

// One luxel: every light that reaches it unblocked, plus the ambient times `sky` (its sky
// visibility, 1 without sky ambient).
glm::dvec3 BakeLuxel(const BakeContext& b, const glm::dvec3& origin, const glm::dvec3& p, const glm::dvec3& n, double sky) {
  const std::array<float, 3>& a = b.lighting.ambient;
  glm::dvec3 light = glm::dvec3(a[0], a[1], a[2]) * sky;
  for (const InstanceLight& l : b.lighting.lights) {
    const glm::dvec3 add = LightContribution(l, p, n);
    if (!(add.x > 0 || add.y > 0 || add.z > 0)) continue;  // no light here: no ray
    glm::dvec3 dir;
    double distance = kSkyDistance;
    if (l.kind == LightKind::kDirectional) {
      dir = -glm::dvec3(l.direction[0], l.direction[1], l.direction[2]);
    } else {
      const glm::dvec3 to = glm::dvec3(l.position[0], l.position[1], l.position[2]) - origin;
      distance = glm::length(to);
      if (!(distance > 0)) continue;
      dir = to / distance;
    }
    if (!b.occluders.Blocked(origin, dir, distance)) light += add;
  }
  return light;
}

// One chart's luxels into the page. The sky visibility, soft by nature, is traced every
// kSkyAmbientStep luxels (and at the last row and column) and bilinearly interpolated between.
void BakeChart(const BakeContext& b, const Chart& c, double luxel, Lightmap& out) {
  const bool sky = b.lighting.sky_ambient && (b.lighting.ambient[0] > 0 || b.lighting.ambient[1] > 0 || b.lighting.ambient[2] > 0);
  auto point = [&](int i, int j) { return ChartPoint(c, b.triangles[c.triangles.front()], c.s0 + i, c.t0 + j, luxel); };
  const int gw = (c.width - 1 + kSkyAmbientStep - 1) / kSkyAmbientStep + 1, gh = (c.height - 1 + kSkyAmbientStep - 1) / kSkyAmbientStep + 1;
  auto node = [&](int g, int size) { return std::min(g * kSkyAmbientStep, size - 1); };
  std::vector<double> grid(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh), b.lighting.sky_ambient ? 0.0 : 1.0);
  if (sky)
    for (int gj = 0; gj < gh; ++gj)
      for (int gi = 0; gi < gw; ++gi) {
        const auto [p, n] = point(node(gi, c.width), node(gj, c.height));
        grid[static_cast<std::size_t>(gj * gw + gi)] = SkyVisibility(b, ShadowOrigin(b.occluders, c, b.triangles, p, n), n);
      }
  for (int j = 0; j < c.height; ++j)
    for (int i = 0; i < c.width; ++i) {
      const auto [p, n] = point(i, j);
      const int gi = std::min(i / kSkyAmbientStep, gw - 1), gj = std::min(j / kSkyAmbientStep, gh - 1);
      const int gi1 = std::min(gi + 1, gw - 1), gj1 = std::min(gj + 1, gh - 1);
      const int x0 = node(gi, c.width), x1 = node(gi1, c.width), y0 = node(gj, c.height), y1 = node(gj1, c.height);
      const double fx = x1 > x0 ? double(i - x0) / (x1 - x0) : 0.0, fy = y1 > y0 ? double(j - y0) / (y1 - y0) : 0.0;
      auto at = [&](int x, int y) { return grid[static_cast<std::size_t>(y * gw + x)]; };
      const double visibility = (1 - fy) * ((1 - fx) * at(gi, gj) + fx * at(gi1, gj)) + fy * ((1 - fx) * at(gi, gj1) + fx * at(gi1, gj1));
      const glm::dvec3 light = BakeLuxel(b, b.lighting.lights.empty() ? p : ShadowOrigin(b.occluders, c, b.triangles, p, n), p, n, visibility);
      float* texel = &out.texels[(static_cast<std::size_t>(c.y + j) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(c.x + i)) * 4];
      texel[0] = static_cast<float>(light.x), texel[1] = static_cast<float>(light.y), texel[2] = static_cast<float>(light.z), texel[3] = 1.0f;
    }
}

}  // namespace

LightmapResult BakeLightmap(const std::vector<LightmapTriangle>& triangles, const BakeLighting& lighting, const LightmapOptions& options) {
  double luxel = options.luxel_size;
  std::vector<Chart> charts;
  PackedCharts packed;
  for (int attempt = 0;; ++attempt) {
    charts = MakeCharts(triangles, luxel);
    std::vector<ChartSize> sizes;
    double total = 0;
    for (const Chart& c : charts) {
      sizes.push_back({c.width, c.height});
      total += static_cast<double>(c.width) * c.height;
    }
    if (total <= static_cast<double>(options.max_luxels)) {
      packed = PackCharts(sizes, options.max_dimension);
      if (packed.fits) break;
    }
    if (attempt == 64)
      return {std::nullopt, std::to_string(triangles.size()) + " triangles do not fit a " + std::to_string(options.max_dimension) + "² lightmap page even at " +
                                std::to_string(luxel) + " units per luxel"};
    luxel *= std::max(1.25, std::sqrt(total / static_cast<double>(options.max_luxels)) * 1.02);
  }
  const Occluders occluders(triangles);
  if (!occluders.Ready()) return {std::nullopt, "embree: rtcNewDevice failed"};
  const BakeContext context{triangles, lighting, occluders, SkyDirections()};
  Lightmap out;
  out.width = packed.width, out.height = packed.height, out.luxel_size = static_cast<float>(luxel);
  out.texels.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4, 0.0f);
  out.uvs.resize(triangles.size());
  for (std::size_t k = 0; k < charts.size(); ++k) charts[k].x = packed.corner[k][0], charts[k].y = packed.corner[k][1];
  // Charts are independent: the threads take them in turn.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < charts.size();) BakeChart(context, charts[k], luxel, out);
  };
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < std::max(1u, std::thread::hardware_concurrency()); ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  for (const Chart& c : charts)
    // A vertex at chart point q lands q - (s0, t0) luxels into the chart; texel centres are at +0.5.
    for (std::size_t k : c.triangles)
      for (std::size_t v = 0; v < 3; ++v) {
        const glm::dvec2 q = c.degenerate ? glm::dvec2(0.0) : InPlane(c, triangles[k].position[v], luxel);
        out.uvs[k][v] = glm::vec2(static_cast<float>((c.x + q.x - c.s0 + 0.5) / out.width), static_cast<float>((c.y + q.y - c.t0 + 0.5) / out.height));
      }
  return {std::move(out), ""};
}

}  // namespace p9
