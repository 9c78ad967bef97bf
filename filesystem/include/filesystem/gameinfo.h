// gameinfo.txt's search paths (Source: FileSystem_LoadSearchPaths in filesystem_init.cpp).
//
//   "GameInfo" { "FileSystem" { "SearchPaths" {
//       "game+mod"  "|gameinfo_path|."             // the folder holding gameinfo.txt
//       "game"      "|all_source_engine_paths|hl2" // relative to the base folder
//       "game"      "hl2/hl2_textures.vpk"         // a VPK: hl2/hl2_textures_dir.vpk
//       "game+mod"  "custom/*"                     // every subfolder and *_dir.vpk of custom/
//   } } }
//
// The base folder is the folder of the app FileSystem's "SteamAppId" names when a Steam library
// holds it (a sourcemod's base game), else the parent of the gameinfo folder (where Source's
// executable lives); a plain value is relative to it. "|appid_N|" is app N's folder. Only entries whose path IDs include `game` or `mod` are kept
// (content lookup); `platform`, `gamebin`, `executable_path`... are skipped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tier1/diagnostic.h"

namespace p9 {

enum class SearchPathKind { kDirectory, kVpk };

struct GameInfoSearchPath {
  std::string path_ids;  // the key as written: "game+mod"
  std::string value;     // as written: "|gameinfo_path|."
  int line = 0;          // where the entry is in gameinfo.txt
  SearchPathKind kind = SearchPathKind::kDirectory;
  std::filesystem::path path;  // the folder, or the VPK's directory file (NAME_dir.vpk)
};

struct GameInfo {
  std::filesystem::path file;  // DIR/gameinfo.txt
  std::string game;            // the "game" key (the mod's title)
  std::vector<GameInfoSearchPath> search_paths;  // content paths that exist, in file order
};

// Reads DIR/gameinfo.txt. Syntax errors and a missing GameInfo/FileSystem/SearchPaths block are
// errors (file:line); a path that does not exist is a warning and is left out, as Source skips
// it. False when there were errors.
[[nodiscard]] bool ReadGameInfo(const std::filesystem::path& directory, GameInfo& out, Diagnostics& diagnostics);

// The same from text (the fuzzer, tests): `file` names it and fixes the folders.
[[nodiscard]] bool ParseGameInfo(const std::filesystem::path& file, std::string_view text, GameInfo& out, Diagnostics& diagnostics);

}  // namespace p9
