#include "texturesearch.h"

#include <algorithm>
#include <cctype>

namespace p9 {

std::string NormalizeTextureName(std::string_view name) {
  std::string out(name);
  std::replace(out.begin(), out.end(), '\\', '/');
  while (!out.empty() && out.front() == '/') out.erase(0, 1);
  if (ToLower(out).rfind("materials/", 0) == 0) out.erase(0, 10);
  if (out.size() > 4 && ToLower(out.substr(out.size() - 4)) == ".vtf") out.resize(out.size() - 4);
  return out;
}

}  // namespace p9
