// The reader and the writer against the public layouts, not against each other: byte buffers
// assembled here from the offsets in Source SDK 2013 public/bspfile.h and gamebspfile.h.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "bsp_builders.h"

namespace p9 {
namespace {

class Assembler {
 public:
  void U8(std::uint8_t v) { bytes.push_back(static_cast<std::byte>(v)); }
  void U16(std::uint16_t v) { U8(static_cast<std::uint8_t>(v & 0xFF)), U8(static_cast<std::uint8_t>(v >> 8)); }
  void U32(std::uint32_t v) { U16(static_cast<std::uint16_t>(v & 0xFFFF)), U16(static_cast<std::uint16_t>(v >> 16)); }
  void F32(float v) { U32(std::bit_cast<std::uint32_t>(v)); }
  void Zeros(std::size_t n) { bytes.insert(bytes.end(), n, std::byte{0}); }
  std::vector<std::byte> bytes;
};

// dheader_t: int ident; int version; lump_t lumps[64]; int mapRevision (1036 bytes), with one
// lump at offset 1036. lump_t is {fileofs, filelen, version, fourCC}, or in L4D2 order
// {version, fileofs, filelen, fourCC}.
Assembler HeaderWithOneLump(int version, int lump, std::uint32_t length, std::uint32_t lump_version, bool l4d2) {
  Assembler a;
  a.U32(0x50534256);  // 'V' 'B' 'S' 'P'
  a.U32(static_cast<std::uint32_t>(version));
  for (int i = 0; i < 64; ++i) {
    const bool here = i == lump;
    const std::uint32_t ofs = here ? 1036 : 0, len = here ? length : 0, ver = here ? lump_version : 0;
    if (l4d2) a.U32(ver), a.U32(ofs), a.U32(len), a.U32(0);
    else a.U32(ofs), a.U32(len), a.U32(ver), a.U32(0);
  }
  a.U32(42);  // mapRevision at byte 1032
  EXPECT_EQ(a.bytes.size(), 1036u);
  return a;
}

TEST(BspLayout, HandAssembledPlaneLumpReadsAndTheWriterProducesTheSameBytes) {
  Assembler a = HeaderWithOneLump(20, 1, 20, 0, false);
  a.F32(0), a.F32(0), a.F32(1), a.F32(64), a.U32(2);  // dplane_t: normal, dist, type
  Diagnostics diagnostics;
  const std::optional<BspFile> file = ParseBsp(a.bytes, "hand.bsp", diagnostics);
  ASSERT_TRUE(file) << diagnostics.ToString();
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  EXPECT_EQ(file->map_revision, 42);
  ASSERT_EQ(file->planes.size(), 1u);
  EXPECT_EQ(file->planes[0].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(file->planes[0].dist, 64.0f);
  EXPECT_EQ(file->planes[0].type, 2);

  BspFile written;
  written.map_revision = 42;
  written.planes = file->planes;
  EXPECT_EQ(WriteBsp(written), a.bytes);
}

TEST(BspLayout, HandAssembledL4D2DirectoryIsDetectedAndWritten) {
  Assembler a = HeaderWithOneLump(21, 3, 12, 1, true);
  a.F32(1), a.F32(2), a.F32(3);  // dvertex_t
  Diagnostics diagnostics;
  const std::optional<BspFile> file = ParseBsp(a.bytes, "l4d2.bsp", diagnostics);
  ASSERT_TRUE(file) << diagnostics.ToString();
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  EXPECT_TRUE(file->l4d2_header);
  EXPECT_EQ(file->lumps[3].version, 1);
  ASSERT_EQ(file->vertexes.size(), 1u);
  EXPECT_EQ(file->vertexes[0], glm::vec3(1, 2, 3));

  BspFile written;
  written.map_revision = 42;
  written.vertexes = file->vertexes;
  written.lumps[3].version = 1;
  EXPECT_EQ(WriteBsp(written, {.version = 21, .l4d2_header = true, .compress = {}}), a.bytes);
}

TEST(BspLayout, HandAssembledFaceTexinfoAndDispinfoFields) {
  // dface_t (56 bytes): planenum u16 @0, side u8 @2, onNode u8 @3, firstedge i32 @4, numedges i16 @8,
  // texinfo i16 @10, dispinfo i16 @12, surfaceFogVolumeID i16 @14, styles[4] @16, lightofs @20,
  // area @24, mins[2] @28, size[2] @36, origFace @44, m_NumPrims @48, firstPrimID @50, smoothingGroups @52.
  Assembler face = HeaderWithOneLump(20, 7, 56, 1, false);
  face.U16(3), face.U8(1), face.U8(0), face.U32(5), face.U16(4), face.U16(2), face.U16(0xFFFF), face.U16(0xFFFF);
  face.U8(0), face.U8(255), face.U8(255), face.U8(255), face.U32(100), face.F32(16384), face.U32(1), face.U32(2);
  face.U32(9), face.U32(10), face.U32(77), face.U16(0x8001), face.U16(6), face.U32(0xABCD);
  Diagnostics diagnostics;
  std::optional<BspFile> file = ParseBsp(face.bytes, "face.bsp", diagnostics);
  ASSERT_TRUE(file);
  ASSERT_EQ(file->faces.size(), 1u);
  const BspFace& f = file->faces[0];
  EXPECT_EQ(f.side, 1);
  EXPECT_EQ(f.numedges, 0);  // neutralised: plane 3, texinfo 2 and surfedges 5+4 do not exist
  EXPECT_EQ(f.texinfo, -1);
  EXPECT_EQ(f.dispinfo, -1);
  EXPECT_EQ(f.lightofs, -1);  // neutralised too: lightofs 100 (read at @20) needs a lighting lump
  EXPECT_NE(diagnostics.ToString().find("face 0: lightofs 100: samples 25+110 (10 x 11 luxels x 1 styles x 1) are out of range (0 samples"),
            std::string::npos) << diagnostics.ToString();
  EXPECT_EQ(f.area, 16384.0f);
  EXPECT_EQ(f.lightmap_texture_size_in_luxels[1], 10);
  EXPECT_EQ(f.orig_face, 77);
  EXPECT_EQ(f.num_prims, 0x8001);
  EXPECT_EQ(f.first_prim_id, 6);
  EXPECT_EQ(f.smoothing_groups, 0xABCDu);
  EXPECT_NE(diagnostics.ToString().find("face 0: texinfo 2 is out of range (0 texinfo)"), std::string::npos) << diagnostics.ToString();

  // texinfo_t (72 bytes): textureVecs[2][4] @0, lightmapVecs[2][4] @32, flags @64, texdata @68.
  Assembler texinfo = HeaderWithOneLump(20, 6, 72, 0, false);
  for (int i = 0; i < 16; ++i) texinfo.F32(static_cast<float>(i));
  texinfo.U32(0x80), texinfo.U32(0xFFFFFFFF);
  diagnostics = Diagnostics();
  file = ParseBsp(texinfo.bytes, "texinfo.bsp", diagnostics);
  ASSERT_TRUE(file);
  ASSERT_EQ(file->texinfo.size(), 1u);
  EXPECT_EQ(file->texinfo[0].texture_vecs[1], glm::vec4(4, 5, 6, 7));
  EXPECT_EQ(file->texinfo[0].lightmap_vecs[0], glm::vec4(8, 9, 10, 11));
  EXPECT_EQ(file->texinfo[0].flags, 0x80);

  // ddispinfo_t (176 bytes): startPosition @0, m_iDispVertStart @12, m_iDispTriStart @16, power @20,
  // minTess @24, smoothingAngle @28, contents @32, m_iMapFace u16 @36 (+2 padding),
  // m_iLightmapAlphaStart @40, m_iLightmapSamplePositionStart @44, neighbours and m_AllowedVerts @48..175.
  Assembler disp = HeaderWithOneLump(20, 26, 176, 0, false);
  disp.F32(1), disp.F32(2), disp.F32(3), disp.U32(0), disp.U32(0), disp.U32(3), disp.U32(4), disp.F32(30), disp.U32(1);
  disp.U16(0), disp.U16(0), disp.U32(11), disp.U32(12);
  for (int i = 0; i < 128; ++i) disp.U8(static_cast<std::uint8_t>(i));
  diagnostics = Diagnostics();
  file = ParseBsp(disp.bytes, "disp.bsp", diagnostics);
  ASSERT_TRUE(file);
  ASSERT_EQ(file->dispinfo.size(), 1u);
  EXPECT_EQ(file->dispinfo[0].start_position, glm::vec3(1, 2, 3));
  EXPECT_EQ(file->dispinfo[0].power, 3);
  EXPECT_EQ(file->dispinfo[0].smoothing_angle, 30.0f);
  EXPECT_EQ(file->dispinfo[0].lightmap_alpha_start, 11);
  EXPECT_EQ(file->dispinfo[0].lightmap_sample_position_start, 12);
  EXPECT_EQ(file->dispinfo[0].neighbors[127], 127);
  BspFile written;
  written.map_revision = 42;
  written.dispinfo = file->dispinfo;
  EXPECT_EQ(WriteBsp(written), disp.bytes);
}

TEST(BspLayout, HandAssembledStaticPropsV10Source2013) {
  // Game lump: int lumpCount; dgamelump_t {int id; u16 flags; u16 version; int fileofs; int filelen}
  // with fileofs an offset in the file. sprp: int dictEntries; char name[128]...; int leafEntries;
  // u16 leaf...; int propEntries; StaticPropLump_t (SDK 2013 v10, 72 bytes): origin @0, angles @12,
  // m_PropType @24, m_FirstLeaf @26, m_LeafCount @28, m_Solid @30, (padding @31), m_Skin @32,
  // fade min/max @36/@40, m_LightingOrigin @44, m_flForcedFadeScale @56, DX levels @60/@62,
  // m_Flags (int) @64, m_nLightmapResolutionX/Y @68/@70.
  const std::uint32_t sprp = 4 + 128 + 4 + 2 + 4 + 72;
  Assembler a = HeaderWithOneLump(20, 35, 4 + 16 + sprp, 0, false);
  a.U32(1), a.U32(0x73707270), a.U16(0), a.U16(10), a.U32(1036 + 20), a.U32(sprp);
  a.U32(1);
  const std::string model = "models/a.mdl";
  for (std::size_t i = 0; i < 128; ++i) a.U8(i < model.size() ? static_cast<std::uint8_t>(model[i]) : 0);
  a.U32(1), a.U16(5);
  a.U32(1);
  a.F32(1), a.F32(2), a.F32(3), a.F32(0), a.F32(45), a.F32(0);
  a.U16(0), a.U16(0), a.U16(1), a.U8(6), a.U8(0), a.U32(3), a.F32(100), a.F32(200);
  a.F32(0), a.F32(0), a.F32(0), a.F32(1), a.U16(0), a.U16(0), a.U32(0x1234), a.U16(32), a.U16(16);
  Diagnostics diagnostics;
  const std::optional<BspFile> file = ParseBsp(a.bytes, "props.bsp", diagnostics);
  ASSERT_TRUE(file);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.ToString();
  const BspStaticProps& props = file->static_props;
  EXPECT_EQ(props.version, 10);
  EXPECT_EQ(props.v10_layout, StaticPropV10Layout::kSource2013);
  ASSERT_EQ(props.props.size(), 1u);
  EXPECT_EQ(props.props[0].model, "models/a.mdl");
  EXPECT_EQ(props.props[0].origin, glm::vec3(1, 2, 3));
  EXPECT_EQ(props.props[0].angles, glm::vec3(0, 45, 0));
  EXPECT_EQ(props.props[0].solid, 6);
  EXPECT_EQ(props.props[0].skin, 3);
  EXPECT_EQ(props.props[0].flags, 0x1234u);
  EXPECT_EQ(props.props[0].lightmap_resolution_x, 32);
  EXPECT_EQ(props.props[0].lightmap_resolution_y, 16);
  BspFile written;
  written.map_revision = 42;
  written.static_props = props;
  const std::vector<std::byte> out = WriteBsp(written);
  ASSERT_EQ(out.size(), a.bytes.size());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], a.bytes[i]) << "byte " << i;
}

// The tree and lighting records: the writer's bytes against buffers assembled from
// public/bspfile.h's fields, and hand-written bytes read back.
TEST(BspLayout, NodeLeafModelAndLeafFaceRecords) {
  BspFile f;
  f.nodes.push_back({7, {3, -5}, {-1, -2, -3}, {4, 5, 6}, 8, 9, 10});
  BspLeaf leaf;
  leaf.contents = 0x21, leaf.cluster = 2, leaf.area = 5, leaf.flags = 3;
  leaf.mins = {-8, -9, -10}, leaf.maxs = {11, 12, 13};
  leaf.firstleafface = 14, leaf.numleaffaces = 15, leaf.firstleafbrush = 16, leaf.numleafbrushes = 17, leaf.leaf_water_data_id = -1;
  f.leafs = {leaf};
  f.models.push_back({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, -2, 10, 11});
  f.leaf_faces = {0x1234, 7};
  const std::vector<std::byte> bytes = WriteBsp(f);
  // dnode_t: planenum, children[2], short mins[3], maxs[3], u16 firstface, numfaces, short area, 2 padding.
  Assembler node;
  node.U32(7), node.U32(3), node.U32(static_cast<std::uint32_t>(-5));
  for (const int v : {-1, -2, -3, 4, 5, 6}) node.U16(static_cast<std::uint16_t>(v));
  node.U16(8), node.U16(9), node.U16(10), node.Zeros(2);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpNodes), node.bytes);
  // dleaf_t: contents, cluster, area:9 (low bits) flags:7 = 5 | 3 << 9 = 0x0605, mins, maxs,
  // firstleafface, numleaffaces, firstleafbrush, numleafbrushes, leafWaterDataID, 2 padding.
  Assembler l;
  l.U32(0x21), l.U16(2), l.U16(0x0605);
  for (const int v : {-8, -9, -10, 11, 12, 13}) l.U16(static_cast<std::uint16_t>(v));
  l.U16(14), l.U16(15), l.U16(16), l.U16(17), l.U16(0xFFFF), l.Zeros(2);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLeafs), l.bytes);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafs, 2)), 1u);  // LUMP_LEAFS_VERSION
  // dmodel_t: mins, maxs, origin, headnode, firstface, numfaces.
  Assembler m;
  for (int v = 1; v <= 9; ++v) m.F32(static_cast<float>(v));
  m.U32(static_cast<std::uint32_t>(-2)), m.U32(10), m.U32(11);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpModels), m.bytes);
  Assembler lf;
  lf.U16(0x1234), lf.U16(7);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLeafFaces), lf.bytes);
}

TEST(BspLayout, LeafAreaIsTheLowNineBitsAndFlagsTheHighSeven) {
  BspFile f;
  f.leafs.resize(1);
  std::vector<std::byte> bytes = WriteBsp(f);
  const std::size_t at = test::GetU32(bytes, test::LumpField(kLumpLeafs, 0)) + 6;
  // A compiler's own bit-fields (GCC, like MSVC, allocates from the least significant bit on x86).
  struct Bits {
    std::int16_t area : 9;
    std::int16_t flags : 7;
  };
  const Bits bits{200, 42};  // signed fields: area up to 255, flags up to 63
  std::uint16_t packed = 0;
  std::memcpy(&packed, &bits, 2);
  EXPECT_EQ(packed, 200 | 42 << 9);
  bytes[at] = static_cast<std::byte>(packed & 0xFF), bytes[at + 1] = static_cast<std::byte>(packed >> 8);
  Diagnostics diagnostics;
  const std::optional<BspFile> read = ParseBsp(bytes, "leaf.bsp", diagnostics);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->leafs[0].area, 200);
  EXPECT_EQ(read->leafs[0].flags, 42);
}

TEST(BspLayout, VersionZeroLeafHasItsCubeAtByte30) {
  BspFile f;
  f.leaf_version = 0;
  BspLeaf leaf;
  leaf.leaf_water_data_id = 0x0102;
  BspCompressedLightCube cube;
  for (std::size_t i = 0; i < 6; ++i) cube.color[i] = {static_cast<std::uint8_t>(i), 0x80, 0xFF, static_cast<std::int8_t>(-static_cast<int>(i))};
  leaf.ambient = cube;
  f.leafs = {leaf};
  const std::vector<std::byte> bytes = WriteBsp(f);
  const std::vector<std::byte> record = test::LumpBytes(bytes, kLumpLeafs);
  ASSERT_EQ(record.size(), 56u);
  EXPECT_EQ(test::GetU32(bytes, test::LumpField(kLumpLeafs, 2)), 0u);
  EXPECT_EQ(record[28], std::byte{0x02});  // leafWaterDataID
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(record[30 + 4 * i], static_cast<std::byte>(i));
    EXPECT_EQ(record[31 + 4 * i], std::byte{0x80});
    EXPECT_EQ(record[32 + 4 * i], std::byte{0xFF});
    EXPECT_EQ(record[33 + 4 * i], static_cast<std::byte>(static_cast<std::uint8_t>(-static_cast<int>(i))));
  }
  EXPECT_EQ(record[54], std::byte{0});
  EXPECT_EQ(record[55], std::byte{0});
}

// dworldlight_t with every field distinct; CS:GO's version 1 inserts shadow_cast_offset at 36.
TEST(BspLayout, WorldLightRecordsInBothVersions) {
  BspWorldLight w;
  w.origin = {1, 2, 3}, w.intensity = {4, 5, 6}, w.normal = {7, 8, 9}, w.shadow_cast_offset = {10, 11, 12};
  w.cluster = 13, w.type = BspEmitType::kSkyAmbient, w.style = 14;
  w.stopdot = 15, w.stopdot2 = 16, w.exponent = 17, w.radius = 18, w.constant_attn = 19, w.linear_attn = 20, w.quadratic_attn = 21;
  w.flags = 22, w.texinfo = 23, w.owner = 24;
  for (const int version : {0, 1}) {
    BspFile f;
    f.ldr.worldlights = {w};
    f.lumps[kLumpWorldlights].version = version;
    Assembler a;
    for (int v = 1; v <= (version == 1 ? 12 : 9); ++v) a.F32(static_cast<float>(v));
    a.U32(13), a.U32(5), a.U32(14);
    for (int v = 15; v <= 21; ++v) a.F32(static_cast<float>(v));
    a.U32(22), a.U32(23), a.U32(24);
    ASSERT_EQ(a.bytes.size(), version == 1 ? 100u : 88u);
    EXPECT_EQ(test::LumpBytes(WriteBsp(f), kLumpWorldlights), a.bytes) << version;
  }
}

TEST(BspLayout, LightingSamplesAndLeafAmbientRecords) {
  BspFile f;
  f.leafs.resize(1);
  f.hdr.samples = {{1, 2, 3, -4}};
  f.ldr.leaf_ambient_index = {{2, 0x0304}};
  BspLeafAmbientLighting s;
  for (std::size_t i = 0; i < 6; ++i) s.cube.color[i] = {static_cast<std::uint8_t>(10 + i), 0, 0, 1};
  s.x = 0x41, s.y = 0x42, s.z = 0x43, s.pad = 0;
  f.ldr.leaf_ambient_lighting = {s, s};
  f.hdr.leaf_ambient_lighting = {s};  // no HDR index: the older 24-byte cube per leaf
  const std::vector<std::byte> bytes = WriteBsp(f);
  Assembler sample;
  sample.U8(1), sample.U8(2), sample.U8(3), sample.U8(0xFC);  // ColorRGBExp32: r, g, b, signed exponent
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLightingHdr), sample.bytes);
  Assembler index;  // dleafambientindex_t: ambientSampleCount, firstAmbientSample
  index.U16(2), index.U16(0x0304);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLeafAmbientIndex), index.bytes);
  Assembler cube;
  for (std::uint8_t i = 0; i < 6; ++i) cube.U8(static_cast<std::uint8_t>(10 + i)), cube.U8(0), cube.U8(0), cube.U8(1);
  Assembler lighting;  // dleafambientlighting_t: cube, x, y, z, pad
  for (int k = 0; k < 2; ++k) {
    lighting.bytes.insert(lighting.bytes.end(), cube.bytes.begin(), cube.bytes.end());
    lighting.U8(0x41), lighting.U8(0x42), lighting.U8(0x43), lighting.U8(0);
  }
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLeafAmbientLighting), lighting.bytes);
  EXPECT_EQ(test::LumpBytes(bytes, kLumpLeafAmbientLightingHdr), cube.bytes);
}

}  // namespace
}  // namespace p9
