// Bundled scenes opened once per (scene, cubemap size), compiled into the build tree.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "engine/renderer.h"
#include "reference/reference.h"

namespace p9::test {

inline std::filesystem::path SourceDir() {
  const char* dir = std::getenv("P9_SOURCE_DIR");
  return dir ? dir : P9_TEST_SOURCE_DIR;
}
inline std::filesystem::path BinaryDir() {
  const char* dir = std::getenv("P9_BINARY_DIR");
  return dir ? dir : P9_TEST_BINARY_DIR;
}

inline constexpr int kWidth = 160, kHeight = 120;

inline std::unique_ptr<Renderer> OpenScene(const std::string& scene, int cubemap_size) {
  RenderSetup setup;
  setup.input = SourceDir() / "scenes" / (scene + ".vmf");
  setup.games = {SourceDir() / "scenes" / "game"};
  setup.cache = BinaryDir() / "reference_tests" / (scene + "_" + std::to_string(cubemap_size));
  setup.cubemap_size = cubemap_size;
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
  c.width = kWidth;
  c.height = kHeight;
  return c;
}

}  // namespace p9::test
