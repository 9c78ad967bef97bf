// Opening a bundled scene once per test suite: compile and cubemaps into the build tree.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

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

// kFresh empties the test's cache for the scene first, so the open compiles the map and builds its
// cubemaps; kReuse keeps what an earlier OpenScene of the same test, scene and mode left there (up
// to date, so nothing is rebuilt: a warm start).
enum class Cache { kFresh, kReuse };

// `progress`, when given, receives the renderer's progress lines ("building cubemaps", "up to date").
inline std::unique_ptr<Renderer> OpenScene(const std::string& scene, bool queued = false, Cache cache = Cache::kFresh,
                                           std::vector<std::string>* progress = nullptr) {
  RenderSetup setup;
  setup.input = SourceDir() / "scenes" / (scene + ".vmf");
  setup.games = {SourceDir() / "scenes" / "game"};
  // A fresh cache per test: each test builds its own cubemaps, so no test depends on what another
  // (possibly running at the same time) left, and immediate and queued renderers start alike.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  setup.cache = BinaryDir() / "render_tests" / (std::string(info->test_suite_name()) + "." + info->name()) / (scene + (queued ? "_queued" : ""));
  if (cache == Cache::kFresh) std::filesystem::remove_all(setup.cache);
  setup.cubemap_size = kTestCubemapSize;
  setup.queued = queued;
  if (progress != nullptr) setup.progress = [progress](const std::string& line) { progress->push_back(line); };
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
