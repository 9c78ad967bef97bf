// Source's LZMA lump format (public/tier1/lzmaDecoder.h): a packed 17-byte lzma_header_t
// {uint32 id = "LZMA", uint32 actualSize, uint32 lzmaSize, uint8 properties[5]} and then lzmaSize
// bytes of raw LZMA1 data. It is the .lzma "alone" format with the 8-byte size moved into the
// header, so decoding rebuilds the 13-byte alone header and uses liblzma's alone decoder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace p9::bsp {

inline constexpr std::size_t kLzmaHeaderSize = 17;
inline constexpr std::uint32_t kLzmaId = 0x414D5A4Cu;  // "LZMA" little-endian
// Larger claims are refused before decoding: no real lump is near it, and a hostile header
// must not make the reader allocate gigabytes.
inline constexpr std::uint32_t kLzmaMaxActualSize = 256u << 20;

bool IsValveLzma(std::span<const std::byte> data);

// Decodes a whole lzma_header_t + stream. On failure returns nullopt and says why in `error`
// (the header is short, lzmaSize runs past the data, the stream is corrupt, or the stream does
// not decode to exactly actualSize bytes).
[[nodiscard]] std::optional<std::vector<std::byte>> DecodeValveLzma(std::span<const std::byte> data, std::string& error);

// Encodes as lzma_header_t + stream (preset 6, with the end-of-payload marker, which Source's
// LzmaDecode accepts). nullopt, with the reason in `error`, when liblzma fails or the data is over
// kLzmaMaxActualSize (the size is checked before a byte of `data` is read); the writer then stores
// the lump uncompressed, which every reader accepts.
[[nodiscard]] std::optional<std::vector<std::byte>> EncodeValveLzma(std::span<const std::byte> data, std::string& error);

}  // namespace p9::bsp
