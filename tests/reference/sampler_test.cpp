// The CPU cube sampler and the Embree tracer on cases with a known answer: texels found by the face
// table, a smooth analytic environment, and a sphere probe (a tessellated spherical room around the
// sample, where the reference direction must be the sphere correction's).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "mathlib/parallax.h"
#include "reference/reference.h"

namespace p9 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Direction through the centre of texel (x, y) of `face` (the face table written out again).
glm::dvec3 TexelDirection(int face, int x, int y, int size) {
  const double s = (2.0 * x + 1) / size - 1, t = (2.0 * y + 1) / size - 1;
  const glm::dvec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::dvec3 right[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  const glm::dvec3 down[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  return forward[face] + s * right[face] + t * down[face];
}

// A strip whose every texel holds an analytic function of its centre direction.
template <class F>
CubeImage MakeCube(int n, F f) {
  Image strip(n, 6 * n);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::dvec3 c = f(face, x, y, glm::normalize(TexelDirection(face, x, y, n)));
        float* p = strip.At(x, face * n + y);
        p[0] = static_cast<float>(c.x), p[1] = static_cast<float>(c.y), p[2] = static_cast<float>(c.z), p[3] = 1;
      }
  std::string error;
  auto cube = CubeImage::FromStrip(std::move(strip), &error);
  EXPECT_TRUE(cube.has_value()) << error;
  return std::move(*cube);
}

TEST(CubeSampler, TexelCentresGiveTheirTexel) {
  const int n = 8;
  const CubeImage cube = MakeCube(n, [](int face, int x, int y, const glm::dvec3&) { return glm::dvec3(face, x, y); });
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::dvec3 d = TexelDirection(face, x, y, n);
        const glm::vec3 c = cube.Sample(d * 3.5);  // any length
        EXPECT_NEAR(c.x, face, 1e-5);
        EXPECT_NEAR(c.y, x, 1e-5);
        EXPECT_NEAR(c.z, y, 1e-5);
        int f = -1, tx = -1, ty = -1;
        CubeImage::FaceTexel(d, n, f, tx, ty);
        EXPECT_EQ(f, face);
        EXPECT_EQ(tx, x);
        EXPECT_EQ(ty, y);
      }
}

TEST(CubeSampler, BilinearFollowsASmoothEnvironment) {
  // colour = 0.5 + 0.5 * direction: linear in the direction, so bilinear filtering within a face
  // is close everywhere (to the face's curvature), exact at texel centres.
  const int n = 64;
  const CubeImage cube = MakeCube(n, [](int, int, int, const glm::dvec3& d) { return 0.5 + 0.5 * d; });
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    const glm::vec3 c = cube.Sample(d);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(static_cast<double>(c[k]) - (0.5 + 0.5 * d[k])));
  }
  EXPECT_LT(worst, 0.02);
}

TEST(CubeSampler, RejectsAStripOfTheWrongShape) {
  std::string error;
  EXPECT_FALSE(CubeImage::FromStrip(Image(8, 40), &error).has_value());
  EXPECT_NE(error.find("8x40"), std::string::npos) << error;
}

// A UV sphere of `radius` around `centre` (segments x rings), as the scene's triangle soup.
std::vector<std::array<glm::vec3, 3>> SphereTriangles(const glm::dvec3& centre, double radius, int segments, int rings) {
  auto point = [&](int i, int j) {
    const double phi = 2 * kPi * i / segments, theta = kPi * j / rings;
    return glm::vec3(centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
  };
  std::vector<std::array<glm::vec3, 3>> tris;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const glm::vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      if (j > 0) tris.push_back({a, b, c});
      if (j < rings - 1) tris.push_back({a, c, d});
    }
  return tris;
}

TEST(RayTracer, HitsASphereWhereTheQuadraticSays) {
  const glm::dvec3 centre(100, -50, 64);
  const double radius = 200;
  const int segments = 256, rings = 128;
  const RayTracer tracer(SphereTriangles(centre, radius, segments, rings));
  EXPECT_EQ(tracer.TriangleCount(), static_cast<std::size_t>(segments * (2 * rings - 2)));
  // The tessellation lies inside the sphere by at most the sagitta of one segment.
  const double sagitta = radius * (1 - std::cos(2 * kPi / segments)) * 2;
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  for (int i = 0; i < 500; ++i) {
    const glm::dvec3 start = centre + radius * glm::dvec3(u(rng), u(rng), u(rng)) * 0.57;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    const auto hit = tracer.Intersect(start, dir);
    const auto exact = IntersectLineSphere(start, dir, centre, radius);
    ASSERT_TRUE(hit.has_value());
    ASSERT_TRUE(exact.has_value());
    EXPECT_LE(*hit, exact->exit + 1e-3);
    EXPECT_GE(*hit, exact->exit - sagitta * 4 - 1e-3);
  }
  // A ray from outside pointing away escapes.
  EXPECT_FALSE(tracer.Intersect(centre + glm::dvec3(0, 0, 2 * radius), {0, 0, 1}).has_value());
}

TEST(RayTracer, SphereProbeReferenceDirectionIsTheSphereCorrection) {
  // A probe at the centre of a spherical room: the reference looks its cubemap up along
  // hit - origin, which for a sphere is exactly what mode sphere computes.
  const glm::dvec3 origin(-30, 20, 90);
  const double radius = 256;
  const RayTracer tracer(SphereTriangles(origin, radius, 256, 128));
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    glm::dvec3 offset(u(rng), u(rng), u(rng));
    if (glm::length(offset) > 1) offset = glm::normalize(offset);
    const glm::dvec3 position = origin + offset * radius * 0.8;
    const glm::dvec3 reflection = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    const auto t = tracer.Intersect(position, reflection);
    ASSERT_TRUE(t.has_value());
    const glm::dvec3 reference = glm::normalize(position + reflection * *t - origin);
    const ParallaxResult sphere = CorrectSphere(position, reflection, origin, radius);
    const double angle = std::acos(std::clamp(glm::dot(reference, glm::normalize(sphere.direction)), -1.0, 1.0));
    worst = std::max(worst, angle);
  }
  // Tessellation only: far below one texel of a 128 cubemap (~0.012 rad).
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace p9
