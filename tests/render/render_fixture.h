// Opening a bundled scene once per test suite: compile and cubemaps into the build tree.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "engine/renderer.h"

namespace p9::test {

inline std::filesystem::path SourceDir() {
  const char* dir = std::getenv("P9_SOURCE_DIR");
  return dir ? dir : P9_TEST_SOURCE_DIR;
}
inline std::filesystem::path BinaryDir() {
  const char* dir = std::getenv("P9_BINARY_DIR");
  return dir ? dir : P9_TEST_BINARY_DIR;
}

// Small cubemaps and images keep the suite quick on llvmpipe; the goldens are made at these sizes.
inline constexpr int kTestCubemapSize = 32;
inline constexpr int kTestWidth = 160, kTestHeight = 120;

inline std::unique_ptr<Renderer> OpenScene(const std::string& scene, bool queued = false) {
  RenderSetup setup;
  setup.input = SourceDir() / "scenes" / (scene + ".vmf");
  setup.games = {SourceDir() / "scenes" / "game"};
  setup.cache = BinaryDir() / "render_tests" / (scene + (queued ? "_queued" : ""));
  setup.cubemap_size = kTestCubemapSize;
  setup.queued = queued;
  Diagnostics d;
  auto renderer = Renderer::Open(setup, d);
  EXPECT_NE(renderer, nullptr) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  return renderer;
}

inline Camera SceneCamera(Renderer& r, const std::string& name) {
  Diagnostics d;
  std::optional<Camera> camera = CameraFromEntity(r.GetScene().Map(), name, d);
  EXPECT_TRUE(camera.has_value()) << d.ToString();
  Camera c = camera.value_or(Camera{});
  c.width = kTestWidth;
  c.height = kTestHeight;
  return c;
}

}  // namespace p9::test
