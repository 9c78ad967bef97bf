// The one scratch-folder helper of the test suites: a fresh, empty folder under the build tree
// for one test, so a run never sees what an earlier run left.
#pragma once

#include <filesystem>
#include <string_view>

namespace p9::test {

// <build>/<suite>/<name>, emptied and created.
inline std::filesystem::path ScratchDir(std::string_view suite, std::string_view name) {
  const auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace p9::test
