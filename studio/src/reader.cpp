#include "reader.h"

#include <cstring>

namespace p9::studio {

bool Reader::CheckArray(const std::string& what, std::int64_t offset, std::int64_t count, std::size_t size) const {
  if (count < 0) {
    Error(what + ": count " + std::to_string(count) + " is negative");
    return false;
  }
  const std::int64_t bytes = count * static_cast<std::int64_t>(size);  // count < 2^31, size small: no overflow
  if (Has(offset, bytes)) return true;
  Error(what + ": " + std::to_string(count) + " records of " + std::to_string(size) + " bytes at offset " +
        std::to_string(offset) + " run past the end of the file (" + std::to_string(data_.size()) + " bytes)");
  return false;
}

std::optional<std::string> Reader::String(const std::string& what, std::int64_t offset) const {
  if (!Has(offset, 1)) {
    Error(what + ": name offset " + std::to_string(offset) + " is outside the file (" + std::to_string(data_.size()) + " bytes)");
    return std::nullopt;
  }
  const auto* begin = reinterpret_cast<const char*>(data_.data()) + offset;
  const std::size_t room = data_.size() - static_cast<std::size_t>(offset);
  const void* end = std::memchr(begin, 0, room);
  if (end == nullptr) {
    Error(what + ": the name at offset " + std::to_string(offset) + " has no terminating NUL before the end of the file");
    return std::nullopt;
  }
  return std::string(begin, static_cast<const char*>(end));
}

std::string Reader::FixedString(std::size_t at, std::size_t size) const {
  const auto* begin = reinterpret_cast<const char*>(data_.data()) + at;
  const void* end = std::memchr(begin, 0, size);
  return std::string(begin, end != nullptr ? static_cast<const char*>(end) : begin + size);
}

std::string OutOfRange(const std::string& what, std::int64_t value, std::int64_t count, const std::string& of) {
  return what + " " + std::to_string(value) + " is out of range (" + std::to_string(count) + " " + of + ")";
}

std::string Indexed(const std::string& name, std::initializer_list<std::size_t> indices) {
  std::string out = name;
  for (const std::size_t i : indices) out += "[" + std::to_string(i) + "]";
  return out;
}

}  // namespace p9::studio
