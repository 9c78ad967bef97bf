// A Source-style install in a scratch folder: base/mod/gameinfo.txt with loose files, custom/
// content, and base/hl2/ with a VPK, for the gameinfo and search-path tests.
#pragma once

#include <string>

#include "fs_test_util.h"
#include "vpk_writer.h"

namespace p9::test {

inline constexpr const char* kGameInfo = R"("GameInfo"
{
	game	"Test Mod"
	FileSystem
	{
		SearchPaths
		{
			game+mod	|gameinfo_path|custom/*
			game+mod	|gameinfo_path|.
			platform	|all_source_engine_paths|platform
			game		hl2/hl2_misc.vpk
			game		|all_source_engine_paths|hl2
			mod+game	missing_folder
			game		hl2/missing.vpk
			gamebin		|gameinfo_path|bin
		}
	}
}
)";

// base/ with mod/ (gameinfo `text`), mod/custom/{a_pack_dir.vpk,b_folder/,notes.txt}, hl2/, platform/.
inline std::filesystem::path MakeGame(const std::string& test, const std::string& text = kGameInfo) {
  const auto base = ScratchDir("filesystem_tests", test) / "base";
  WriteText(base / "mod" / "gameinfo.txt", text);
  WriteText(base / "mod" / "materials" / "Shared" / "Both.vmt", "loose");
  WriteText(base / "mod" / "materials" / "loose_only.vmt", "loose only");
  std::filesystem::create_directories(base / "mod" / "custom" / "b_folder");
  WriteText(base / "mod" / "custom" / "notes.txt", "not a search path");
  WriteVpk(base / "mod" / "custom" / "a_pack_dir.vpk", 2, {{"materials/custom.vmt", "custom", -1, 0}});
  std::filesystem::create_directories(base / "platform");
  std::filesystem::create_directories(base / "hl2");
  WriteVpk(base / "hl2" / "hl2_misc_dir.vpk", 1,
           {{"materials/shared/both.vmt", "vpk", 0, 0}, {"materials/vpk_only.vmt", "vpk only", 0, 2}});
  return base;
}

}  // namespace p9::test
