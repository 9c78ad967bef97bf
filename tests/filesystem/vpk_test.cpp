// VPK v1/v2 against ValvePak's test files (tests/filesystem/data, MIT): names, CRCs and lengths
// as ValvePak's own PackageTest.cs lists them, bytes checked by hand with xxd; broken copies
// made from them at run time must each give a message naming the file, the entry and the value.
#include <gtest/gtest.h>

#include "filesystem/vpk.h"
#include "fs_test_util.h"
#include "vpk_writer.h"

namespace p9 {
namespace {

using test::FsData;
using test::ReadText;
using test::ToText;
using test::WriteText;

std::unique_ptr<VpkArchive> MustOpen(const std::filesystem::path& path) {
  std::string error;
  auto vpk = VpkArchive::Open(path, error);
  EXPECT_NE(vpk, nullptr) << error;
  return vpk;
}

std::string OpenError(const std::filesystem::path& path) {
  std::string error;
  EXPECT_EQ(VpkArchive::Open(path, error), nullptr);
  return error;
}

// A copy of data/<name> in a scratch folder with bytes at `at` replaced (or cut to `size`).
std::filesystem::path BrokenCopy(const std::string& test, const std::string& name, std::size_t at, const std::string& bytes,
                                 std::size_t size = std::string::npos) {
  const auto dir = test::ScratchDir("filesystem_tests", test);
  std::string data = ReadText(FsData(name));
  data.replace(at, bytes.size(), bytes);
  if (size != std::string::npos) data.resize(size);
  WriteText(dir / name, data);
  return dir / name;
}

TEST(Vpk, Version2MultiArchiveNamesCrcsAndLengths) {
  auto vpk = MustOpen(FsData("steamdb_test_dir.vpk"));
  ASSERT_TRUE(vpk);
  EXPECT_EQ(vpk->Version(), 2u);
  ASSERT_EQ(vpk->Entries().size(), 3u);
  // PackageTest.cs: FindEntryRoot (CRC), TestVPKExtraction (TotalLength).
  const VpkEntry* kitten = vpk->Find("kitten.jpg");
  ASSERT_NE(kitten, nullptr);
  EXPECT_EQ(kitten->crc, 0x9C800116u);
  EXPECT_EQ(kitten->archive_index, 0);
  struct Expected { const char* path; std::size_t length; };
  for (const Expected e : {Expected{"kitten.jpg", 16361}, {"steammessages_base.proto", 2563}, {"steammessages_clientserver.proto", 39177}}) {
    const FileData data = vpk->Read(e.path);
    ASSERT_TRUE(data.Ok()) << data.error;
    EXPECT_EQ(data.bytes.size(), e.length) << e.path;
    EXPECT_EQ(data.origin, "vpk:" + FsData("steamdb_test_dir.vpk").string() + ":" + e.path);
  }
  // A JPEG: FF D8 FF E0 ... "JFIF" at 6, ends FF D9 (xxd of steamdb_test_000.vpk at 0 and 0x3fe7).
  const std::string jpeg = ToText(vpk->Read("kitten.jpg").bytes);
  EXPECT_EQ(jpeg.substr(0, 4), "\xFF\xD8\xFF\xE0");
  EXPECT_EQ(jpeg.substr(6, 4), "JFIF");
  EXPECT_EQ(jpeg.substr(jpeg.size() - 2), "\xFF\xD9");
}

TEST(Vpk, SingleFileVpkWithoutDirSuffixHoldsTheSameBytes) {
  auto single = MustOpen(FsData("steamdb_test_single.vpk"));
  auto split = MustOpen(FsData("steamdb_test_dir.vpk"));
  ASSERT_TRUE(single && split);
  for (const char* path : {"kitten.jpg", "steammessages_base.proto", "steammessages_clientserver.proto"}) {
    EXPECT_EQ(single->Find(path)->archive_index, kVpkEmbeddedArchive) << path;
    const FileData a = single->Read(path);
    ASSERT_TRUE(a.Ok()) << a.error;
    EXPECT_EQ(ToText(a.bytes), ToText(split->Read(path).bytes)) << path;
  }
  // Embedded data right after kitten.jpg (xxd at 0x9a + 16361).
  EXPECT_TRUE(ToText(single->Read("steammessages_base.proto").bytes).starts_with("import \"google/protobuf/descriptor.proto\";"));
}

TEST(Vpk, PreloadBytesComeFirst) {
  auto vpk = MustOpen(FsData("preload.vpk"));
  ASSERT_TRUE(vpk);
  const VpkEntry* entry = vpk->Find("lorem.txt");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->crc, 0xF2CAFA54u);  // PackageTest.cs: TestFileReadWithPreloadedBytes
  EXPECT_EQ(entry->preload.size(), 56u);
  EXPECT_EQ(entry->length, 588u);
  const FileData data = vpk->Read("lorem.txt");
  ASSERT_TRUE(data.Ok()) << data.error;
  const std::string text = ToText(data.bytes);
  EXPECT_EQ(text.size(), 644u);
  EXPECT_EQ(text.substr(0, 57), "Lorem ipsum dolor sit amet, consectetur adipiscing elit. ");
  EXPECT_TRUE(text.ends_with("In rhoncus turpis a nisl volutpat, nec cursus urna tincidunt.\n"));
}

TEST(Vpk, Version1SpacesNoExtensionAndCaseInsensitiveLookup) {
  auto vpk = MustOpen(FsData("broken_dir.vpk"));
  ASSERT_TRUE(vpk);
  EXPECT_EQ(vpk->Version(), 1u);
  // PackageTest.cs: FindEntrySpacesAndExtensionless.
  struct Expected { const char* path; std::uint32_t crc; };
  for (const Expected e : {Expected{"test", 0x0BA144CC}, {"folder with space/test", 0xBF108706},
                           {"folder with space/space_extension. txt", 0x09321FC0}, {"folder with space/file name with space.txt", 0x76D91432},
                           {"uppercasefolder/bad_file_forfun.txt", 0x15C1490F}, {"UpperCaseFolder/UpperCaseFile.txt", 0x32CFF012}}) {
    const VpkEntry* entry = vpk->Find(e.path);
    ASSERT_NE(entry, nullptr) << e.path;
    EXPECT_EQ(entry->crc, e.crc) << e.path;
    EXPECT_TRUE(vpk->Read(e.path).Ok()) << vpk->Read(e.path).error;
  }
  // broken_000.vpk's first 39 bytes and last 2 (xxd).
  EXPECT_EQ(ToText(vpk->Read("test").bytes), "This was a root file with no extension.");
  EXPECT_EQ(ToText(vpk->Read("UPPERCASEFOLDER\\BAD_FILE_FORFUN.TXT").bytes), ":D");
  EXPECT_EQ(vpk->Find("\\folder with space//test"), vpk->Find("folder with space/test"));
  EXPECT_EQ(vpk->Find("folder with space/none"), nullptr);
  EXPECT_EQ(vpk->Read("none").status, ReadStatus::kNotFound);
}

TEST(VpkErrors, BadSignature) {
  const std::string error = OpenError(BrokenCopy("bad_signature", "broken_dir.vpk", 0, "\x35"));
  EXPECT_NE(error.find("broken_dir.vpk: bad signature 0x55aa1235"), std::string::npos) << error;
}

TEST(VpkErrors, UnknownVersion) {
  const std::string error = OpenError(BrokenCopy("bad_version", "broken_dir.vpk", 4, "\x03"));
  EXPECT_NE(error.find("broken_dir.vpk: unknown version 3"), std::string::npos) << error;
}

TEST(VpkErrors, TruncatedHeaderAndTree) {
  std::string error = OpenError(BrokenCopy("short_header", "broken_dir.vpk", 0, "", 7));
  EXPECT_NE(error.find("broken_dir.vpk: truncated header: 7 bytes"), std::string::npos) << error;
  error = OpenError(BrokenCopy("short_file", "broken_dir.vpk", 0, "", 100));
  EXPECT_NE(error.find("broken_dir.vpk: tree size 294 runs past the end of the file (88 bytes after the 12-byte header)"), std::string::npos) << error;
  // Tree size 50: the first entry's 18 bytes start at 51 and the tree ends at 62.
  error = OpenError(BrokenCopy("short_tree", "broken_dir.vpk", 8, std::string("\x32\x00", 2)));
  EXPECT_NE(error.find("truncated tree: entry 'folder with space/space_extension. txt' needs 18 bytes at offset 51, the tree ends at offset 62"),
            std::string::npos) << error;
  // Tree size 20: the path "folder with space" has no NUL before 32.
  error = OpenError(BrokenCopy("unterminated", "broken_dir.vpk", 8, std::string("\x14\x00", 2)));
  EXPECT_NE(error.find("truncated tree: the path at offset 17 has no terminating NUL before the tree ends at offset 32"), std::string::npos) << error;
}

TEST(VpkErrors, MissingTerminator) {
  const std::string error = OpenError(FsData("invalid_terminator.vpk"));
  EXPECT_NE(error.find("invalid_terminator.vpk: entry 'test': terminator 0x2211 at offset 301, expected 0xffff"), std::string::npos) << error;
}

TEST(VpkErrors, MissingArchiveFile) {
  const auto dir = test::ScratchDir("filesystem_tests", "missing_archive");
  std::filesystem::copy_file(FsData("broken_dir.vpk"), dir / "broken_dir.vpk");
  auto vpk = MustOpen(dir / "broken_dir.vpk");
  ASSERT_TRUE(vpk);
  const FileData data = vpk->Read("test");
  EXPECT_EQ(data.status, ReadStatus::kError);
  EXPECT_NE(data.error.find("broken_dir.vpk: entry 'test': archive 0 (" + (dir / "broken_000.vpk").string() + ") does not exist"), std::string::npos)
      << data.error;
}

TEST(VpkErrors, EntryPastTheEndOfItsArchive) {
  const auto archive = BrokenCopy("short_archive", "broken_000.vpk", 0, "", 100);
  std::filesystem::copy_file(FsData("broken_dir.vpk"), archive.parent_path() / "broken_dir.vpk");
  auto vpk = MustOpen(archive.parent_path() / "broken_dir.vpk");
  ASSERT_TRUE(vpk);
  EXPECT_TRUE(vpk->Read("test").Ok());  // bytes 0..39 are still there
  const FileData data = vpk->Read("folder with space/space_extension. txt");
  EXPECT_EQ(data.status, ReadStatus::kError);
  EXPECT_NE(data.error.find("entry 'folder with space/space_extension. txt': " + archive.string() +
                            ": range 123+30 runs past the end of the file (100 bytes)"), std::string::npos) << data.error;
  // Embedded data: the single-file VPK cut short inside kitten.jpg.
  const auto single = BrokenCopy("short_single", "steamdb_test_single.vpk", 0, "", 2000);
  auto cut = MustOpen(single);
  ASSERT_TRUE(cut);
  const FileData kitten = cut->Read("kitten.jpg");
  EXPECT_EQ(kitten.status, ReadStatus::kError);
  EXPECT_NE(kitten.error.find("entry 'kitten.jpg': embedded data at offset"), std::string::npos) << kitten.error;
  EXPECT_NE(kitten.error.find("runs past the end of the file (2000 bytes)"), std::string::npos) << kitten.error;
}

TEST(VpkErrors, CrcMismatch) {
  const auto archive = BrokenCopy("bad_crc", "broken_000.vpk", 0, "t");  // "This..." -> "this..."
  std::filesystem::copy_file(FsData("broken_dir.vpk"), archive.parent_path() / "broken_dir.vpk");
  auto vpk = MustOpen(archive.parent_path() / "broken_dir.vpk");
  ASSERT_TRUE(vpk);
  const FileData data = vpk->Read("test");
  EXPECT_EQ(data.status, ReadStatus::kError);
  EXPECT_TRUE(data.bytes.empty());
  EXPECT_NE(data.error.find("broken_dir.vpk: entry 'test': CRC32 0x"), std::string::npos) << data.error;
  EXPECT_NE(data.error.find("of the 39 bytes read, the tree says 0x0ba144cc"), std::string::npos) << data.error;
  EXPECT_TRUE(vpk->Read("UpperCaseFolder/UpperCaseFile.txt").Ok());
}

TEST(VpkErrors, ParseNeverReadsPastTheBytes) {
  // Every prefix of a valid file: an error or a VPK, never a crash (ASan build checks the reads).
  const std::string whole = ReadText(FsData("preload.vpk"));
  for (std::size_t size = 0; size < whole.size(); ++size) {
    std::string error;
    auto vpk = VpkArchive::Parse(test::ToBytes(whole.substr(0, size)), "cut.vpk", error);
    if (!vpk) {
      EXPECT_TRUE(error.starts_with("cut.vpk: ")) << error;
      continue;
    }
    const FileData data = vpk->Read("lorem.txt");
    EXPECT_EQ(data.Ok(), size >= 28 + 89 + 588) << size << ": " << data.error;
  }
}

TEST(Vpk, WrittenV1AndV2RoundTrip) {
  const auto dir = test::ScratchDir("filesystem_tests", "written");
  const std::vector<test::VpkFileSpec> files = {{"materials/dev/a.vmt", "LightmappedGeneric {}", 0, 4},
                                                {"materials/dev/b.vtf", std::string(300, 'x'), -1, 0},
                                                {"readme", "no extension", 1, 0}};
  for (int version : {1, 2}) {
    const auto path = dir / ("v" + std::to_string(version) + "_dir.vpk");
    test::WriteVpk(path, version, files);
    auto vpk = MustOpen(path);
    ASSERT_TRUE(vpk);
    EXPECT_EQ(vpk->Version(), static_cast<std::uint32_t>(version));
    for (const auto& f : files) {
      const FileData data = vpk->Read(f.path);
      ASSERT_TRUE(data.Ok()) << data.error;
      EXPECT_EQ(ToText(data.bytes), f.bytes);
    }
  }
}

}  // namespace
}  // namespace p9
