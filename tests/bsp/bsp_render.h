// Opening a written fixture map the way `parallax9 render MAP.bsp --game GAME` does, for the
// tests that draw it.
#pragma once

#include <filesystem>

#include "bsp_fixture.h"
#include "engine/renderer.h"

namespace p9::test {

inline RenderSetup FixtureSetup(const BspFixture& fx, const std::filesystem::path& cache) {
  RenderSetup setup;
  setup.input = fx.bsp;
  setup.games = {fx.game};
  setup.cache = cache;
  return setup;
}

}  // namespace p9::test
