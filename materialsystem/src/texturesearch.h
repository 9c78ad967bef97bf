// Case-insensitive, either-slash file lookup (Source's filesystem behaves so on Windows).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "filesystem/filesystem.h"
#include "tier1/strtools.h"  // ToLower

namespace p9 {

// "DEV\\Dev_Foo.VTF" -> "dev/dev_foo.vtf"-style key parts: backslashes to slashes, no leading
// slash, no "materials/" prefix, no trailing ".vtf".
std::string NormalizeTextureName(std::string_view name);

// ResolveCaseInsensitive (loose-file lookup) lives in the filesystem library now.

}  // namespace p9
