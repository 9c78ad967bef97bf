// gameinfo.txt SearchPaths, resolved as Source's FileSystem_LoadSearchPaths does
// (filesystem_init.cpp): |gameinfo_path| is the gameinfo folder, |all_source_engine_paths| and
// plain values are relative to the base folder above it, NAME.vpk means NAME_dir.vpk, and
// FOLDER/* mounts each subfolder and *_dir.vpk there (custom content), |appid_N| is the folder
// Steam installed app N in (steamapps.h).
#include "filesystem/gameinfo.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <system_error>

#include "filesystem/filedata.h"
#include "tier1/keyvalues.h"
#include "tier1/strtools.h"
#include "filesystem/vpk.h"
#include "steamapps.h"

namespace p9 {
namespace {

bool IsContentPath(std::string_view ids) {
  for (std::size_t start = 0; start <= ids.size();) {
    const std::size_t end = std::min(ids.find('+', start), ids.size());
    const std::string id = NormalizeFileKey(ids.substr(start, end - start));
    if (id == "game" || id == "mod") return true;
    start = end + 1;
  }
  return false;
}

// KeyValues keeps no positions, so each entry's line is found by scanning forward from the
// previous one for its key, then its value (entries are in file order).
struct LineFinder {
  std::string_view text;
  std::size_t at = 0;
  int Find(std::string_view token) {
    const std::size_t found = text.find(token, at);
    if (found == std::string_view::npos) return 0;
    at = found + token.size();
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(found), '\n'));
  }
};

struct Resolver {
  std::filesystem::path gameinfo_dir;
  std::filesystem::path base_dir;
  std::string file;
  GameInfo& out;
  Diagnostics& diagnostics;

  // "|gameinfo_path|." is the folder itself: no trailing separator, so paths compare equal.
  static std::filesystem::path Tidy(const std::filesystem::path& path) {
    const std::filesystem::path normal = path.lexically_normal();
    return normal.has_filename() || !normal.has_relative_path() ? normal : normal.parent_path();
  }
  // |appid_N|REST: REST in the folder Steam installed app N in (Source's engine asks Steam for
  // it). Nothing when `value` has no such token; an empty path when no Steam library holds app N.
  std::optional<std::filesystem::path> SteamApp(const std::string& value) const {
    constexpr std::string_view kToken = "|appid_";
    if (!HasPrefixIgnoreCase(value, kToken)) return std::nullopt;
    const std::size_t end = value.find('|', kToken.size());
    const std::string digits = end == std::string::npos ? "" : value.substr(kToken.size(), end - kToken.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return std::filesystem::path();
    const std::optional<std::filesystem::path> folder = SteamAppFolder(std::stoul(digits), SteamLibraries());
    return folder ? Tidy(*folder / value.substr(end + 1)) : std::filesystem::path();
  }
  std::filesystem::path Expand(std::string value) const {
    std::replace(value.begin(), value.end(), '\\', '/');
    if (const std::optional<std::filesystem::path> app = SteamApp(value)) return *app;
    for (const auto& [macro, dir] : {std::pair{std::string_view("|gameinfo_path|"), gameinfo_dir},
                                     std::pair{std::string_view("|all_source_engine_paths|"), base_dir}})
      if (NormalizeFileKey(value.substr(0, std::min(value.size(), macro.size()))) == macro) return Tidy(dir / value.substr(macro.size()));
    if (!value.empty() && value.front() == '/') return Tidy(value);
    return Tidy(base_dir / value);
  }
  void Add(const GameInfoSearchPath& entry, SearchPathKind kind, std::filesystem::path path) {
    GameInfoSearchPath added = entry;
    added.kind = kind;
    added.path = std::move(path);
    for (const GameInfoSearchPath& earlier : out.search_paths)
      if (earlier.kind == kind && earlier.path == added.path) return;  // Source adds a path once
    out.search_paths.push_back(std::move(added));
  }
  void Missing(const GameInfoSearchPath& entry, const std::string& what) {
    diagnostics.Warning({file, entry.line, 0}, "search path " + QuoteForMessage(entry.value) + ": " + what + " does not exist; skipped (as Source)");
  }
  void AddVpk(const GameInfoSearchPath& entry, const std::filesystem::path& path);
  void AddWildcard(const GameInfoSearchPath& entry, const std::filesystem::path& folder);
  void AddEntry(GameInfoSearchPath entry);
};

void Resolver::AddVpk(const GameInfoSearchPath& entry, const std::filesystem::path& path) {
  const std::filesystem::path directory_file = VpkDirectoryFile(path);
  std::error_code code;
  if (std::filesystem::is_regular_file(directory_file, code)) return Add(entry, SearchPathKind::kVpk, directory_file);
  Missing(entry, "VPK '" + directory_file.string() + "'");
}

void Resolver::AddWildcard(const GameInfoSearchPath& entry, const std::filesystem::path& folder) {
  std::error_code code;
  if (!std::filesystem::is_directory(folder, code)) return Missing(entry, "folder '" + folder.string() + "'");
  std::vector<std::filesystem::path> found;
  for (const auto& item : std::filesystem::directory_iterator(folder, code))
    if (item.is_directory(code) || (item.is_regular_file(code) && HasSuffixIgnoreCase(item.path().filename().string(), "_dir.vpk")))
      found.push_back(item.path());
  // Sorted by name, as Windows lists folders, so the order does not depend on the file system.
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return NormalizeFileKey(a.filename().string()) < NormalizeFileKey(b.filename().string()); });
  for (const auto& path : found)
    Add(entry, std::filesystem::is_directory(path, code) ? SearchPathKind::kDirectory : SearchPathKind::kVpk, path);
}

void Resolver::AddEntry(GameInfoSearchPath entry) {
  if (entry.value.empty()) {
    diagnostics.Warning({file, entry.line, 0}, "search path " + QuoteForMessage(entry.path_ids) + " has an empty value; skipped");
    return;
  }
  const std::filesystem::path path = Expand(entry.value);
  if (path.empty()) {
    diagnostics.Warning({file, entry.line, 0}, "search path " + QuoteForMessage(entry.value) +
                                                   ": no Steam library on this machine holds the app its |appid_N| names (Source asks Steam "
                                                   "for the app's folder: install the app, or mount its content with another --game); skipped");
    return;
  }
  std::string value = entry.value;
  std::replace(value.begin(), value.end(), '\\', '/');
  if (value.ends_with("/*")) return AddWildcard(entry, Expand(value.substr(0, value.size() - 2)));
  if (HasSuffixIgnoreCase(value, ".vpk")) return AddVpk(entry, path);
  std::error_code code;
  if (!std::filesystem::is_directory(path, code)) return Missing(entry, "folder '" + path.string() + "'");
  Add(entry, SearchPathKind::kDirectory, path);
}

const KeyValues* Child(const KeyValues& parent, std::string_view name) {
  for (const KeyValues& key : parent.SubKeys())
    if (KeyNameEquals(key.GetName(), name) && key.IsBlock()) return &key;
  return nullptr;
}

// The base folder |all_source_engine_paths| and plain values are relative to: the folder of the
// app FileSystem's SteamAppId names when a Steam library holds it (a sourcemod's base game, as
// Source runs a sourcemod from its base app's folder), else the gameinfo folder's parent.
std::filesystem::path BaseFolder(const KeyValues& filesystem, const std::filesystem::path& dir) {
  const std::string app = filesystem.GetString("SteamAppId", "");
  if (!app.empty() && app.size() <= 9 && app.find_first_not_of("0123456789") == std::string::npos)
    if (const auto folder = SteamAppFolder(std::stoul(app), SteamLibraries())) return folder->lexically_normal();
  return (dir / "..").lexically_normal();
}

}  // namespace

bool ParseGameInfo(const std::filesystem::path& file, std::string_view text, GameInfo& out, Diagnostics& diagnostics) {
  out = GameInfo{};
  out.file = file;
  const std::string name = file.string();
  const std::size_t errors_before = diagnostics.ErrorCount();
  KeyValues document;
  if (!document.LoadFromBuffer(name, text, &diagnostics)) return false;
  const KeyValues* info = Child(document, "GameInfo");
  const KeyValues* fs = info != nullptr ? Child(*info, "FileSystem") : nullptr;
  const KeyValues* paths = fs != nullptr ? Child(*fs, "SearchPaths") : nullptr;
  if (paths == nullptr) {
    const char* missing = info == nullptr ? "a \"GameInfo\" block" : fs == nullptr ? "a \"FileSystem\" block in GameInfo" : "a \"SearchPaths\" block in FileSystem";
    diagnostics.Error({name, 1, 1}, std::string("expected ") + missing);
    return false;
  }
  out.game = info->GetString("game", "");
  const std::filesystem::path dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  Resolver resolver{dir.lexically_normal(), BaseFolder(*fs, dir), name, out, diagnostics};
  LineFinder lines{text};
  (void)lines.Find("SearchPaths");  // entries are searched for after the block's name; 0 when spelt otherwise
  for (const KeyValues& key : paths->SubKeys()) {
    GameInfoSearchPath entry{key.GetName(), key.GetValue(), lines.Find(key.GetName()), SearchPathKind::kDirectory, {}};
    if (const int value_line = lines.Find(key.GetValue()); value_line > 0) entry.line = value_line;
    if (key.IsBlock()) {
      diagnostics.Error({name, entry.line, 0}, "search path " + QuoteForMessage(key.GetName()) + " is a block; expected \"path ids\" \"path\"");
      continue;
    }
    if (IsContentPath(entry.path_ids)) resolver.AddEntry(std::move(entry));
  }
  return diagnostics.ErrorCount() == errors_before;
}

bool ReadGameInfo(const std::filesystem::path& directory, GameInfo& out, Diagnostics& diagnostics) {
  const std::filesystem::path file = directory / "gameinfo.txt";
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diagnostics.Error({file.string(), 0, 0}, "cannot open gameinfo.txt");
    return false;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseGameInfo(file, text, out, diagnostics);
}

}  // namespace p9
