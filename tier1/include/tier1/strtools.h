// Text to numbers, once for every reader of Source's text formats (Source: tier1/strtools.h).
#pragma once

#include <optional>
#include <string_view>

namespace p9 {

// A whole token as a finite number (strtod syntax), or nullopt: map and material values such as
// "1e999", "nan" or "12abc" are refused.
[[nodiscard]] std::optional<double> ParseFiniteNumber(std::string_view text);

}  // namespace p9
