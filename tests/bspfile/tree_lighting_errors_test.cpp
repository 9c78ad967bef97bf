// Every check of the tree and lighting lumps (docs/bspfile.md, "Errors"): the message names the
// lump, the record and the bad value, and the element is neutralised as documented.
#include <gtest/gtest.h>

#include <regex>

#include "bsp_builders.h"
#include "parse_result.h"

namespace p9 {
namespace {

using Result = test::ParseResult;

Result Parse(const std::vector<std::byte>& bytes) { return test::ParseBytes(bytes); }

// LitBoxRoom changed by `change`, written and read.
template <typename Change>
Result ParseLit(Change change) {
  BspFile file = test::LitBoxRoom();
  change(file);
  Result r = Parse(WriteBsp(file));
  EXPECT_TRUE(r.file);
  return r;
}

TEST(TreeErrors, TheBuilderMapIsClean) {
  const Result r = ParseLit([](BspFile&) {});
  EXPECT_EQ(r.messages, "");
}

TEST(TreeErrors, NodePlaneChildrenAndFaces) {
  const Result r = ParseLit([](BspFile& f) {
    f.nodes[1].planenum = 99;
    f.nodes[0].children[1] = 2;    // one past the last node
    f.nodes[1].children[0] = -5;   // leaf 4, one past the last leaf
    f.nodes[0].numfaces = 20;
  });
  EXPECT_MESSAGE(r, "bad\\.bsp: error: lump 5 \\(nodes\\): node 1: planenum 99 is out of range \\(11 planes\\); plane 0 is used");
  EXPECT_MESSAGE(r, "lump 5 \\(nodes\\): node 0: children\\[1\\] 2 is out of range \\(2 nodes\\); leaf 0 is used");
  EXPECT_MESSAGE(r, "lump 5 \\(nodes\\): node 1: children\\[0\\] -5 \\(leaf 4\\) is out of range \\(4 leafs\\)");
  EXPECT_MESSAGE(r, "lump 5 \\(nodes\\): node 0: faces 0\\+20 are out of range \\(9 faces\\); the node lists no faces");
  EXPECT_EQ(r.file->nodes[1].planenum, 0);
  EXPECT_EQ(r.file->nodes[0].children[1], -1);
  EXPECT_EQ(r.file->nodes[1].children[0], -1);
  EXPECT_EQ(r.file->nodes[0].numfaces, 0);
  EXPECT_EQ(r.file->nodes[1].children[1], -4);  // untouched
}

TEST(TreeErrors, NodesWithoutLeavesAreDropped) {
  const Result r = ParseLit([](BspFile& f) {
    f.leafs.clear();
    f.ldr.leaf_ambient_index.clear(), f.ldr.leaf_ambient_lighting.clear();
    f.hdr.leaf_ambient_index.clear(), f.hdr.leaf_ambient_lighting.clear();
  });
  EXPECT_MESSAGE(r, "lump 5 \\(nodes\\): 2 nodes with 11 planes and 0 leafs: a tree needs both; the nodes are dropped");
  EXPECT_TRUE(r.file->nodes.empty());
  EXPECT_MESSAGE(r, "lump 14 \\(models\\): model 0: headnode 0 is out of range \\(0 nodes\\); headnode -1 \\(leaf 0\\) is used");
}

TEST(TreeErrors, LeafFaceRangesAndEntries) {
  Result r = ParseLit([](BspFile& f) { f.leafs[2].numleaffaces = 9; });
  EXPECT_MESSAGE(r, "lump 10 \\(leafs\\): leaf 2: leaf faces 2\\+9 are out of range \\(6 leaf faces\\); the leaf lists no faces");
  EXPECT_EQ(r.file->leafs[2].numleaffaces, 0);
  r = ParseLit([](BspFile& f) { f.leaf_faces[3] = 70; });
  EXPECT_MESSAGE(r, "lump 16 \\(leaffaces\\): entry 3: face 70 is out of range \\(9 faces\\)");
  EXPECT_MESSAGE(r, "lump 10 \\(leafs\\): leaf 2: leaf face 3 is invalid; the leaf lists no faces");
  EXPECT_EQ(r.file->leafs[2].numleaffaces, 0);
  EXPECT_EQ(r.file->leafs[1].numleaffaces, 2);
}

TEST(TreeErrors, ModelFacesAndHeadnode) {
  Result r = ParseLit([](BspFile& f) { f.models[0].numfaces = 10; });
  EXPECT_MESSAGE(r, "lump 14 \\(models\\): model 0: faces 0\\+10 are out of range \\(9 faces\\); the model lists no faces");
  EXPECT_EQ(r.file->models[0].numfaces, 0);
  r = ParseLit([](BspFile& f) { f.models[0].headnode = 5; });
  EXPECT_MESSAGE(r, "lump 14 \\(models\\): model 0: headnode 5 is out of range \\(2 nodes\\)");
  EXPECT_EQ(r.file->models[0].headnode, -1);
  r = ParseLit([](BspFile& f) { f.models[0].headnode = -4; });  // leaf 3: vbsp's one-leaf model
  EXPECT_EQ(r.messages, "");
}

TEST(TreeErrors, CountsOverSourceLimits) {
  const Result r = ParseLit([](BspFile& f) { f.models.resize(1025, f.models[0]); });
  EXPECT_MESSAGE(r, "lump 14 \\(models\\): 1025 dmodel_t records are over Source's limit of 1024 \\(MAX_MAP_MODELS\\); the rest are dropped");
  EXPECT_EQ(r.file->models.size(), 1024u);
}

TEST(LightingErrors, LightofsNotAMultipleOfFourAndLuxelSize) {
  Result r = ParseLit([](BspFile& f) { f.faces[0].lightofs = 6; });
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 0: lightofs 6 is not a non-negative multiple of 4 \\(4-byte ColorRGBExp32\\); the face has no lightmap \\(lightofs -1\\)");
  EXPECT_EQ(r.file->faces[0].lightofs, -1);
  EXPECT_EQ(r.file->faces[1].lightofs, 16);
  r = ParseLit([](BspFile& f) { f.faces[0].lightmap_texture_size_in_luxels[1] = 126; });
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 0: m_LightmapTextureSizeInLuxels\\[1\\] 126 is not 0\\.\\.125 \\(MAX_LIGHTMAP_DIM_WITHOUT_BORDER\\)");
  EXPECT_EQ(r.file->faces[0].lightofs, -1);
}

TEST(LightingErrors, BumpedLightmapCountsFourPerStyle) {
  // Face 5 (a bumped wall) at sample 23: 1 luxel x 1 style x 4 runs to 27 > 26 samples.
  const Result r = ParseLit([](BspFile& f) { f.faces[5].lightofs = 92; });
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 5: lightofs 92: samples 23\\+4 \\(1 x 1 luxels x 1 styles x 4 bumped\\) are out of range "
                    "\\(26 samples in lump 8 \\(lighting\\)\\); the face has no lightmap");
  EXPECT_EQ(r.file->faces[5].lightofs, -1);
}

TEST(LightingErrors, StylesEndAtTheFirst255) {
  // The ceiling (3 x 1 luxels) at sample 20: 2 styles end exactly at 26; a third does not fit.
  Result r = ParseLit([](BspFile& f) { f.faces[1].lightofs = 80; });
  EXPECT_EQ(r.messages, "");
  r = ParseLit([](BspFile& f) { f.faces[1].lightofs = 80, f.faces[1].styles[2] = 2; });
  EXPECT_MESSAGE(r, "face 1: lightofs 80: samples 20\\+9 \\(3 x 1 luxels x 3 styles x 1\\) are out of range \\(26 samples in lump 8");
}

TEST(LightingErrors, HdrFacesAgainstTheHdrLumpAndSharedFaces) {
  Result r = ParseLit([](BspFile& f) { f.hdr.faces[0].lightofs = 200; });
  ASSERT_EQ(r.file->hdr.faces.size(), 9u);
  EXPECT_MESSAGE(r, "lump 58 \\(faces_hdr\\): face 0: lightofs 200: samples 50\\+4 \\(2 x 2 luxels x 1 styles x 1\\) are out of range "
                    "\\(26 samples in lump 53 \\(lighting_hdr\\)\\)");
  EXPECT_EQ(r.file->hdr.faces[0].lightofs, -1);
  EXPECT_EQ(r.file->faces[0].lightofs, 0);
  // Without LUMP_FACES_HDR the LDR faces index the HDR lump too.
  r = ParseLit([](BspFile& f) { f.hdr.faces.clear(), f.hdr.samples.resize(24); });
  EXPECT_MESSAGE(r, "lump 7 \\(faces\\): face 5: lightofs 88: samples 22\\+4 .* \\(24 samples in lump 53 \\(lighting_hdr\\)\\)");
  EXPECT_EQ(r.file->faces[4].lightofs, 72);
}

TEST(LightingErrors, LeafAmbientIndexCountRangesAndBorrowedLeaf) {
  Result r = ParseLit([](BspFile& f) { f.ldr.leaf_ambient_index.resize(3); });
  EXPECT_MESSAGE(r, "lump 52 \\(leaf_ambient_index\\): 3 entries for 4 leafs \\(one per leaf\\)");
  EXPECT_EQ(r.file->ldr.leaf_ambient_index.size(), 4u);
  r = ParseLit([](BspFile& f) { f.ldr.leaf_ambient_index[2] = {3, 2}; });
  EXPECT_MESSAGE(r, "lump 52 \\(leaf_ambient_index\\): entry 2: samples 2\\+3 are out of range \\(4 samples in lump 56 \\(leaf_ambient_lighting\\)\\); the leaf has no samples");
  EXPECT_EQ(r.file->ldr.leaf_ambient_index[2].ambient_sample_count, 0);
  r = ParseLit([](BspFile& f) { f.ldr.leaf_ambient_index[0] = {0, 9}; });
  EXPECT_MESSAGE(r, "lump 52 \\(leaf_ambient_index\\): entry 0: firstAmbientSample \\(a leaf, ambientSampleCount 0\\) 9 is out of range \\(4 leafs\\)");
  EXPECT_EQ(r.file->ldr.leaf_ambient_index[0].first_ambient_sample, 0);
  r = ParseLit([](BspFile& f) { f.hdr.leaf_ambient_index[3] = {5, 0}; });
  EXPECT_MESSAGE(r, "lump 51 \\(leaf_ambient_index_hdr\\): entry 3: samples 0\\+5 are out of range \\(4 samples in lump 55");
}

// Found by fuzz_bsp: with no leaves the index is cut to nothing, and its samples go with it
// (an empty index with samples would read as the per-leaf layout).
TEST(LightingErrors, AnIndexWithoutLeavesTakesItsSamplesWithIt) {
  const Result r = ParseLit([](BspFile& f) { f.leafs.clear(), f.nodes.clear(), f.models.clear(); });
  EXPECT_MESSAGE(r, "lump 52 \\(leaf_ambient_index\\): 4 entries for 0 leafs \\(one per leaf\\)");
  EXPECT_TRUE(r.file->ldr.leaf_ambient_index.empty());
  EXPECT_TRUE(r.file->ldr.leaf_ambient_lighting.empty());
  EXPECT_TRUE(r.file->hdr.leaf_ambient_lighting.empty());
}

TEST(LightingErrors, PerLeafCubesMustMatchTheLeafCount) {
  const Result r = ParseLit([](BspFile& f) { f.ldr.leaf_ambient_index.clear(), f.ldr.leaf_ambient_lighting.resize(3); });
  EXPECT_MESSAGE(r, "lump 56 \\(leaf_ambient_lighting\\): 3 CompressedLightCube records for 4 leafs \\(lump 52 \\(leaf_ambient_index\\) is absent: one per leaf\\)");
  EXPECT_EQ(r.file->ldr.leaf_ambient_lighting.size(), 4u);
}

TEST(LightingErrors, WorldLightTypeOutsideEmittype) {
  const Result r = ParseLit([](BspFile& f) {
    f.ldr.worldlights[1].type = static_cast<BspEmitType>(9);
    f.hdr.worldlights[0].type = static_cast<BspEmitType>(-2);
  });
  EXPECT_MESSAGE(r, "lump 15 \\(worldlights\\): worldlight 1: type 9 is not an emittype_t \\(0\\.\\.5\\); the light is turned off");
  EXPECT_MESSAGE(r, "lump 54 \\(worldlights_hdr\\): worldlight 0: type -2 is not an emittype_t");
  EXPECT_EQ(r.file->ldr.worldlights[1].type, BspEmitType::kPoint);
  EXPECT_EQ(r.file->ldr.worldlights[1].intensity, glm::vec3(0.0f));
  EXPECT_EQ(r.file->ldr.worldlights[0].intensity, glm::vec3(50, 40, 30));
}

TEST(LightingErrors, UnknownLeafAndWorldLightVersionsAreKeptRaw) {
  std::vector<std::byte> bytes = WriteBsp(test::LitBoxRoom());
  test::PutU32(bytes, test::LumpField(kLumpLeafs, 2), 2);
  test::PutU32(bytes, test::LumpField(kLumpWorldlights, 2), 3);
  const Result r = Parse(bytes);
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "bad\\.bsp: warning: lump 10 \\(leafs\\): version 2 is not a layout this reader knows .*; the lump is kept undecoded");
  EXPECT_MESSAGE(r, "bad\\.bsp: warning: lump 15 \\(worldlights\\): version 3 is not a layout this reader knows");
  EXPECT_TRUE(r.file->leafs.empty());
  EXPECT_TRUE(r.file->ldr.worldlights.empty());
  ASSERT_EQ(r.file->other_lumps.size(), 2u);
  EXPECT_EQ(r.file->other_lumps[0].first, kLumpLeafs);
  // Written back from other_lumps with their versions (the rest of the map changed: the index of
  // the leaves it no longer has was cut).
  const std::vector<std::byte> again = WriteBsp(*r.file);
  EXPECT_EQ(test::LumpBytes(again, kLumpLeafs), test::LumpBytes(bytes, kLumpLeafs));
  EXPECT_EQ(test::LumpBytes(again, kLumpWorldlights), test::LumpBytes(bytes, kLumpWorldlights));
  EXPECT_EQ(test::GetU32(again, test::LumpField(kLumpLeafs, 2)), 2u);
  EXPECT_EQ(test::GetU32(again, test::LumpField(kLumpWorldlights, 2)), 3u);
}

TEST(CubemapErrors, SizeOver15IsAnErrorAndPixelsNeverShiftsPast31) {
  BspFile file = test::BoxRoom();
  file.cubemaps = {{{0, 0, 0}, 16}, {{0, 0, 0}, 200}, {{0, 0, 0}, 15}};
  const Result r = Parse(WriteBsp(file));
  ASSERT_TRUE(r.file);
  EXPECT_MESSAGE(r, "lump 42 \\(cubemaps\\): cubemap 0: size 16 is over 15 \\(16384 px\\); the default size is used");
  EXPECT_MESSAGE(r, "lump 42 \\(cubemaps\\): cubemap 1: size 200 is over 15");
  EXPECT_EQ(r.file->cubemaps[1].size, 0);
  EXPECT_EQ(r.file->cubemaps[2].Pixels(), 16384);
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 32}).Pixels(), 32);   // 1 << 31 would overflow int
  EXPECT_EQ((BspCubemap{{0, 0, 0}, 200}).Pixels(), 32);
}

}  // namespace
}  // namespace p9
