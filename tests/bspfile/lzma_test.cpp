// Source's LZMA lump codec (bspfile/src/lzma_codec.h): an encoder failure is reported, never a
// truncated header.
#include <gtest/gtest.h>

#include <sys/mman.h>

#include "lzma_codec.h"

namespace p9::bsp {
namespace {

TEST(BspLzmaEncode, RoundTripsThroughTheDecoder) {
  std::vector<std::byte> data(5000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::byte>((i * 7) % 13);
  std::string error;
  const std::optional<std::vector<std::byte>> packed = EncodeValveLzma(data, error);
  ASSERT_TRUE(packed) << error;
  ASSERT_GE(packed->size(), kLzmaHeaderSize);
  EXPECT_TRUE(IsValveLzma(*packed));
  const std::optional<std::vector<std::byte>> back = DecodeValveLzma(*packed, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, data);
}

TEST(BspLzmaEncode, DataOverTheReadersLimitIsRefusedWithAReason) {
  // An untouched anonymous mapping: the size is refused before any page is read, so the test
  // costs no memory.
  const std::size_t size = std::size_t{kLzmaMaxActualSize} + 1;
  void* pages = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(pages, MAP_FAILED);
  std::string error;
  const std::optional<std::vector<std::byte>> packed = EncodeValveLzma(std::span(static_cast<const std::byte*>(pages), size), error);
  munmap(pages, size);
  EXPECT_FALSE(packed);
  EXPECT_EQ(error, "268435457 bytes are over the 268435456-byte limit of an LZMA lump");
}

}  // namespace
}  // namespace p9::bsp
