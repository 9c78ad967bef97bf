// Text helpers every library shares, once (Source: tier1/strtools.h): numbers from text and the
// case-insensitive comparisons Source's names (classnames, materials, files, shaders) are
// matched with. Case folding is ASCII, as V_stricmp and V_strlower fold it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace p9 {

// A whole token as a finite number (strtod syntax), or nullopt: map and material values such as
// "1e999", "nan" or "12abc" are refused.
[[nodiscard]] std::optional<double> ParseFiniteNumber(std::string_view text);

// V_stricmp(a, b) == 0.
bool EqualsIgnoreCase(std::string_view a, std::string_view b);
// Does `text` start / end with `affix`, ignoring case (V_strnicmp on the prefix / suffix)?
bool HasPrefixIgnoreCase(std::string_view text, std::string_view prefix);
bool HasSuffixIgnoreCase(std::string_view text, std::string_view suffix);
// V_strlower on a copy.
std::string ToLower(std::string_view text);
// V_FixSlashes(, '/') and V_strlower on a copy: how material and texture names are compared
// ("DEV\\Dev_Floor" and "dev/dev_floor" are one material).
std::string ToLowerForwardSlashes(std::string_view text);

}  // namespace p9
