// The tree and lighting lumps: write -> read round trips of every new lump (both leaf layouts,
// both world light layouts, the older per-leaf ambient layout, LZMA), FindLeaf on LitBoxRoom's
// two-plane tree, the leaf ambient look-ups and ColorRGBExp32::Linear against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "bsp_builders.h"

namespace p9 {
namespace {

using test::Bytes;

BspFile Parse(const std::vector<std::byte>& bytes) {
  Diagnostics diagnostics;
  std::optional<BspFile> file = ParseBsp(Bytes(bytes), "lit.bsp", diagnostics);
  EXPECT_TRUE(file.has_value());
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  return file ? std::move(*file) : BspFile{};
}

bool SameColor(const BspColorRGBExp32& a, const BspColorRGBExp32& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.exponent == b.exponent;
}
bool SameCube(const BspCompressedLightCube& a, const BspCompressedLightCube& b) {
  for (std::size_t i = 0; i < 6; ++i)
    if (!SameColor(a.color[i], b.color[i])) return false;
  return true;
}

void ExpectSameLighting(const BspLighting& a, const BspLighting& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) EXPECT_TRUE(SameColor(a.samples[i], b.samples[i])) << i;
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    EXPECT_EQ(a.faces[i].lightofs, b.faces[i].lightofs);
    EXPECT_EQ(a.faces[i].styles, b.faces[i].styles);
  }
  ASSERT_EQ(a.worldlights.size(), b.worldlights.size());
  for (std::size_t i = 0; i < a.worldlights.size(); ++i) {
    const BspWorldLight &x = a.worldlights[i], &y = b.worldlights[i];
    EXPECT_EQ(x.origin, y.origin); EXPECT_EQ(x.intensity, y.intensity); EXPECT_EQ(x.normal, y.normal);
    EXPECT_EQ(x.shadow_cast_offset, y.shadow_cast_offset); EXPECT_EQ(x.cluster, y.cluster); EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.style, y.style); EXPECT_EQ(x.stopdot, y.stopdot); EXPECT_EQ(x.stopdot2, y.stopdot2);
    EXPECT_EQ(x.exponent, y.exponent); EXPECT_EQ(x.radius, y.radius); EXPECT_EQ(x.quadratic_attn, y.quadratic_attn);
    EXPECT_EQ(x.flags, y.flags); EXPECT_EQ(x.texinfo, y.texinfo); EXPECT_EQ(x.owner, y.owner);
  }
  ASSERT_EQ(a.leaf_ambient_index.size(), b.leaf_ambient_index.size());
  for (std::size_t i = 0; i < a.leaf_ambient_index.size(); ++i) {
    EXPECT_EQ(a.leaf_ambient_index[i].ambient_sample_count, b.leaf_ambient_index[i].ambient_sample_count);
    EXPECT_EQ(a.leaf_ambient_index[i].first_ambient_sample, b.leaf_ambient_index[i].first_ambient_sample);
  }
  ASSERT_EQ(a.leaf_ambient_lighting.size(), b.leaf_ambient_lighting.size());
  for (std::size_t i = 0; i < a.leaf_ambient_lighting.size(); ++i) {
    const BspLeafAmbientLighting &x = a.leaf_ambient_lighting[i], &y = b.leaf_ambient_lighting[i];
    EXPECT_TRUE(SameCube(x.cube, y.cube)) << i;
    EXPECT_EQ(x.x, y.x); EXPECT_EQ(x.y, y.y); EXPECT_EQ(x.z, y.z);
  }
}

void ExpectSameTreeAndLighting(const BspFile& a, const BspFile& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].planenum, b.nodes[i].planenum); EXPECT_EQ(a.nodes[i].children, b.nodes[i].children);
    EXPECT_EQ(a.nodes[i].mins, b.nodes[i].mins); EXPECT_EQ(a.nodes[i].maxs, b.nodes[i].maxs);
    EXPECT_EQ(a.nodes[i].numfaces, b.nodes[i].numfaces);
  }
  EXPECT_EQ(a.leaf_version, b.leaf_version);
  ASSERT_EQ(a.leafs.size(), b.leafs.size());
  for (std::size_t i = 0; i < a.leafs.size(); ++i) {
    const BspLeaf &x = a.leafs[i], &y = b.leafs[i];
    EXPECT_EQ(x.contents, y.contents); EXPECT_EQ(x.cluster, y.cluster); EXPECT_EQ(x.area, y.area); EXPECT_EQ(x.flags, y.flags);
    EXPECT_EQ(x.mins, y.mins); EXPECT_EQ(x.maxs, y.maxs); EXPECT_EQ(x.firstleafface, y.firstleafface);
    EXPECT_EQ(x.numleaffaces, y.numleaffaces); EXPECT_EQ(x.leaf_water_data_id, y.leaf_water_data_id);
    ASSERT_EQ(x.ambient.has_value(), y.ambient.has_value());
    if (x.ambient) {
      EXPECT_TRUE(SameCube(*x.ambient, *y.ambient));
    }
  }
  EXPECT_EQ(a.leaf_faces, b.leaf_faces);
  ASSERT_EQ(a.models.size(), b.models.size());
  for (std::size_t i = 0; i < a.models.size(); ++i) {
    EXPECT_EQ(a.models[i].mins, b.models[i].mins); EXPECT_EQ(a.models[i].maxs, b.models[i].maxs);
    EXPECT_EQ(a.models[i].headnode, b.models[i].headnode); EXPECT_EQ(a.models[i].numfaces, b.models[i].numfaces);
  }
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    EXPECT_EQ(a.faces[i].lightofs, b.faces[i].lightofs);
    EXPECT_EQ(a.faces[i].lightmap_texture_size_in_luxels, b.faces[i].lightmap_texture_size_in_luxels);
  }
  ExpectSameLighting(a.ldr, b.ldr);
  ExpectSameLighting(a.hdr, b.hdr);
  EXPECT_TRUE(b.other_lumps.empty());
}

struct Case {
  const char* name;
  int version;
  std::set<int> compress;
};

class TreeLightingRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(TreeLightingRoundTrip, EveryNewLumpReadsBackAndRewritesTheSameBytes) {
  const BspFile original = test::LitBoxRoom();
  const BspWriteOptions options{.version = GetParam().version, .l4d2_header = false, .compress = GetParam().compress};
  const std::vector<std::byte> bytes = WriteBsp(original, options);
  const BspFile read = Parse(bytes);
  ExpectSameTreeAndLighting(original, read);
  EXPECT_EQ(read.lumps[kLumpLeafs].version, 1);
  EXPECT_EQ(read.lumps[kLumpLeafAmbientLighting].version, 1);
  EXPECT_EQ(WriteBsp(read, options), bytes);
}

const std::set<int> kAllNew = {kLumpNodes, kLumpLighting, kLumpLeafs, kLumpModels, kLumpWorldlights, kLumpLeafFaces,
                               kLumpLeafAmbientIndexHdr, kLumpLeafAmbientIndex, kLumpLightingHdr, kLumpWorldlightsHdr,
                               kLumpLeafAmbientLightingHdr, kLumpLeafAmbientLighting, kLumpFacesHdr};

INSTANTIATE_TEST_SUITE_P(Versions, TreeLightingRoundTrip,
                         ::testing::Values(Case{"v19", 19, {}}, Case{"v20", 20, {}}, Case{"v21", 21, {}}, Case{"v20_lzma", 20, kAllNew}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(TreeLighting, VersionZeroLeavesCarryTheirCubeInline) {
  BspFile original = test::LitBoxRoom();
  original.leaf_version = 0;
  original.ldr.leaf_ambient_index.clear(), original.ldr.leaf_ambient_lighting.clear();
  original.hdr.leaf_ambient_index.clear(), original.hdr.leaf_ambient_lighting.clear();
  for (std::size_t i = 0; i < original.leafs.size(); ++i) {
    BspCompressedLightCube cube;
    cube.color[2] = {static_cast<std::uint8_t>(100 + i), 1, 2, -3};
    original.leafs[i].ambient = cube;
  }
  const std::vector<std::byte> bytes = WriteBsp(original, {.version = 19, .l4d2_header = false, .compress = {}});
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafs, 1)), 4u * 56u);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafs, 2)), 0u);  // lump version 0
  const BspFile read = Parse(bytes);
  EXPECT_EQ(read.leaf_version, 0);
  ExpectSameTreeAndLighting(original, read);
  EXPECT_EQ(WriteBsp(read, {.version = 19, .l4d2_header = false, .compress = {}}), bytes);
  // Neither lighting kind has leaf ambient lumps: both give the inline cube.
  for (const BspLighting* lighting : {&read.ldr, &read.hdr}) {
    const std::optional<BspCompressedLightCube> cube = LeafAmbientCube(read, *lighting, 2, {-10, 10, 5});
    ASSERT_TRUE(cube);
    EXPECT_EQ(cube->color[2].r, 102);
    EXPECT_EQ(cube->color[2].exponent, -3);
  }
}

TEST(TreeLighting, CsgoWorldLightsVersionOneKeepShadowCastOffset) {
  BspFile original = test::LitBoxRoom();
  original.lumps[kLumpWorldlights].version = 1;
  original.ldr.worldlights[1].shadow_cast_offset = {1.5f, -2.5f, 8};
  const std::vector<std::byte> bytes = WriteBsp(original);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpWorldlights, 1)), 2u * 100u);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpWorldlightsHdr, 1)), 88u);  // HDR stays version 0
  const BspFile read = Parse(bytes);
  ExpectSameTreeAndLighting(original, read);
  EXPECT_EQ(read.ldr.worldlights[1].shadow_cast_offset, glm::vec3(1.5f, -2.5f, 8));
  EXPECT_EQ(WriteBsp(read), bytes);
}

TEST(TreeLighting, OlderPerLeafAmbientLayoutWithoutTheIndex) {
  BspFile original = test::LitBoxRoom();
  original.ldr.leaf_ambient_index.clear();
  original.ldr.leaf_ambient_lighting.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    original.ldr.leaf_ambient_lighting[i] = {};
    original.ldr.leaf_ambient_lighting[i].cube.color[0] = {static_cast<std::uint8_t>(7 * i), 0, 0, 0};
  }
  const std::vector<std::byte> bytes = WriteBsp(original);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafAmbientLighting, 1)), 4u * 24u);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafAmbientIndex, 1)), 0u);
  const BspFile read = Parse(bytes);
  ExpectSameTreeAndLighting(original, read);
  EXPECT_EQ(read.hdr.leaf_ambient_index.size(), 4u);  // the HDR kind has its own index: 28-byte samples
  EXPECT_EQ(WriteBsp(read), bytes);
  const std::optional<BspCompressedLightCube> cube = LeafAmbientCube(read, read.ldr, 3, {-10, -10, 5});
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->color[0].r, 21);
  EXPECT_FALSE(LeafAmbientCube(read, read.ldr, 4, {0, 0, 0}));
}

TEST(FindLeaf, WalksTheTwoPlaneTree) {
  const BspFile f = test::LitBoxRoom();
  EXPECT_EQ(FindLeaf(f, {10, 0, 5}), 1);     // x >= 0: node 0's front, leaf 1
  EXPECT_EQ(FindLeaf(f, {-10, 10, 5}), 2);   // back, then y >= 0
  EXPECT_EQ(FindLeaf(f, {-10, -10, 5}), 3);  // back, back
  EXPECT_EQ(FindLeaf(f, {0, -5, 0}), 1);     // on plane x = 0: d = 0 is the front
  EXPECT_EQ(FindLeaf(f, {-1, 0, 0}), 2);     // on plane y = 0
  EXPECT_EQ(FindLeaf(BspFile{}, {0, 0, 0}), -1);
}

TEST(FindLeaf, CyclesAndBadIndicesGiveMinusOne) {
  BspFile f = test::LitBoxRoom();
  f.nodes[1].children[1] = 0;  // node 1's back leads to node 0 again
  EXPECT_EQ(FindLeaf(f, {-10, -10, 5}), -1);
  f = test::LitBoxRoom();
  f.nodes[1].children[0] = -9;  // leaf 8 of 4
  EXPECT_EQ(FindLeaf(f, {-10, 10, 5}), -1);
  f.nodes[0].planenum = 40;
  EXPECT_EQ(FindLeaf(f, {10, 0, 5}), -1);
}

TEST(LeafAmbient, NearestSampleOfTheLeafAndTheBorrowedLeaf) {
  const BspFile f = test::LitBoxRoom();
  // Leaf 1 (x 0..64, y -64..64, z 0..128): sample 0 at its mins, sample 1 at its maxs.
  std::optional<BspCompressedLightCube> cube = LeafAmbientCube(f, f.ldr, 1, {10, -50, 10});
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->color[0].r, 0);
  EXPECT_EQ(cube->color[5].r, 5);
  cube = LeafAmbientCube(f, f.ldr, 1, {60, 60, 120});
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->color[5].r, 15);
  cube = LeafAmbientCube(f, f.ldr, 0, {60, 60, 120});  // leaf 0 has no samples: it names leaf 1
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->color[0].r, 10);
  cube = LeafAmbientCube(f, f.hdr, 3, {0, 0, 0});
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->color[1].r, 31);
  EXPECT_FALSE(LeafAmbientCube(f, f.ldr, 4, {0, 0, 0}));
  EXPECT_FALSE(LeafAmbientCube(f, f.ldr, -1, {0, 0, 0}));
}

// One leaf x 100..200 with samples at x fractions 51 and 204: x = 100 + 100 * 51 / 255 = 120 and
// 180, the midpoint 150 (with / 256 instead it would be 149.8; without mins, 20 and 80).
BspFile TwoSampleLeaf() {
  BspFile f;
  BspLeaf leaf;
  leaf.mins = {100, 0, 0};
  leaf.maxs = {200, 10, 10};
  f.leafs = {leaf};
  f.ldr.leaf_ambient_index = {{2, 0}};
  BspLeafAmbientLighting a, b;
  a.x = 51, b.x = 204;
  a.cube.color[0] = {255, 0, 0, 0};
  b.cube.color[0] = {0, 0, 0, 0};
  f.ldr.leaf_ambient_lighting = {a, b};
  return f;
}

TEST(LeafAmbient, SamplePositionIsMinsPlusSizeTimesFractionOver255) {
  const BspFile f = TwoSampleLeaf();
  EXPECT_EQ(LeafAmbientCube(f, f.ldr, 0, {149.9f, 0, 0})->color[0].r, 255);
  EXPECT_EQ(LeafAmbientCube(f, f.ldr, 0, {150.1f, 0, 0})->color[0].r, 0);
}

TEST(LeafAmbient, BlendWeightsEverySampleByInverseSquaredDistancePlusOne) {
  const BspFile f = TwoSampleLeaf();
  // At x = 130: sample 0 is 10 away (weight 1/101), sample 1 50 (1/2501); +X red 1 and 0.
  const std::optional<std::array<glm::vec3, 6>> blend = LeafAmbientBlend(f, f.ldr, 0, {130, 0, 0});
  ASSERT_TRUE(blend);
  EXPECT_NEAR((*blend)[0].r, 2501.0 / 2602.0, 1e-6);
  EXPECT_EQ((*blend)[1], glm::vec3(0.0f));
  EXPECT_FALSE(LeafAmbientBlend(f, f.ldr, 1, {0, 0, 0}));
}

// Found by fuzz_bsp: the brightest samples far from the point stay finite; a NaN point has no blend.
TEST(LeafAmbient, BlendStaysFiniteForExtremeSamplesAndPoints) {
  BspFile f = TwoSampleLeaf();
  for (BspLeafAmbientLighting& s : f.ldr.leaf_ambient_lighting) s.cube.color[0] = {255, 255, 255, 127};
  const std::optional<std::array<glm::vec3, 6>> far = LeafAmbientBlend(f, f.ldr, 0, {3e38f, -3e38f, 3e38f});
  ASSERT_TRUE(far);
  EXPECT_EQ((*far)[0].r, std::ldexp(1.0f, 127));  // the mean of two samples of 2^127
  EXPECT_FALSE(LeafAmbientBlend(f, f.ldr, 0, {std::nanf(""), 0, 0}));
}

TEST(ColorRGBExp32, LinearIsByteTimesTwoToTheExponentOver255) {
  const glm::vec3 v = BspColorRGBExp32{128, 64, 32, -1}.Linear();
  EXPECT_FLOAT_EQ(v.r, 64.0f / 255.0f);
  EXPECT_FLOAT_EQ(v.g, 32.0f / 255.0f);
  EXPECT_FLOAT_EQ(v.b, 16.0f / 255.0f);
  EXPECT_EQ(BspColorRGBExp32({255, 0, 0, 0}).Linear().r, 1.0f);
  EXPECT_FLOAT_EQ(BspColorRGBExp32({51, 0, 0, 3}).Linear().r, 1.6f);  // 51 * 8 / 255
  // The extremes stay finite: 255 * 2^127 / 255 = 2^127; 1 * 2^-128 / 255 is a positive denormal.
  const float high = BspColorRGBExp32{255, 255, 255, 127}.Linear().r;
  EXPECT_TRUE(std::isfinite(high));
  EXPECT_EQ(high, std::ldexp(1.0f, 127));
  const float low = BspColorRGBExp32{1, 1, 1, -128}.Linear().r;
  EXPECT_TRUE(std::isfinite(low));
  EXPECT_GT(low, 0.0f);
  EXPECT_NEAR(low / std::ldexp(1.0f, -128), 1.0f / 255.0f, 1e-4f);
}

}  // namespace
}  // namespace p9
