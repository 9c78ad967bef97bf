#include "lzma_codec.h"

#include <lzma.h>

#include <algorithm>
#include <array>

#include "bytes.h"

namespace p9::bsp {
namespace {

// Frees the liblzma stream on every path.
struct StreamGuard {
  lzma_stream stream = LZMA_STREAM_INIT;
  ~StreamGuard() { lzma_end(&stream); }
};

std::string LzmaErrorText(lzma_ret ret) {
  switch (ret) {
    case LZMA_MEM_ERROR: return "out of memory";
    case LZMA_MEMLIMIT_ERROR: return "the dictionary needs more memory than the 64 MiB limit";
    case LZMA_FORMAT_ERROR: return "not an LZMA stream";
    case LZMA_OPTIONS_ERROR: return "invalid LZMA properties";
    case LZMA_DATA_ERROR: return "corrupt LZMA data";
    case LZMA_BUF_ERROR: return "the LZMA data ends early";
    default: return "liblzma error " + std::to_string(static_cast<int>(ret));
  }
}

// The .lzma alone header: properties (lc/lp/pb byte, dictionary size) and the uncompressed size.
// A dictionary larger than the output is never used, so it is clamped to the output size: the
// decode is the same and a hostile 4 GiB dictionary costs nothing.
std::array<std::uint8_t, 13> AloneHeader(const ByteReader& in, std::uint32_t actual_size) {
  std::array<std::uint8_t, 13> header{};
  header[0] = in.U8(12);
  const std::uint32_t dictionary = std::min(in.U32(13), std::max<std::uint32_t>(actual_size, 4096));
  for (std::size_t i = 0; i < 4; ++i) header[1 + i] = static_cast<std::uint8_t>((dictionary >> (8 * i)) & 0xFF);
  for (std::size_t i = 0; i < 8; ++i) header[5 + i] = static_cast<std::uint8_t>((std::uint64_t{actual_size} >> (8 * i)) & 0xFF);
  return header;
}

// Feeds `input` and collects at most `limit + 1` bytes of output (one more than allowed shows
// a stream that is too long without decoding all of it).
lzma_ret Run(lzma_stream& stream, std::span<const std::uint8_t> input, std::vector<std::uint8_t>& out, std::size_t limit, bool finish) {
  stream.next_in = input.data();
  stream.avail_in = input.size();
  std::array<std::uint8_t, 16384> chunk{};
  for (;;) {
    stream.next_out = chunk.data();
    stream.avail_out = chunk.size();
    const lzma_ret ret = lzma_code(&stream, finish ? LZMA_FINISH : LZMA_RUN);
    const std::size_t produced = chunk.size() - stream.avail_out;
    out.insert(out.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(produced));
    if (ret != LZMA_OK) return ret;
    if (out.size() > limit) return LZMA_DATA_ERROR;
    if (stream.avail_in == 0 && produced == 0 && !finish) return LZMA_OK;
    if (stream.avail_in == 0 && produced == 0 && finish) return LZMA_BUF_ERROR;
  }
}

}  // namespace

bool IsValveLzma(std::span<const std::byte> data) {
  const ByteReader in(data);
  return in.Has(0, 4) && in.U32(0) == kLzmaId;
}

std::optional<std::vector<std::byte>> DecodeValveLzma(std::span<const std::byte> data, std::string& error) {
  const ByteReader in(data);
  if (!in.Has(0, kLzmaHeaderSize)) {
    error = "the LZMA header needs 17 bytes, the lump has " + std::to_string(data.size());
    return std::nullopt;
  }
  const std::uint32_t actual_size = in.U32(4), lzma_size = in.U32(8);
  if (!in.Has(kLzmaHeaderSize, lzma_size)) {
    error = "lzmaSize " + std::to_string(lzma_size) + " runs past the lump (" + std::to_string(data.size() - kLzmaHeaderSize) +
            " bytes after the header)";
    return std::nullopt;
  }
  if (actual_size > kLzmaMaxActualSize) {
    error = "actualSize " + std::to_string(actual_size) + " is over the " + std::to_string(kLzmaMaxActualSize) + "-byte limit";
    return std::nullopt;
  }
  StreamGuard guard;
  lzma_ret ret = lzma_alone_decoder(&guard.stream, 64u << 20);
  std::vector<std::uint8_t> out;
  if (ret == LZMA_OK) {
    const std::array<std::uint8_t, 13> header = AloneHeader(in, actual_size);
    ret = Run(guard.stream, header, out, actual_size, false);
  }
  if (ret == LZMA_OK) {
    const auto* body = reinterpret_cast<const std::uint8_t*>(data.data()) + kLzmaHeaderSize;
    ret = Run(guard.stream, std::span(body, lzma_size), out, actual_size, true);
  }
  if (ret != LZMA_STREAM_END) {
    error = LzmaErrorText(ret) + " (decoded " + std::to_string(out.size()) + " of actualSize " + std::to_string(actual_size) + " bytes)";
    return std::nullopt;
  }
  if (out.size() != actual_size) {
    error = "the stream decodes to " + std::to_string(out.size()) + " bytes, the header's actualSize is " + std::to_string(actual_size);
    return std::nullopt;
  }
  std::vector<std::byte> result(out.size());
  std::copy(out.begin(), out.end(), reinterpret_cast<std::uint8_t*>(result.data()));
  return result;
}

std::optional<std::vector<std::byte>> EncodeValveLzma(std::span<const std::byte> data, std::string& error) {
  // DecodeValveLzma refuses a larger actualSize, so such a lump would not read back.
  if (data.size() > kLzmaMaxActualSize) {
    error = std::to_string(data.size()) + " bytes are over the " + std::to_string(kLzmaMaxActualSize) + "-byte limit of an LZMA lump";
    return std::nullopt;
  }
  lzma_options_lzma options;
  (void)lzma_lzma_preset(&options, 6);  // preset 6 always exists; a false return is impossible
  StreamGuard guard;
  std::vector<std::uint8_t> alone;
  lzma_ret ret = lzma_alone_encoder(&guard.stream, &options);
  if (ret == LZMA_OK) {
    const auto* input = reinterpret_cast<const std::uint8_t*>(data.data());
    ret = Run(guard.stream, std::span(input, data.size()), alone, SIZE_MAX - 1, true);
  }
  if (ret != LZMA_STREAM_END || alone.size() < 13) {
    error = "the LZMA encoder failed: " + LzmaErrorText(ret);
    return std::nullopt;
  }
  ByteWriter out;
  out.U32(kLzmaId);
  out.U32(static_cast<std::uint32_t>(data.size()));
  out.U32(static_cast<std::uint32_t>(alone.size() - 13));
  for (std::size_t i = 0; i < 5; ++i) out.U8(alone[i]);
  for (std::size_t i = 13; i < alone.size(); ++i) out.U8(alone[i]);
  return std::move(out.Bytes());
}

}  // namespace p9::bsp
