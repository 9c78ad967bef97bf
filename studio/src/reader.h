// Little-endian reads for the three studio files, every one range-checked against the file, and
// the message form shared by the readers: "file: structure [index]: what" (docs/studio.md).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "tier1/diagnostic.h"

namespace p9::studio {

class Reader {
 public:
  Reader(std::span<const std::byte> data, const std::string& file, Diagnostics& d) : data_(data), file_(file), d_(d) {}

  std::size_t Size() const { return data_.size(); }
  bool Has(std::int64_t offset, std::int64_t size) const {
    return offset >= 0 && size >= 0 && static_cast<std::uint64_t>(offset) <= data_.size() &&
           static_cast<std::uint64_t>(size) <= data_.size() - static_cast<std::uint64_t>(offset);
  }
  // An error unless `count` records of `size` bytes fit at `offset`: "WHAT: COUNT records of SIZE
  // bytes at offset OFFSET run past the end of the file (N bytes)".
  [[nodiscard]] bool CheckArray(const std::string& what, std::int64_t offset, std::int64_t count, std::size_t size) const;
  // A NUL-terminated string at `offset`; an error naming `what` when it is outside the file or
  // has no terminator.
  [[nodiscard]] std::optional<std::string> String(const std::string& what, std::int64_t offset) const;
  // A fixed char[N] field (name[64]): up to the first NUL.
  std::string FixedString(std::size_t at, std::size_t size) const;

  std::uint8_t U8(std::size_t at) const { return static_cast<std::uint8_t>(data_[at]); }
  std::uint16_t U16(std::size_t at) const { return static_cast<std::uint16_t>(U8(at) | U8(at + 1) << 8); }
  std::uint32_t U32(std::size_t at) const {
    return static_cast<std::uint32_t>(U16(at)) | static_cast<std::uint32_t>(U16(at + 2)) << 16;
  }
  std::int16_t I16(std::size_t at) const { return std::bit_cast<std::int16_t>(U16(at)); }
  std::int32_t I32(std::size_t at) const { return std::bit_cast<std::int32_t>(U32(at)); }
  float F32(std::size_t at) const { return std::bit_cast<float>(U32(at)); }
  glm::vec2 Vec2(std::size_t at) const { return {F32(at), F32(at + 4)}; }
  glm::vec3 Vec3(std::size_t at) const { return {F32(at), F32(at + 4), F32(at + 8)}; }
  glm::vec4 Vec4(std::size_t at) const { return {F32(at), F32(at + 4), F32(at + 8), F32(at + 12)}; }

  void Error(const std::string& message) const { d_.Error({file_, 0, 0}, message); }
  void Warning(const std::string& message) const { d_.Warning({file_, 0, 0}, message); }
  const std::string& File() const { return file_; }

 private:
  std::span<const std::byte> data_;
  const std::string& file_;
  Diagnostics& d_;
};

// "WHAT VALUE is out of range (COUNT OF)", the form of every index error.
std::string OutOfRange(const std::string& what, std::int64_t value, std::int64_t count, const std::string& of);
// "NAME[i]" and "NAME[i][j]..." for messages.
std::string Indexed(const std::string& name, std::initializer_list<std::size_t> indices);

}  // namespace p9::studio
