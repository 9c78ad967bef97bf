// Compiled Source maps (.bsp, versions 19-21): the lump directory, LZMA-compressed lumps and the
// lumps a renderer needs, decoded into plain structs and checked (Source: public/bspfile.h,
// public/gamebspfile.h, utils/common/bsplib.cpp). Layouts, the L4D2 header rule, the LZMA format
// and every error: docs/bspfile.md.
//
// The element structs mirror the file's records field for field (Source's names in snake case)
// so a file read and written again keeps its bytes; sizes are those of Source SDK 2013
// public/bspfile.h compiled for x86 (checked in src/layout.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/ext/vector_int3.hpp>

#include "tier1/diagnostic.h"

namespace p9 {

inline constexpr int kBspLumpCount = 64;          // HEADER_LUMPS
inline constexpr std::size_t kBspHeaderSize = 1036;  // ident, version, 64 x lump_t (16), mapRevision
inline constexpr int kBspMinVersion = 19;
inline constexpr int kBspMaxVersion = 21;

// The lumps this library decodes (bspfile.h's LUMP_* numbers).
enum BspLump : int {
  kLumpEntities = 0,
  kLumpPlanes = 1,
  kLumpTexdata = 2,
  kLumpVertexes = 3,
  kLumpNodes = 5,
  kLumpTexinfo = 6,
  kLumpFaces = 7,
  kLumpLighting = 8,
  kLumpLeafs = 10,
  kLumpEdges = 12,
  kLumpSurfedges = 13,
  kLumpModels = 14,
  kLumpWorldlights = 15,
  kLumpLeafFaces = 16,
  kLumpDispinfo = 26,
  kLumpDispVerts = 33,
  kLumpGameLump = 35,
  kLumpPakfile = 40,
  kLumpCubemaps = 42,
  kLumpTexdataStringData = 43,
  kLumpTexdataStringTable = 44,
  kLumpDispTris = 48,
  kLumpLeafAmbientIndexHdr = 51,
  kLumpLeafAmbientIndex = 52,
  kLumpLightingHdr = 53,
  kLumpWorldlightsHdr = 54,
  kLumpLeafAmbientLightingHdr = 55,
  kLumpLeafAmbientLighting = 56,
  kLumpFacesHdr = 58,
};

// bspfile.h's name for a lump without the LUMP_ prefix, lower case ("faces", "unused0"...).
std::string_view BspLumpName(int lump);

// texinfo_t::flags bits (public/bspflags.h) that decide whether a face is drawn.
inline constexpr std::int32_t kSurfSky2D = 0x2;
inline constexpr std::int32_t kSurfSky = 0x4;
inline constexpr std::int32_t kSurfNoDraw = 0x80;
inline constexpr std::int32_t kSurfHint = 0x100;
inline constexpr std::int32_t kSurfSkip = 0x200;
inline constexpr std::int32_t kSurfNoLight = 0x400;
inline constexpr std::int32_t kSurfBumpLight = 0x800;  // 4 lightmaps per style: flat, then the 3 bump-basis ones

// One entry of the lump directory as the file gave it (lump_t), after order detection.
struct BspLumpInfo {
  std::int32_t offset = 0;   // fileofs
  std::int32_t length = 0;   // filelen (compressed length when compressed)
  std::int32_t version = 0;
  std::uint32_t four_cc = 0;  // fourCC; SDK 2013 stores the uncompressed size there
  bool compressed = false;    // the lump starts with Source's lzma_header_t
};

struct BspEntity {
  std::vector<std::pair<std::string, std::string>> keys;  // in file order, duplicates kept
  // The first value of `key` (ASCII case-insensitive), empty when absent.
  std::string_view Get(std::string_view key) const;
};

struct BspPlane {  // dplane_t, 20 bytes
  glm::vec3 normal{0.0f};
  float dist = 0.0f;
  std::int32_t type = 0;
};

struct BspTexdata {  // dtexdata_t, 32 bytes
  glm::vec3 reflectivity{0.0f};
  std::int32_t name_string_table_id = 0;
  std::int32_t width = 0, height = 0;
  std::int32_t view_width = 0, view_height = 0;
  std::string material;  // resolved through the string table (not stored in the record)
};

struct BspTexinfo {  // texinfo_t, 72 bytes
  // textureVecsTexelsPerWorldUnits[s/t] = (x, y, z, offset): u = dot(p, xyz) + w, in texels.
  std::array<glm::vec4, 2> texture_vecs{};
  std::array<glm::vec4, 2> lightmap_vecs{};
  std::int32_t flags = 0;
  std::int32_t texdata = -1;
};

struct BspFace {  // dface_t, 56 bytes (the same in versions 19, 20 and 21)
  std::uint16_t planenum = 0;
  std::uint8_t side = 0;  // 1: the face looks along -plane.normal
  std::uint8_t on_node = 0;
  std::int32_t firstedge = 0;
  std::int16_t numedges = 0;
  std::int16_t texinfo = -1;
  std::int16_t dispinfo = -1;
  std::int16_t surface_fog_volume_id = -1;
  std::array<std::uint8_t, 4> styles{};
  std::int32_t lightofs = -1;
  float area = 0.0f;
  std::array<std::int32_t, 2> lightmap_texture_mins_in_luxels{};
  std::array<std::int32_t, 2> lightmap_texture_size_in_luxels{};
  std::int32_t orig_face = 0;
  std::uint16_t num_prims = 0;  // top bit: dynamic shadows disabled
  std::uint16_t first_prim_id = 0;
  std::uint32_t smoothing_groups = 0;
};

struct BspEdge {  // dedge_t, 4 bytes
  std::array<std::uint16_t, 2> v{};
};

struct BspDispInfo {  // ddispinfo_t, 176 bytes
  glm::vec3 start_position{0.0f};
  std::int32_t disp_vert_start = 0;  // m_iDispVertStart
  std::int32_t disp_tri_start = 0;   // m_iDispTriStart
  std::int32_t power = 0;
  std::int32_t min_tess = 0;
  float smoothing_angle = 0.0f;
  std::int32_t contents = 0;
  std::uint16_t map_face = 0;  // m_iMapFace
  std::int32_t lightmap_alpha_start = 0;
  std::int32_t lightmap_sample_position_start = 0;
  // m_EdgeNeighbors[4], m_CornerNeighbors[4], m_AllowedVerts[10]: bytes 48..175, kept as read.
  std::array<std::uint8_t, 128> neighbors{};

  int VertsPerSide() const { return (1 << power) + 1; }
  int VertCount() const { return VertsPerSide() * VertsPerSide(); }  // NUM_DISP_POWER_VERTS
  int TriCount() const { return 2 * (1 << power) * (1 << power); }   // NUM_DISP_POWER_TRIS
};

struct BspDispVert {  // CDispVert, 20 bytes
  glm::vec3 vec{0.0f};  // m_vVector: unit direction
  float dist = 0.0f;
  float alpha = 0.0f;
};

struct BspDispTri {  // CDispTri, 2 bytes
  std::uint16_t tags = 0;
};

struct BspCubemap {  // dcubemapsample_t, 16 bytes (int origin[3]; unsigned char size; 3 padding)
  glm::ivec3 origin{0};
  int size = 0;  // 0: default; otherwise the faces are 1 << (size - 1) pixels
  // Face size in pixels: 32 (Source's default) for size 0, else 1 << (size - 1). ParseBsp turns a
  // size over 15 into 0; a size it cannot shift (over 31, undefined behaviour) also gives 32 here.
  int Pixels() const { return size <= 0 || size > 31 ? 32 : 1 << (size - 1); }
};

// ColorRGBExp32 (public/bspfile.h): linear = byte * 2^exponent / 255 (TexLightToLinear).
struct BspColorRGBExp32 {
  std::uint8_t r = 0, g = 0, b = 0;
  std::int8_t exponent = 0;
  glm::vec3 Linear() const;
};

struct BspCompressedLightCube {  // CompressedLightCube, 24 bytes: +X -X +Y -Y +Z -Z
  std::array<BspColorRGBExp32, 6> color{};
};

struct BspModel {  // dmodel_t, 48 bytes: model 0 is the world, model N is a brush entity's "*N"
  glm::vec3 mins{0.0f}, maxs{0.0f};
  glm::vec3 origin{0.0f};  // unused by VBSP (the entity's own origin key places it)
  std::int32_t headnode = 0;
  std::int32_t firstface = 0, numfaces = 0;
};

struct BspNode {  // dnode_t, 32 bytes
  std::int32_t planenum = 0;
  std::array<std::int32_t, 2> children{};  // >= 0: a node; < 0: leaf -(child + 1)
  std::array<std::int16_t, 3> mins{}, maxs{};
  std::uint16_t firstface = 0, numfaces = 0;
  std::int16_t area = 0;
};

struct BspLeaf {  // dleaf_t: 32 bytes (lump version 1), 56 with the inline ambient cube (version 0, BSP 19)
  std::int32_t contents = 0;
  std::int16_t cluster = -1;
  std::int16_t area = 0;   // 9 bits
  std::int16_t flags = 0;  // 7 bits
  std::array<std::int16_t, 3> mins{}, maxs{};
  std::uint16_t firstleafface = 0, numleaffaces = 0;
  std::uint16_t firstleafbrush = 0, numleafbrushes = 0;
  std::int16_t leaf_water_data_id = -1;
  std::optional<BspCompressedLightCube> ambient;  // version 0 leaves carry their cube inline
};

struct BspLeafAmbientIndex {  // dleafambientindex_t, 4 bytes
  std::uint16_t ambient_sample_count = 0;
  std::uint16_t first_ambient_sample = 0;
};

struct BspLeafAmbientLighting {  // dleafambientlighting_t, 28 bytes
  BspCompressedLightCube cube;
  std::uint8_t x = 0, y = 0, z = 0;  // position in the leaf's bounds, 0..255 of mins..maxs
  std::uint8_t pad = 0;
};

enum class BspEmitType : std::int32_t {  // emittype_t
  kSurface = 0, kPoint = 1, kSpotlight = 2, kSkylight = 3, kQuakeLight = 4, kSkyAmbient = 5,
};

struct BspWorldLight {  // dworldlight_t, 88 bytes (100 with CS:GO's shadow_cast_offset, lump version 1)
  glm::vec3 origin{0.0f};
  glm::vec3 intensity{0.0f};  // linear, already scaled by VRAD
  glm::vec3 normal{0.0f};     // spot and sky lights: the direction the light shines
  glm::vec3 shadow_cast_offset{0.0f};  // CS:GO's lump version 1 only (kept for the rewrite)
  std::int32_t cluster = 0;
  BspEmitType type = BspEmitType::kPoint;
  std::int32_t style = 0;
  float stopdot = 0.0f, stopdot2 = 0.0f;  // spot: cos(inner), cos(outer)
  float exponent = 0.0f;
  float radius = 0.0f;  // 0: unbounded
  float constant_attn = 0.0f, linear_attn = 0.0f, quadratic_attn = 0.0f;
  std::int32_t flags = 0;
  std::int32_t texinfo = 0;
  std::int32_t owner = 0;
};

// The lighting lumps of one kind (LDR: lumps 8, 7, 15, 52, 56; HDR: 53, 58, 54, 51, 55).
struct BspLighting {
  std::vector<BspColorRGBExp32> samples;  // LUMP_LIGHTING(_HDR): a face's lightofs / 4 is its first luxel
  std::vector<BspFace> faces;             // LUMP_FACES_HDR (HDR only; empty: the LDR faces apply)
  std::vector<BspWorldLight> worldlights;  // 88-byte records; 100 when lumps[15 or 54].version is 1
  // One per leaf (BSP 20+). ambient_sample_count 0: first_ambient_sample is a leaf whose samples
  // this (solid) leaf borrows (VRAD's NearestNeighborWithLight).
  std::vector<BspLeafAmbientIndex> leaf_ambient_index;
  // Indexed by leaf_ambient_index. With no index lump (older version-20 maps, bsplib's
  // LoadLeafAmbientLighting) the lump holds one 24-byte CompressedLightCube per leaf: read here one
  // per leaf with x = y = z = 0, and written back in that layout while leaf_ambient_index is empty.
  std::vector<BspLeafAmbientLighting> leaf_ambient_lighting;
  bool Empty() const { return samples.empty() && worldlights.empty() && leaf_ambient_lighting.empty(); }
};

// One entry of the game lump (dgamelump_t) with its data decompressed.
struct BspGameLump {
  std::uint32_t id = 0;  // GAMELUMP_MAKE_CODE: 'sprp' is 0x73707270
  std::uint16_t flags = 0;
  std::uint16_t version = 0;
  std::vector<std::byte> data;
};

inline constexpr std::uint32_t kGameLumpStaticProps = 0x73707270;  // 'sprp'

struct BspStaticProp {  // StaticPropLump_t, the fields of every version 4..11 (absent ones keep the default)
  glm::vec3 origin{0.0f};
  glm::vec3 angles{0.0f};  // pitch, yaw, roll in degrees
  std::uint16_t prop_type = 0;  // index into BspStaticProps::models
  std::string model;            // models[prop_type]
  std::uint16_t first_leaf = 0, leaf_count = 0;
  std::uint8_t solid = 0;
  std::uint32_t flags = 0;  // 8 bits before version 10 (and in CS:GO's v10), 32 bits in Source 2013's v10
  std::int32_t skin = 0;
  float fade_min_dist = 0.0f, fade_max_dist = 0.0f;
  glm::vec3 lighting_origin{0.0f};
  float forced_fade_scale = 1.0f;                        // v5+
  std::uint16_t min_dx_level = 0, max_dx_level = 0;      // v6, v7, Source 2013's v10
  std::array<std::uint8_t, 4> cpu_gpu_levels{};          // v8+ (not Source 2013's v10): min/max CPU, min/max GPU
  std::array<std::uint8_t, 4> diffuse_modulation{255, 255, 255, 255};  // v7+ (not Source 2013's v10)
  bool disable_x360 = false;                             // v9, CS:GO's v10
  std::uint32_t flags_ex = 0;                            // CS:GO's v10, v11
  std::uint16_t lightmap_resolution_x = 0, lightmap_resolution_y = 0;  // Source 2013's v10
  float uniform_scale = 1.0f;                            // v11
};

// Which of the two 76/72-byte layouts numbered 10 (docs/bspfile.md, "Static props").
enum class StaticPropV10Layout { kSource2013, kCsgo };

struct BspStaticProps {
  int version = 0;  // the sprp game lump's version; 0: the map has no sprp game lump
  StaticPropV10Layout v10_layout = StaticPropV10Layout::kSource2013;
  std::vector<std::string> models;  // StaticPropDictLump_t (128-byte names)
  std::vector<std::uint16_t> leaves;  // StaticPropLeafLump_t
  std::vector<BspStaticProp> props;
};

struct BspFile {
  int version = 20;
  std::int32_t map_revision = 0;
  bool l4d2_header = false;  // the directory was in Left 4 Dead 2's {version, fileofs, filelen, fourCC} order
  std::array<BspLumpInfo, kBspLumpCount> lumps{};  // as read; the writer takes only `version` from it

  std::vector<BspEntity> entities;
  std::vector<BspPlane> planes;
  std::vector<BspTexdata> texdata;
  std::vector<glm::vec3> vertexes;
  std::vector<BspTexinfo> texinfo;
  std::vector<BspFace> faces;
  std::vector<BspEdge> edges;
  std::vector<BspModel> models;
  std::vector<BspNode> nodes;
  std::vector<BspLeaf> leafs;
  // LUMP_LEAFS' version, which picks the layout (bsplib's LoadLeafs): 0: 56-byte leaves with an
  // inline ambient cube, 1: 32 bytes. The writer writes lump 10 with this version, not lumps[10].
  int leaf_version = 1;
  std::vector<std::uint16_t> leaf_faces;  // LUMP_LEAFFACES
  BspLighting ldr, hdr;
  std::vector<std::int32_t> surfedges;  // > 0: edge v[0] -> v[1]; < 0: edge -n reversed
  std::vector<BspDispInfo> dispinfo;
  std::vector<BspDispVert> disp_verts;
  std::vector<BspDispTri> disp_tris;
  std::vector<BspCubemap> cubemaps;
  std::string texdata_string_data;            // NUL-separated material names, as stored
  std::vector<std::int32_t> texdata_string_table;  // byte offsets into texdata_string_data
  std::vector<BspGameLump> game_lumps;        // every game lump except sprp, which is `static_props`
  BspStaticProps static_props;
  std::vector<std::byte> pakfile;             // a zip archive, raw
  // Every other non-empty lump, decompressed and undecoded, so a write keeps it (also a decoded
  // lump in a layout the reader does not know, e.g. leaves of version 2; a lump here is written
  // from here).
  std::vector<std::pair<int, std::vector<std::byte>>> other_lumps;
};

// Reads a whole map from memory. Problems are diagnostics naming `name`, the lump (number and
// name) and the element; an element that breaks a rule is dropped or neutralised (see
// docs/bspfile.md) and the rest is kept. nullopt only when the file is unusable (not a VBSP,
// an unsupported version, a truncated header).
[[nodiscard]] std::optional<BspFile> ParseBsp(std::span<const std::byte> data, const std::string& name,
                                              Diagnostics& diagnostics);
// ParseBsp on a file's bytes; a file that cannot be read is an error naming the path.
[[nodiscard]] std::optional<BspFile> ReadBspFile(const std::filesystem::path& path, Diagnostics& diagnostics);

struct BspWriteOptions {
  int version = 20;            // 19, 20 or 21 (written as given; the reader accepts only these)
  bool l4d2_header = false;    // write lump_t as {version, fileofs, filelen, fourCC} (Left 4 Dead 2)
  std::set<int> compress;      // lumps to LZMA-compress; kLumpGameLump compresses each game lump
  // A lump (or game lump) the LZMA encoder fails on is stored uncompressed, which every reader
  // accepts, with a warning here naming `name` and the lump.
  Diagnostics* diagnostics = nullptr;
  std::string name = "map.bsp";
};

// Writes `file` as a .bsp: the header, then the lumps in number order, each 4-byte aligned
// (bsplib's LUMP_ALIGNMENT). The string lumps are written from texdata_string_data/table as
// they are (BuildTexdataStrings fills them from the texdata materials).
std::vector<std::byte> WriteBsp(const BspFile& file, const BspWriteOptions& options = {});

// The leaf containing `point`: dnode_t planes walked from node 0 (front: dot >= dist), as the
// engine's CM_PointLeafnum. -1 when the map has no nodes or an index is out of range.
int FindLeaf(const BspFile& file, const glm::vec3& point);

// The ambient cube at `point` in its leaf from `lighting` (the HDR or LDR lumps): the sample of
// the leaf nearest `point` (BSP 20+; a sample sits at mins + (maxs - mins) * x / 255 per axis; a
// leaf with no samples uses the leaf its index names), or the leaf's only cube (lump 56 one cube
// per leaf without an index, or the version 0 leaf's inline cube when `lighting` has neither).
// nullopt when the map stores none for that leaf.
std::optional<BspCompressedLightCube> LeafAmbientCube(const BspFile& file, const BspLighting& lighting, int leaf, const glm::vec3& point);

// What Source reconstructs from the same samples (vrad's Mod_LeafAmbientColorAtPos, which the
// engine shares): every sample of the leaf weighted by 1 / (squared distance + 1), per side
// (+X -X +Y -Y +Z -Z), in Linear() units. VRAD drops the samples this blend predicts, so the
// nearest sample alone can be far off. nullopt where LeafAmbientCube is, and for a point that is
// not finite.
std::optional<std::array<glm::vec3, 6>> LeafAmbientBlend(const BspFile& file, const BspLighting& lighting, int leaf, const glm::vec3& point);

// Rebuilds texdata_string_data and texdata_string_table from each texdata's `material` (one
// entry per distinct name, in first-use order) and points name_string_table_id at them.
void BuildTexdataStrings(BspFile& file);

}  // namespace p9
