// Little-endian reads and writes at byte offsets. Every read is bounds-checked by the caller
// through Has(); the accessors themselves assume the range was checked.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace p9::bsp {

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> data) : data_(data) {}
  bool Has(std::size_t offset, std::size_t size) const { return offset <= data_.size() && size <= data_.size() - offset; }
  std::size_t Size() const { return data_.size(); }
  std::uint8_t U8(std::size_t at) const { return static_cast<std::uint8_t>(data_[at]); }
  std::uint16_t U16(std::size_t at) const { return static_cast<std::uint16_t>(U8(at) | U8(at + 1) << 8); }
  std::uint32_t U32(std::size_t at) const {
    return static_cast<std::uint32_t>(U16(at)) | static_cast<std::uint32_t>(U16(at + 2)) << 16;
  }
  std::int16_t I16(std::size_t at) const { return std::bit_cast<std::int16_t>(U16(at)); }
  std::int32_t I32(std::size_t at) const { return std::bit_cast<std::int32_t>(U32(at)); }
  float F32(std::size_t at) const { return std::bit_cast<float>(U32(at)); }
  glm::vec3 Vec3(std::size_t at) const { return {F32(at), F32(at + 4), F32(at + 8)}; }
  glm::vec4 Vec4(std::size_t at) const { return {F32(at), F32(at + 4), F32(at + 8), F32(at + 12)}; }
  std::span<const std::byte> Bytes(std::size_t at, std::size_t size) const { return data_.subspan(at, size); }

 private:
  std::span<const std::byte> data_;
};

class ByteWriter {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(static_cast<std::byte>(v)); }
  void U16(std::uint16_t v) {
    U8(static_cast<std::uint8_t>(v & 0xFF));
    U8(static_cast<std::uint8_t>(v >> 8));
  }
  void U32(std::uint32_t v) {
    U16(static_cast<std::uint16_t>(v & 0xFFFF));
    U16(static_cast<std::uint16_t>(v >> 16));
  }
  void I16(std::int16_t v) { U16(std::bit_cast<std::uint16_t>(v)); }
  void I32(std::int32_t v) { U32(std::bit_cast<std::uint32_t>(v)); }
  void F32(float v) { U32(std::bit_cast<std::uint32_t>(v)); }
  void Vec3(const glm::vec3& v) { F32(v.x), F32(v.y), F32(v.z); }
  void Vec4(const glm::vec4& v) { F32(v.x), F32(v.y), F32(v.z), F32(v.w); }
  void Zeros(std::size_t count) { bytes_.insert(bytes_.end(), count, std::byte{0}); }
  void Append(std::span<const std::byte> data) { bytes_.insert(bytes_.end(), data.begin(), data.end()); }
  void PatchU32(std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) bytes_[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFF);
  }
  std::size_t Size() const { return bytes_.size(); }
  std::vector<std::byte>& Bytes() { return bytes_; }

 private:
  std::vector<std::byte> bytes_;
};

}  // namespace p9::bsp
