// Message building without <format> (GCC 12's libstdc++ has none): Cat("row ", 3, ": ", 0.5).
#pragma once

#include <charconv>
#include <concepts>
#include <string>
#include <string_view>

namespace p9::texturepack_detail {

inline void Append(std::string& out, std::string_view text) { out += text; }
inline void Append(std::string& out, const char* text) { out += text; }
inline void Append(std::string& out, const std::string& text) { out += text; }
// Integers and floating point in the shortest form that reads back the same value.
template <class T>
  requires(std::integral<T> || std::floating_point<T>)
void Append(std::string& out, T value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

template <class... Parts>
std::string Cat(const Parts&... parts) {
  std::string out;
  (Append(out, parts), ...);
  return out;
}

}  // namespace p9::texturepack_detail
