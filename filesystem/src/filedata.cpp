#include "filesystem/filedata.h"

#include <cctype>

namespace p9 {

std::string NormalizeFileKey(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = start;
    while (end < path.size() && path[end] != '/' && path[end] != '\\') ++end;
    const std::string_view component = path.substr(start, end - start);
    start = end + 1;
    if (component.empty() || component == ".") continue;
    if (!out.empty()) out += '/';
    for (const char c : component) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace p9
