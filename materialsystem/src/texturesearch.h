// Texture names as the material system keys them. The file lookup itself (case-insensitive, either
// slash, as Source's filesystem on Windows) is the filesystem library's (FileSystem,
// ResolveCaseInsensitive); the case helpers are tier1's (strtools.h), which this header brings in
// for the material system's sources.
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

}  // namespace p9
