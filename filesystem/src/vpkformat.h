// Little-endian reads over a byte range that never pass its end (the VPK tree's bounds).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace p9 {

class ByteCursor {
 public:
  ByteCursor(const std::vector<std::byte>& bytes, std::size_t begin, std::size_t end)
      : bytes_(bytes), at_(begin), end_(end < bytes.size() ? end : bytes.size()) {}

  std::size_t Offset() const { return at_; }
  std::size_t End() const { return end_; }

  bool U16(std::uint16_t& value) {
    if (end_ - at_ < 2) return false;
    value = static_cast<std::uint16_t>(Byte(0) | Byte(1) << 8);
    at_ += 2;
    return true;
  }
  bool U32(std::uint32_t& value) {
    if (end_ - at_ < 4) return false;
    value = Byte(0) | Byte(1) << 8 | Byte(2) << 16 | Byte(3) << 24;
    at_ += 4;
    return true;
  }
  // A NUL-terminated string; false (nothing consumed) when the range ends before the NUL.
  bool ReadString(std::string& value) {
    for (std::size_t i = at_; i < end_; ++i)
      if (bytes_[i] == std::byte{0}) {
        value.assign(reinterpret_cast<const char*>(bytes_.data()) + at_, i - at_);
        at_ = i + 1;
        return true;
      }
    return false;
  }
  bool Bytes(std::size_t count, std::vector<std::byte>& out) {
    if (end_ - at_ < count) return false;
    out.assign(bytes_.begin() + static_cast<std::ptrdiff_t>(at_), bytes_.begin() + static_cast<std::ptrdiff_t>(at_ + count));
    at_ += count;
    return true;
  }

 private:
  std::uint32_t Byte(std::size_t i) const { return std::to_integer<std::uint32_t>(bytes_[at_ + i]); }
  const std::vector<std::byte>& bytes_;
  std::size_t at_;
  std::size_t end_;
};

// Reads `length` bytes at `offset` of `path` into `out`; the error names the file, its size and
// the range (a VPK entry past the end of its archive).
[[nodiscard]] std::string ReadFileRange(const std::string& path, std::uint64_t offset, std::uint64_t length, std::vector<std::byte>& out);

}  // namespace p9
