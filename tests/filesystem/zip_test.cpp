// Zip through libzip: a round trip of BuildZip (stored and deflated), a zip made once by Info-ZIP's
// `zip` 3.0 (data/infozip.zip, committed: neither zip nor python3 is on a fresh Debian), lookups
// and located errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "filesystem/zip.h"
#include "fs_test_util.h"

namespace p9 {
namespace {

using test::ToBytes;
using test::ToText;

std::string InfoZipReadme() {
  std::string text;
  for (int i = 1; i <= 40; ++i) text += "line " + std::to_string(i) + " of a text that deflates well\n";
  return text;
}

std::unique_ptr<ZipArchive> MustOpen(const std::vector<std::byte>& bytes, const std::string& name) {
  std::string error;
  auto zip = ZipArchive::Open(bytes, name, error);
  EXPECT_NE(zip, nullptr) << error;
  return zip;
}

bool Contains(const std::vector<std::byte>& haystack, const std::string& needle) {
  const std::string text = ToText(haystack);
  return text.find(needle) != std::string::npos;
}

TEST(Zip, RoundTripStoredAndDeflated) {
  const std::string vmt = "\"LightmappedGeneric\" { \"$basetexture\" \"dev/x\" }";
  const std::string big = InfoZipReadme();
  const std::vector<std::byte> vmt_bytes = ToBytes(vmt), big_bytes = ToBytes(big);
  const std::vector<ZipInput> files = {{"materials/dev/x.vmt", vmt_bytes}, {"readme.txt", big_bytes}};
  for (const ZipCompression compression : {ZipCompression::kStore, ZipCompression::kDeflate}) {
    std::vector<std::byte> zip;
    ASSERT_EQ(BuildZip(files, compression, zip), "");
    ASSERT_GE(zip.size(), 4u);
    EXPECT_EQ(ToText(zip).substr(0, 4), "PK\x03\x04");  // a local file header first, as every zip
    // Stored bytes are in the archive as they are; deflated text is not (facts about the bytes, not the reader).
    EXPECT_EQ(Contains(zip, big), compression == ZipCompression::kStore);
    auto archive = MustOpen(zip, "test.zip");
    ASSERT_TRUE(archive);
    EXPECT_EQ(archive->Names(), (std::vector<std::string>{"materials/dev/x.vmt", "readme.txt"}));
    const FileData read = archive->Read("materials/dev/x.vmt");
    ASSERT_TRUE(read.Ok()) << read.error;
    EXPECT_EQ(read.Text(), vmt);
    EXPECT_EQ(read.origin, "pak:test.zip:materials/dev/x.vmt");
    EXPECT_EQ(archive->Read("readme.txt").Text(), big);
  }
}

TEST(Zip, EmptyArchiveRoundTrips) {
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip({}, ZipCompression::kStore, zip), "");
  auto archive = MustOpen(zip, "empty.zip");
  ASSERT_TRUE(archive);
  EXPECT_TRUE(archive->Names().empty());
}

TEST(Zip, InfoZipArchive) {
  auto archive = MustOpen(ToBytes(test::ReadText(test::FsData("infozip.zip"))), "infozip.zip");
  ASSERT_TRUE(archive);
  EXPECT_EQ(archive->Names(), (std::vector<std::string>{"readme.txt", "Materials/Test/Mixed.VMT"}));
  EXPECT_EQ(archive->Read("readme.txt").Text(), InfoZipReadme());  // deflated by zip (unzip -lv: Defl:N)
  const FileData vmt = archive->Read("materials\\test\\mixed.vmt");
  ASSERT_TRUE(vmt.Ok()) << vmt.error;
  EXPECT_EQ(vmt.Text(), "\"UnlitGeneric\"\n{\n\t\"$basetexture\" \"test/infozip\"\n}\n");
  EXPECT_EQ(vmt.origin, "pak:infozip.zip:Materials/Test/Mixed.VMT");
  EXPECT_EQ(archive->Read("materials/test/none.vmt").status, ReadStatus::kNotFound);
}

TEST(ZipErrors, NotAZipNamesTheArchive) {
  std::string error;
  EXPECT_EQ(ZipArchive::Open(ToBytes("not a zip at all, just text"), "maps/x.bsp pakfile", error), nullptr);
  EXPECT_NE(error.find("maps/x.bsp pakfile: not a zip archive (27 bytes; libzip: "), std::string::npos) << error;
}

TEST(ZipErrors, CorruptEntryNamesArchiveAndEntry) {
  const std::string text = InfoZipReadme();
  const std::vector<std::byte> bytes = ToBytes(text);
  const std::vector<ZipInput> files = {{"maps/readme.txt", bytes}};
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip(files, ZipCompression::kStore, zip), "");
  std::string data = ToText(zip);
  data[data.find("line 7")] = 'L';  // stored: the entry's bytes no longer match its CRC
  auto archive = MustOpen(ToBytes(data), "pak.zip");
  ASSERT_TRUE(archive);
  const FileData read = archive->Read("maps/readme.txt");
  EXPECT_EQ(read.status, ReadStatus::kError);
  EXPECT_NE(read.error.find("pak.zip: entry 'maps/readme.txt': CRC error"), std::string::npos) << read.error;
}

TEST(ZipErrors, ClaimedSizeBeyondTheDataIsRefusedBeforeAllocating) {
  const std::vector<std::byte> bytes = ToBytes("tiny");
  const std::vector<ZipInput> files = {{"a.txt", bytes}};
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip(files, ZipCompression::kStore, zip), "");
  // The central directory's uncompressed size of a.txt (offset 24 of its "PK\1\2" record) set to 1 GiB.
  std::string data = ToText(zip);
  const std::size_t central = data.find("PK\x01\x02");
  ASSERT_NE(central, std::string::npos);
  data.replace(central + 24, 4, std::string("\x00\x00\x00\x40", 4));
  auto archive = MustOpen(ToBytes(data), "big.zip");
  ASSERT_TRUE(archive);
  const FileData read = archive->Read("a.txt");
  EXPECT_EQ(read.status, ReadStatus::kError);
  EXPECT_NE(read.error.find("big.zip: entry 'a.txt': claims 1073741824 bytes from 4 compressed (stored: the two must be equal)"), std::string::npos)
      << read.error;
}

}  // namespace
}  // namespace p9
