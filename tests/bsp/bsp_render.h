// Opening a written fixture map the way `parallax9 render MAP.bsp --game GAME` does, for the
// tests that draw it.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "bsp_fixture.h"
#include "engine/camera.h"
#include "engine/renderer.h"

namespace p9::test {

inline RenderSetup FixtureSetup(const BspFixture& fx, const std::filesystem::path& cache) {
  RenderSetup setup;
  setup.input = fx.bsp;
  setup.games = {fx.game};
  setup.cache = cache;
  return setup;
}

// The map's camera entity `name` at width x height.
inline Camera CameraOf(Renderer& r, const std::string& name, int width, int height) {
  Diagnostics d;
  Camera c = CameraFromEntity(r.GetScene().Map(), name, d).value_or(Camera{});
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  c.width = width, c.height = height;
  return c;
}

// The ray through pixel (x, y) (its centre, or any point of it: x, y fractional) of `c`:
// D3DXMatrixPerspectiveFovLH with the horizontal fov, worked out here from the camera's angles.
inline std::pair<glm::dvec3, glm::dvec3> PixelRay(const Camera& c, double x, double y) {
  const AngleBasis b = AngleVectors(c.angles);
  const double t = std::tan(glm::radians(c.fov_x_degrees) / 2);
  const double nx = x / c.width * 2 - 1, ny = 1 - y / c.height * 2;
  return {c.origin, glm::normalize(b.forward + b.right * (nx * t) + b.up * (ny * t * c.height / c.width))};
}
inline std::pair<glm::dvec3, glm::dvec3> PixelRay(const Camera& c, int x, int y) { return PixelRay(c, x + 0.5, y + 0.5); }

}  // namespace p9::test
