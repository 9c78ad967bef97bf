#include "tier1/strtools.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace p9 {

std::optional<double> ParseFiniteNumber(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace p9
