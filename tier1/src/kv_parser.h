// The KeyValues grammar on top of the lexer. Internal to tier1; the public entry points are
// KeyValues::LoadFromBuffer and KeyValues::LoadFromFile.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tier1/keyvalues.h"

namespace p9 {

// Files being loaded, outermost first: bounds #include depth and detects cycles.
using IncludeStack = std::vector<std::string>;

// Parses already-decoded text into `root`'s subkeys, then applies #include and #base.
void ParseKeyValuesText(KeyValues& root, std::string_view text, const std::string& file,
                        const KeyValuesOptions& options, Diagnostics& diagnostics, IncludeStack& stack);

// Reads and parses one file into `root` (BOM handling, include stack); false if unreadable.
[[nodiscard]] bool LoadKeyValuesFile(KeyValues& root, const std::filesystem::path& path, const KeyValuesOptions& options,
                                     Diagnostics& diagnostics, IncludeStack& stack);

}  // namespace p9
