// Every error class of ParseBsp, each with the message it must give (file, lump number and
// name, element, value), and what is kept.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "scratch_dir.h"

#include "bsp_builders.h"
#include "parse_result.h"

namespace p9 {
namespace {

using Result = test::ParseResult;

Result Parse(const std::vector<std::byte>& bytes) { return test::ParseBytes(bytes); }

Result ParseMap(const BspFile& file, const BspWriteOptions& options = {}) { return Parse(WriteBsp(file, options)); }

TEST(BspErrors, UnusableFilesGiveNullopt) {
  std::vector<std::byte> bytes = WriteBsp(test::BoxRoom());
  Result truncated = Parse(std::vector<std::byte>(bytes.begin(), bytes.begin() + 100));
  EXPECT_FALSE(truncated.file);
  EXPECT_MESSAGE(truncated, "^bad\\.bsp: error: truncated header: 100 bytes, the header is 1036");
  std::vector<std::byte> other = bytes;
  other[0] = std::byte{'X'};
  EXPECT_FALSE(Parse(other).file);
  EXPECT_MESSAGE(Parse(other), "^bad\\.bsp: error: not a Source BSP");
  EXPECT_FALSE(Parse({}).file);
  test::PutU32(bytes, 4, 18);
  const Result version = Parse(bytes);
  EXPECT_FALSE(version.file);
  EXPECT_MESSAGE(version, "^bad\\.bsp: error: unsupported BSP version 18 \\(19, 20 and 21 are read\\)");
}

TEST(BspErrors, LumpPastTheEndIsDropped) {
  std::vector<std::byte> bytes = WriteBsp(test::BoxRoom());
  test::PutU32(bytes, test::LumpField(kLumpPlanes, 1), 0x7FFFFF00);
  const Result r = Parse(bytes);
  ASSERT_TRUE(r.file);
  EXPECT_TRUE(r.file->planes.empty());
  EXPECT_MESSAGE(r, "bad\\.bsp: error: lump 1 \\(planes\\): offset \\d+ length 2147483392 runs past the end of the file \\(\\d+ bytes\\); the lump is dropped");
  // Every face then names a missing plane.
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 0: planenum 0 is out of range \\(0 planes\\)");
  test::PutU32(bytes, test::LumpField(kLumpPlanes, 0), 8);
  test::PutU32(bytes, test::LumpField(kLumpPlanes, 1), 20);
  EXPECT_MESSAGE(Parse(bytes), "lump 1 \\(planes\\): offset 8 length 20 starts inside the header");
}

TEST(BspErrors, OverlappingLumpsAreAWarningAndBothRead) {
  std::vector<std::byte> bytes = WriteBsp(test::BoxRoom());
  // Point the vertex lump at the plane lump's bytes (both are multiples of 4 bytes: 240 of them).
  test::PutU32(bytes, test::LumpField(kLumpVertexes, 0), test::GetU32(bytes, test::LumpField(kLumpPlanes, 0)));
  test::PutU32(bytes, test::LumpField(kLumpVertexes, 1), 36);
  const Result r = Parse(bytes);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "bad\\.bsp: warning: lump 3 \\(vertexes\\): bytes \\d+\\.\\.\\d+ overlap lump 1 \\(planes\\) \\(bytes \\d+\\.\\.\\d+\\); both are read");
  EXPECT_EQ(r.file->vertexes.size(), 3u);
}

TEST(BspErrors, LengthNotAMultipleOfTheRecordDropsThePartialRecord) {
  std::vector<std::byte> bytes = WriteBsp(test::BoxRoom());
  const std::uint32_t length = test::GetU32(bytes, test::LumpField(kLumpFaces, 1));
  test::PutU32(bytes, test::LumpField(kLumpFaces, 1), length - 10);
  const Result r = Parse(bytes);
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->faces.size(), 8u);
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): length 494 is not a multiple of the 56-byte dface_t; the last 46 bytes are dropped");
}

TEST(BspErrors, CountsOverSourceLimits) {
  BspFile file = test::BoxRoom();
  file.cubemaps.resize(1025);
  const Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->cubemaps.size(), 1024u);
  EXPECT_MESSAGE(r, "lump 42 \\(cubemaps\\): 1025 dcubemapsample_t records are over Source's limit of 1024 \\(MAX_MAP_CUBEMAPSAMPLES\\)");
  file = test::BoxRoom();
  file.texdata_string_data.resize(256001, 'a');
  EXPECT_MESSAGE(ParseMap(file), "lump 43 \\(texdata_string_data\\): 256001 bytes are over Source's limit of 256000");
}

TEST(BspErrors, FaceIndices) {
  BspFile file = test::BoxRoom();
  file.faces[0].texinfo = 99;
  file.faces[1].firstedge = 1000;
  file.faces[2].dispinfo = 5;
  file.faces[3].planenum = 500;
  const Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "bad\\.bsp: error: lump 7 \\(faces\\): face 0: texinfo 99 is out of range \\(6 texinfo\\); the face is not drawn");
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 1: surfedges 1000\\+4 are out of range \\(33 surfedges\\)");
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 2: dispinfo 5 is out of range \\(0 dispinfo\\)");
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 3: planenum 500 is out of range \\(9 planes\\)");
  EXPECT_EQ(r.file->faces[0].texinfo, -1);
  EXPECT_EQ(r.file->faces[1].numedges, 0);
  EXPECT_EQ(r.file->faces[4].numedges, 4);  // untouched
}

TEST(BspErrors, SurfedgeEdgeAndVertexIndices) {
  BspFile file = test::BoxRoom();
  file.surfedges[2] = -999;
  file.edges[5].v[1] = 4000;
  const Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "lump 13 \\(surfedges\\): surfedge 2: edge -999 is out of range \\(34 edges\\)");
  EXPECT_MESSAGE(r, "lump 12 \\(edges\\): edge 5: v\\[1\\] 4000 is out of range \\(33 vertexes\\)");
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 0: surfedge 2 is invalid; the face is not drawn");
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 1: surfedge 4 is invalid");  // edge 5 is face 1's first
  EXPECT_EQ(r.file->faces[0].numedges, 0);
}

TEST(BspErrors, TexinfoTexdataAndStringIndices) {
  BspFile file = test::BoxRoom();
  file.texinfo[1].texdata = 40;
  file.texdata[0].name_string_table_id = 17;
  file.texdata_string_table[2] = 5000;
  const Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "lump 6 \\(texinfo\\): texinfo 1: texdata 40 is out of range \\(6 texdata\\)");
  EXPECT_MESSAGE(r, "lump 2 \\(texdata\\): texdata 0: nameStringTableID 17 is out of range \\(6 string table entries\\)");
  EXPECT_MESSAGE(r, "lump 44 \\(texdata_string_table\\): entry 2: offset 5000 is out of range \\(\\d+ bytes of string data\\)");
  EXPECT_EQ(r.file->texinfo[1].texdata, -1);
  EXPECT_EQ(r.file->texdata[0].material, "");
  EXPECT_EQ(r.file->texdata[3].material, "dev/hidden");
}

TEST(BspErrors, DispinfoRangesAndFace) {
  const auto expect = [](auto change, const char* pattern) {
    BspFile file = test::Displacement();
    change(file);
    const Result r = ParseMap(file);
    ASSERT_TRUE(r.file);
    EXPECT_MESSAGE(r, pattern);
    EXPECT_EQ(r.file->faces[0].numedges, 0);
    EXPECT_EQ(r.file->faces[0].dispinfo, -1);
  };
  expect([](BspFile& f) { f.disp_verts.resize(24); }, "lump 26 \\(dispinfo\\): dispinfo 0: disp_verts 0\\+25 are out of range \\(24 disp_verts\\); its face is not drawn");
  expect([](BspFile& f) { f.dispinfo[0].disp_tri_start = 1; }, "dispinfo 0: disp_tris 1\\+32 are out of range \\(32 disp_tris\\)");
  expect([](BspFile& f) { f.dispinfo[0].power = 5; }, "dispinfo 0: power 5 is not 2\\.\\.4");
  expect([](BspFile& f) { f.dispinfo[0].map_face = 3; }, "dispinfo 0: m_iMapFace 3 is out of range \\(1 faces\\)");
  expect([](BspFile& f) {
    f.dispinfo.push_back(f.dispinfo[0]);  // face 0 now names dispinfo 1 (itself bad), not dispinfo 0
    f.dispinfo[1].power = 7;
    f.faces[0].dispinfo = 1;
  }, "dispinfo 0: m_iMapFace 0 names a face whose dispinfo is 1");
}

TEST(BspErrors, StaticPropModelIndexAndUnknownVersion) {
  BspFile file = test::BoxRoom();
  file.static_props = test::Props(6);
  file.static_props.props[1].prop_type = 9;
  Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "lump 35 \\(game_lump\\): sprp: static prop 1: prop type 9 is out of range \\(2 models\\); the prop is dropped");
  EXPECT_EQ(r.file->static_props.props.size(), 1u);

}

// The bytes of game lump entry `index` (dgamelump_t: id, flags, version, fileofs, filelen) of an
// uncompressed game lump, read straight from the file.
std::vector<std::byte> GameLumpEntryBytes(const std::vector<std::byte>& file, std::size_t index) {
  const std::size_t entry = test::GetU32(file, test::LumpField(kLumpGameLump, 0)) + 4 + index * 16;
  const std::size_t at = test::GetU32(file, entry + 8), length = test::GetU32(file, entry + 12);
  return {file.begin() + static_cast<std::ptrdiff_t>(at), file.begin() + static_cast<std::ptrdiff_t>(at + length)};
}

TEST(BspErrors, UnknownSprpVersionIsKeptRawAndWrittenBackByteForByte) {
  // Version 5's 60-byte records labelled version 12: not a layout the reader knows.
  BspFile file = test::BoxRoom();
  file.static_props = test::Props(5);
  std::vector<std::byte> bytes = WriteBsp(file);
  const std::size_t game = test::GetU32(bytes, test::LumpField(kLumpGameLump, 0));
  bytes[game + 4 + 6] = std::byte{12};
  const std::vector<std::byte> sprp = GameLumpEntryBytes(bytes, 0);
  ASSERT_GT(sprp.size(), 2u * 60u);
  const Result r = Parse(bytes);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "bad\\.bsp: warning: lump 35 \\(game_lump\\): sprp version 12 with 60-byte props is not a layout this reader "
                    "knows; its 2 props are not drawn, and the game lump is kept raw and written back unchanged");
  EXPECT_EQ(r.file->static_props.version, 0) << "nothing decoded, nothing to write twice";
  EXPECT_TRUE(r.file->static_props.models.empty());
  ASSERT_EQ(r.file->game_lumps.size(), 1u);
  EXPECT_EQ(r.file->game_lumps[0].id, kGameLumpStaticProps);
  EXPECT_EQ(r.file->game_lumps[0].version, 12);
  EXPECT_EQ(r.file->game_lumps[0].data, sprp);

  const std::vector<std::byte> again = WriteBsp(*r.file);
  const std::size_t game_again = test::GetU32(again, test::LumpField(kLumpGameLump, 0));
  EXPECT_EQ(test::GetU32(again, game_again), 1u) << "one game lump";
  EXPECT_EQ(test::GetU32(again, game_again + 4), kGameLumpStaticProps);
  EXPECT_EQ(test::GetU32(again, game_again + 8), 12u << 16) << "flags 0, version 12";
  EXPECT_EQ(GameLumpEntryBytes(again, 0), sprp);
}

TEST(BspErrors, GameLumpEntryOutsideTheFile) {
  BspFile file = test::BoxRoom();
  file.static_props = test::Props(10);
  std::vector<std::byte> bytes = WriteBsp(file);
  const std::size_t game = test::GetU32(bytes, test::LumpField(kLumpGameLump, 0));
  test::PutU32(bytes, game + 4 + 8, 0x10000000);
  EXPECT_MESSAGE(Parse(bytes), "lump 35 \\(game_lump\\): game lump 0 \\('sprp' version 10\\): fileofs 268435456 length \\d+ is outside the file");
}

TEST(BspErrors, CorruptLzmaAndWrongActualSize) {
  const BspFile file = test::BoxRoom();
  const BspWriteOptions options{.version = 20, .l4d2_header = false, .compress = {kLumpPlanes}};
  std::vector<std::byte> bytes = WriteBsp(file, options);
  const std::size_t planes = test::GetU32(bytes, test::LumpField(kLumpPlanes, 0));
  std::vector<std::byte> wrong_size = bytes;
  test::PutU32(wrong_size, planes + 4, 200);  // actualSize: the stream holds 180 bytes
  Result r = Parse(wrong_size);
  ASSERT_TRUE(r.file);
  EXPECT_TRUE(r.file->planes.empty());
  EXPECT_MESSAGE(r, "lump 1 \\(planes\\): LZMA: .*of actualSize 200 bytes\\)?; the lump is dropped|lump 1 \\(planes\\): LZMA: the stream decodes to 180 bytes, the header's actualSize is 200");
  std::vector<std::byte> corrupt = bytes;
  for (std::size_t i = planes + 17; i < planes + 40; ++i) corrupt[i] = std::byte{0xFF};
  EXPECT_MESSAGE(Parse(corrupt), "lump 1 \\(planes\\): LZMA: .*; the lump is dropped");
  std::vector<std::byte> short_stream = bytes;
  test::PutU32(short_stream, planes + 8, 100000);
  EXPECT_MESSAGE(Parse(short_stream), "lump 1 \\(planes\\): LZMA: lzmaSize 100000 runs past the lump");
}

TEST(BspErrors, ReadBspFileNamesThePath) {
  const std::filesystem::path dir = test::ScratchDir("bspfile", "read_file");
  Diagnostics diagnostics;
  EXPECT_FALSE(ReadBspFile(dir / "missing.bsp", diagnostics));
  EXPECT_TRUE(std::regex_search(diagnostics.ToString(), std::regex("missing\\.bsp: error: cannot open the file"))) << diagnostics.ToString();
  const std::vector<std::byte> bytes = WriteBsp(test::BoxRoom());
  std::ofstream(dir / "room.bsp", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  Diagnostics read_diagnostics;
  const std::optional<BspFile> file = ReadBspFile(dir / "room.bsp", read_diagnostics);
  ASSERT_TRUE(file) << read_diagnostics.ToString();
  EXPECT_EQ(file->faces.size(), 9u);
}

TEST(BspErrors, EntityLumpSyntaxIsLocated) {
  BspFile file = test::BoxRoom();
  file.entities.push_back({{{"classname", "light\" broken"}}});
  const Result r = ParseMap(file);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "bad\\.bsp\\(lump 0 entities\\):\\d+:\\d+: error: ");
  EXPECT_EQ(r.file->entities[0].Get("classname"), "worldspawn");
}

}  // namespace
}  // namespace p9
