// Where Steam installed an app, for gameinfo.txt's |appid_N| (Source's engine asks Steam,
// ISteamApps::GetAppInstallDir; without Steam running the same answer is on disk): each Steam
// library's steamapps/appmanifest_N.acf names the app's "installdir" under steamapps/common/.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace p9 {

// The Steam libraries of this user: $HOME/.steam/steam and $HOME/.local/share/Steam (Linux Steam's
// two homes) when they exist, and every "path" their steamapps/libraryfolders.vdf lists.
std::vector<std::filesystem::path> SteamLibraries();

// <library>/steamapps/common/<installdir> of the first library whose appmanifest_<app_id>.acf
// names an installdir that exists; nothing when none does.
std::optional<std::filesystem::path> SteamAppFolder(unsigned long app_id, const std::vector<std::filesystem::path>& libraries);

}  // namespace p9
