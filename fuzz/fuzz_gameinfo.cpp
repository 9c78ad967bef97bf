// gameinfo.txt (filesystem): ParseGameInfo on the text, in a scratch install with base/hl2/,
// base/mod/custom/a/ and base/hl2/x_dir.vpk to resolve against. Every kept search path has a
// `game` or `mod` path ID and a line inside the text; a failed parse reported an error.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "filesystem/filedata.h"
#include "filesystem/gameinfo.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  static const std::filesystem::path base = [] {
    const std::filesystem::path b = fuzz::ScratchDir("gameinfo") / "base";
    std::filesystem::create_directories(b / "hl2");
    std::filesystem::create_directories(b / "mod" / "custom" / "a");
    fuzz::WriteFile(b / "hl2" / "x_dir.vpk", "not read here");
    return b;
  }();
  const std::string_view text = fuzz::AsText(data, size);
  GameInfo info;
  Diagnostics diagnostics;
  const bool ok = ParseGameInfo(base / "mod" / "gameinfo.txt", text, info, diagnostics);
  P9_FUZZ_CHECK(ok != diagnostics.HasErrors());
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  for (const GameInfoSearchPath& path : info.search_paths) {
    const std::string ids = NormalizeFileKey(path.path_ids);
    P9_FUZZ_CHECK(ids.find("game") != std::string::npos || ids.find("mod") != std::string::npos);
    P9_FUZZ_CHECK(path.line >= 0 && path.line <= lines);
    P9_FUZZ_CHECK(!path.path.empty());
  }
  return 0;
}
