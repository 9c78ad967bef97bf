// Number formatting shared by the tradeoff report writers.
#pragma once

#include <cstdio>
#include <string>

namespace p9 {

inline std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace p9
