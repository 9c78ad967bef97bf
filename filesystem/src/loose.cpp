// Loose files looked up as on Windows: each component exact first, then case-insensitively
// (moved here from materialsystem's texture search).
#include <filesystem>
#include <system_error>

#include "filesystem/filesystem.h"

namespace p9 {
namespace {

std::optional<std::filesystem::path> FindEntry(const std::filesystem::path& directory, const std::string& component) {
  std::error_code error;
  if (std::filesystem::exists(directory / component, error)) return directory / component;
  const std::string wanted = NormalizeFileKey(component);
  for (const auto& entry : std::filesystem::directory_iterator(directory, error))
    if (NormalizeFileKey(entry.path().filename().string()) == wanted) return entry.path();
  return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> ResolveCaseInsensitive(const std::filesystem::path& root, std::string_view relative) {
  std::filesystem::path current = root;
  std::size_t start = 0;
  while (start <= relative.size()) {
    std::size_t end = start;
    while (end < relative.size() && relative[end] != '/' && relative[end] != '\\') ++end;
    const std::string component(relative.substr(start, end - start));
    start = end + 1;
    if (component.empty() || component == ".") continue;
    if (component == "..") return std::nullopt;  // names stay inside the search path
    auto next = FindEntry(current, component);
    if (!next) return std::nullopt;
    current = *next;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(current, error)) return std::nullopt;
  return current;
}

}  // namespace p9
