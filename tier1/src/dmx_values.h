// Text form of DMX attribute values (everything except element references).
#pragma once

#include <string>
#include <string_view>

#include "tier1/keyvalues2.h"

namespace p9 {

// Parses one value of `type` from the text between its quotes. On failure returns false and
// sets `expected` to what the text should have looked like.
[[nodiscard]] bool ParseDmValue(DmAttributeType type, std::string_view text, DmValue& out, std::string& expected);

// The text the writer puts between the quotes. Floats use the shortest form that reads back
// to the same float, so a write/read cycle is exact.
std::string FormatDmValue(DmAttributeType type, const DmValue& value);

}  // namespace p9
