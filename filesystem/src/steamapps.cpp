#include "steamapps.h"

#include <cstdlib>
#include <set>
#include <system_error>

#include "tier1/keyvalues.h"

namespace p9 {

std::vector<std::filesystem::path> SteamLibraries() {
  std::vector<std::filesystem::path> out;
  std::set<std::filesystem::path> seen;
  const auto add = [&](const std::filesystem::path& library) {
    std::error_code code;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(library, code);
    if (!code && std::filesystem::is_directory(canonical / "steamapps", code) && seen.insert(canonical).second) out.push_back(canonical);
  };
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return out;
  for (const char* root : {".steam/steam", ".local/share/Steam"}) add(std::filesystem::path(home) / root);
  for (std::size_t i = 0, roots = out.size(); i < roots; ++i) {
    // libraryfolders.vdf: "libraryfolders" { "0" { "path" "..." ... } "1" { ... } } (older files:
    // "1" "path" directly).
    KeyValues folders;
    if (!folders.LoadFromFile(out[i] / "steamapps" / "libraryfolders.vdf")) continue;
    for (const KeyValues& root : folders.SubKeys())
      for (const KeyValues& entry : root.SubKeys()) add(entry.IsBlock() ? entry.GetString("path") : entry.GetValue());
  }
  return out;
}

std::optional<std::filesystem::path> SteamAppFolder(unsigned long app_id, const std::vector<std::filesystem::path>& libraries) {
  for (const std::filesystem::path& library : libraries) {
    KeyValues manifest;
    if (!manifest.LoadFromFile(library / "steamapps" / ("appmanifest_" + std::to_string(app_id) + ".acf"))) continue;
    const std::string installdir = manifest.GetString("AppState/installdir");
    if (installdir.empty()) continue;
    std::error_code code;
    const std::filesystem::path folder = library / "steamapps" / "common" / installdir;
    if (std::filesystem::is_directory(folder, code)) return folder;
  }
  return std::nullopt;
}

}  // namespace p9
