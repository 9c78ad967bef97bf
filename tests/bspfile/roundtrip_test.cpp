// Write -> read round trips: every version and header order, LZMA lumps and game lumps, static
// props in every version, cubemap sizes.
#include <gtest/gtest.h>

#include "bsp_builders.h"

namespace p9 {
namespace {

using test::Bytes;

BspFile FullMap() {
  BspFile file = test::BoxRoom();
  file.cubemaps = {{{0, 0, 64}, 0}, {{-32, 16, 64}, 7}};
  file.static_props = test::Props(10);
  file.game_lumps.push_back({0x64707270 /* 'dprp' */, 0, 4, {std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}}});
  file.pakfile = {std::byte{'P'}, std::byte{'K'}, std::byte{5}, std::byte{6}};
  file.other_lumps.push_back({4, std::vector<std::byte>(24, std::byte{0x7F})});  // visibility (not decoded)
  file.lumps[kLumpFaces].version = 1;
  return file;
}

BspFile Parse(const std::vector<std::byte>& bytes, Diagnostics& diagnostics) {
  std::optional<BspFile> file = ParseBsp(Bytes(bytes), "test.bsp", diagnostics);
  EXPECT_TRUE(file.has_value()) << diagnostics.ToString();
  return file ? std::move(*file) : BspFile{};
}

void ExpectSameContent(const BspFile& original, const BspFile& read) {
  ASSERT_EQ(read.entities.size(), original.entities.size());
  for (std::size_t i = 0; i < original.entities.size(); ++i) EXPECT_EQ(read.entities[i].keys, original.entities[i].keys);
  ASSERT_EQ(read.faces.size(), original.faces.size());
  for (std::size_t i = 0; i < original.faces.size(); ++i) {
    EXPECT_EQ(read.faces[i].firstedge, original.faces[i].firstedge);
    EXPECT_EQ(read.faces[i].numedges, original.faces[i].numedges);
    EXPECT_EQ(read.faces[i].texinfo, original.faces[i].texinfo);
    EXPECT_EQ(read.faces[i].side, original.faces[i].side);
  }
  ASSERT_EQ(read.vertexes.size(), original.vertexes.size());
  for (std::size_t i = 0; i < original.vertexes.size(); ++i) EXPECT_EQ(read.vertexes[i], original.vertexes[i]);
  EXPECT_EQ(read.surfedges, original.surfedges);
  ASSERT_EQ(read.texdata.size(), original.texdata.size());
  for (std::size_t i = 0; i < original.texdata.size(); ++i) EXPECT_EQ(read.texdata[i].material, original.texdata[i].material);
  ASSERT_EQ(read.texinfo.size(), original.texinfo.size());
  EXPECT_EQ(read.texinfo[0].texture_vecs[1], original.texinfo[0].texture_vecs[1]);
  EXPECT_EQ(read.texinfo[3].flags, original.texinfo[3].flags);
  ASSERT_EQ(read.static_props.props.size(), original.static_props.props.size());
  EXPECT_EQ(read.static_props.models, original.static_props.models);
  EXPECT_EQ(read.pakfile, original.pakfile);
  ASSERT_EQ(read.game_lumps.size(), 1u);
  EXPECT_EQ(read.game_lumps[0].data, original.game_lumps[0].data);
  ASSERT_EQ(read.other_lumps.size(), 1u);
  EXPECT_EQ(read.other_lumps[0], original.other_lumps[0]);
  EXPECT_EQ(read.map_revision, 7);
  EXPECT_EQ(read.lumps[kLumpFaces].version, 1);
}

struct VersionCase {
  int version;
  bool l4d2;
};

class RoundTrip : public ::testing::TestWithParam<VersionCase> {};

TEST_P(RoundTrip, KeepsEveryLumpAndRewritesTheSameBytes) {
  const BspFile original = FullMap();
  BspWriteOptions options;
  options.version = GetParam().version;
  options.l4d2_header = GetParam().l4d2;
  const std::vector<std::byte> bytes = WriteBsp(original, options);
  Diagnostics diagnostics;
  const BspFile read = Parse(bytes, diagnostics);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  EXPECT_EQ(read.version, GetParam().version);
  EXPECT_EQ(read.l4d2_header, GetParam().l4d2);
  ExpectSameContent(original, read);
  EXPECT_EQ(WriteBsp(read, options), bytes);
}

INSTANTIATE_TEST_SUITE_P(Versions, RoundTrip,
                         ::testing::Values(VersionCase{19, false}, VersionCase{20, false}, VersionCase{21, false}, VersionCase{21, true}),
                         [](const auto& test_info) { return "v" + std::to_string(test_info.param.version) + (test_info.param.l4d2 ? "_l4d2" : ""); });

TEST(BspLzma, CompressedLumpsAndGameLumpsReadBack) {
  const BspFile original = FullMap();
  BspWriteOptions options;
  options.compress = {kLumpEntities, kLumpPlanes, kLumpVertexes, kLumpTexinfo, kLumpFaces, kLumpEdges, kLumpSurfedges,
                      kLumpGameLump, kLumpTexdataStringData, kLumpTexdataStringTable, 4};
  const std::vector<std::byte> bytes = WriteBsp(original, options);
  // Source's lzma_header_t at the start of the planes lump, and lump_t's fourCC = the uncompressed size.
  const std::size_t planes = test::GetU32(bytes, test::LumpField(kLumpPlanes, 0));
  EXPECT_EQ(test::GetU32(bytes, planes), 0x414D5A4Cu);
  EXPECT_EQ(test::GetU32(bytes, planes + 4), original.planes.size() * 20);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpPlanes, 3)), original.planes.size() * 20);
  EXPECT_EQ(test::GetU32(bytes, planes + 8) + 17, test::GetU32(bytes, test::LumpField(kLumpPlanes, 1)));
  // The game lump directory: sprp compressed (flag 1), then dprp, then the terminator.
  const std::size_t game = test::GetU32(bytes, test::LumpField(kLumpGameLump, 0));
  EXPECT_EQ(test::GetU32(bytes, game), 3u);
  EXPECT_EQ(test::GetU32(bytes, game + 4 + 4) & 0xFFFF, 1u);
  EXPECT_EQ(test::GetU32(bytes, game + 4 + 32), 0u);

  Diagnostics diagnostics;
  const BspFile read = Parse(bytes, diagnostics);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  for (const int lump : options.compress) {
    if (lump != kLumpGameLump) {
      EXPECT_TRUE(read.lumps[static_cast<std::size_t>(lump)].compressed) << lump;
    }
  }
  EXPECT_FALSE(read.lumps[kLumpTexdata].compressed);
  ExpectSameContent(original, read);
  EXPECT_EQ(WriteBsp(read), WriteBsp(original));
}

class PropVersion : public ::testing::TestWithParam<std::pair<int, StaticPropV10Layout>> {};

TEST_P(PropVersion, RoundTripsOriginAnglesModelSkinSolid) {
  BspFile original = test::BoxRoom();
  original.static_props = test::Props(GetParam().first, GetParam().second);
  Diagnostics diagnostics;
  const BspFile read = Parse(WriteBsp(original), diagnostics);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  const BspStaticProps& props = read.static_props;
  EXPECT_EQ(props.version, GetParam().first);
  EXPECT_EQ(props.v10_layout, GetParam().second);
  ASSERT_EQ(props.props.size(), 2u);
  EXPECT_EQ(props.leaves, (std::vector<std::uint16_t>{0, 1, 2}));
  EXPECT_EQ(props.props[0].origin, glm::vec3(16, -32, 8));
  EXPECT_EQ(props.props[0].angles, glm::vec3(0, 90, 0));
  EXPECT_EQ(props.props[0].model, "models/props/barrel.mdl");
  EXPECT_EQ(props.props[0].skin, 2);
  EXPECT_EQ(props.props[0].solid, 6);
  EXPECT_EQ(props.props[0].flags, 0x10u);
  EXPECT_EQ(props.props[1].model, "models/props/crate.mdl");
  EXPECT_EQ(props.props[1].angles, glm::vec3(10, 20, 30));
  EXPECT_EQ(props.props[1].first_leaf, 2);
}

INSTANTIATE_TEST_SUITE_P(Versions, PropVersion,
                         ::testing::Values(std::pair{4, StaticPropV10Layout::kSource2013}, std::pair{5, StaticPropV10Layout::kSource2013},
                                           std::pair{6, StaticPropV10Layout::kSource2013}, std::pair{7, StaticPropV10Layout::kSource2013},
                                           std::pair{8, StaticPropV10Layout::kSource2013}, std::pair{9, StaticPropV10Layout::kSource2013},
                                           std::pair{10, StaticPropV10Layout::kSource2013}, std::pair{10, StaticPropV10Layout::kCsgo},
                                           std::pair{11, StaticPropV10Layout::kCsgo}),
                         [](const auto& test_info) {
                           return "v" + std::to_string(test_info.param.first) + (test_info.param.second == StaticPropV10Layout::kCsgo ? "_csgo" : "");
                         });

TEST(BspCubemaps, SizeGivesPixels) {
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 0}).Pixels(), 32);  // Source's default
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 1}).Pixels(), 1);
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 6}).Pixels(), 32);
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 7}).Pixels(), 64);
  BspFile original = test::BoxRoom();
  original.cubemaps = {{{1, -2, 3}, 0}, {{4, 5, 6}, 6}, {{7, 8, 9}, 7}};
  Diagnostics diagnostics;
  const BspFile read = Parse(WriteBsp(original), diagnostics);
  ASSERT_EQ(read.cubemaps.size(), 3u);
  EXPECT_EQ(read.cubemaps[0].origin, glm::ivec3(1, -2, 3));
  EXPECT_EQ(read.cubemaps[0].Pixels(), 32);
  EXPECT_EQ(read.cubemaps[1].Pixels(), 32);
  EXPECT_EQ(read.cubemaps[2].Pixels(), 64);
}

TEST(BspEntities, KeysInOrderWithDuplicatesAndLookup) {
  BspFile original = test::BoxRoom();
  original.entities.push_back({{{"classname", "logic_relay"}, {"OnTrigger", "a,Kill,,0,-1"}, {"OnTrigger", "b,Kill,,1,-1"}}});
  Diagnostics diagnostics;
  const BspFile read = Parse(WriteBsp(original), diagnostics);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  ASSERT_EQ(read.entities.size(), 3u);
  EXPECT_EQ(read.entities[0].Get("CLASSNAME"), "worldspawn");
  EXPECT_EQ(read.entities[2].keys[2].second, "b,Kill,,1,-1");
  EXPECT_EQ(read.entities[1].Get("missing"), "");
}

}  // namespace
}  // namespace p9
