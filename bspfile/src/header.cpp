// The header, the lump directory (with Left 4 Dead 2's field order detected), range and overlap
// checks, and LZMA lumps (bsplib.cpp's lump_t, SDK 2013's CompressLump/lzmaDecoder.h).
#include <algorithm>
#include <cstdint>

#include "bytes.h"
#include "context.h"
#include "lzma_codec.h"

namespace p9 {

std::string_view BspLumpName(int lump) {
  static constexpr std::string_view kNames[kBspLumpCount] = {
      "entities", "planes", "texdata", "vertexes", "visibility", "nodes", "texinfo", "faces", "lighting", "occlusion",
      "leafs", "faceids", "edges", "surfedges", "models", "worldlights", "leaffaces", "leafbrushes", "brushes",
      "brushsides", "areas", "areaportals", "unused0", "unused1", "unused2", "unused3", "dispinfo", "originalfaces",
      "physdisp", "physcollide", "vertnormals", "vertnormalindices", "disp_lightmap_alphas", "disp_verts",
      "disp_lightmap_sample_positions", "game_lump", "leafwaterdata", "primitives", "primverts", "primindices",
      "pakfile", "clipportalverts", "cubemaps", "texdata_string_data", "texdata_string_table", "overlays",
      "leafmindisttowater", "face_macro_texture_info", "disp_tris", "physcollidesurface", "wateroverlays",
      "leaf_ambient_index_hdr", "leaf_ambient_index", "lighting_hdr", "worldlights_hdr", "leaf_ambient_lighting_hdr",
      "leaf_ambient_lighting", "xzippakfile", "faces_hdr", "map_flags", "overlay_fades", "unnamed61", "unnamed62",
      "unnamed63"};
  return lump >= 0 && lump < kBspLumpCount ? kNames[lump] : std::string_view("unknown");
}

namespace bsp {
namespace {

constexpr std::uint32_t kIdent = 0x50534256u;  // "VBSP" little-endian (IDBSPHEADER)

struct Limit {
  int lump;
  std::size_t count;
  const char* macro;
};
// public/bspfile.h. MAX_MAP_DISP_TRIS there (512) is one displacement's triangles, so the lump
// limit is MAX_MAP_DISPINFO of them; MAX_MAP_DISP_VERTS is already per map.
constexpr Limit kLimits[] = {
    {kLumpPlanes, 65536, "MAX_MAP_PLANES"},          {kLumpTexdata, 2048, "MAX_MAP_TEXDATA"},
    {kLumpVertexes, 65536, "MAX_MAP_VERTS"},         {kLumpTexinfo, 12288, "MAX_MAP_TEXINFO"},
    {kLumpFaces, 65536, "MAX_MAP_FACES"},            {kLumpEdges, 256000, "MAX_MAP_EDGES"},
    {kLumpSurfedges, 512000, "MAX_MAP_SURFEDGES"},   {kLumpDispinfo, 2048, "MAX_MAP_DISPINFO"},
    {kLumpDispVerts, 2048 * 289, "MAX_MAP_DISP_VERTS"}, {kLumpDispTris, 2048 * 512, "MAX_MAP_DISPINFO * MAX_DISPTRIS"},
    {kLumpCubemaps, 1024, "MAX_MAP_CUBEMAPSAMPLES"}, {kLumpTexdataStringData, 256000, "MAX_MAP_TEXDATA_STRING_DATA"},
    {kLumpTexdataStringTable, 65536, "MAX_MAP_TEXDATA_STRING_TABLE"}, {kLumpEntities, 8192, "MAX_MAP_ENTITIES"},
    {kLumpNodes, 65536, "MAX_MAP_NODES"},            {kLumpLeafs, 65536, "MAX_MAP_LEAFS"},
    {kLumpLeafFaces, 65536, "MAX_MAP_LEAFFACES"},    {kLumpModels, 1024, "MAX_MAP_MODELS"},
    {kLumpFacesHdr, 65536, "MAX_MAP_FACES"},         {kLumpWorldlights, 8192, "MAX_MAP_WORLDLIGHTS"},
    {kLumpWorldlightsHdr, 8192, "MAX_MAP_WORLDLIGHTS"},
    // MAX_MAP_LIGHTING (0x1000000) is in bytes: 4-byte ColorRGBExp32 samples.
    {kLumpLighting, 0x1000000 / 4, "MAX_MAP_LIGHTING / 4"}, {kLumpLightingHdr, 0x1000000 / 4, "MAX_MAP_LIGHTING / 4"},
};

const Limit* FindLimit(int lump) {
  for (const Limit& limit : kLimits)
    if (limit.lump == lump) return &limit;
  return nullptr;
}

struct RawLump {
  std::int64_t offset, length;
  std::int32_t version;
  std::uint32_t four_cc;
};

RawLump ReadEntry(const ByteReader& in, int lump, bool l4d2) {
  const std::size_t at = 8 + static_cast<std::size_t>(lump) * 16;
  if (l4d2) return {in.I32(at + 4), in.I32(at + 8), in.I32(at), in.U32(at + 12)};
  return {in.I32(at), in.I32(at + 4), in.I32(at + 8), in.U32(at + 12)};
}

// A non-empty lump must start after the header and end inside the file.
bool InRange(const RawLump& lump, std::size_t file_size) {
  if (lump.length == 0) return true;
  return lump.length > 0 && lump.offset >= static_cast<std::int64_t>(kBspHeaderSize) &&
         lump.offset + lump.length <= static_cast<std::int64_t>(file_size);
}

int CountOutOfRange(const ByteReader& in, bool l4d2) {
  int bad = 0;
  for (int i = 0; i < kBspLumpCount; ++i) bad += InRange(ReadEntry(in, i, l4d2), in.Size()) ? 0 : 1;
  return bad;
}

std::string Range(const RawLump& lump) {
  return "offset " + std::to_string(lump.offset) + " length " + std::to_string(lump.length);
}

void CheckOverlaps(const ParseContext& context) {
  const auto& info = context.file.lumps;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < info.size(); ++i)
    if (!context.lumps[i].empty() || info[i].compressed) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return info[a].offset < info[b].offset; });
  // Compared with the lump reaching furthest so far, so one long lump over several is seen.
  std::size_t reach = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const BspLumpInfo& a = info[order[reach]];
    const BspLumpInfo& b = info[order[k]];
    const std::int64_t a_end = std::int64_t{a.offset} + a.length, b_end = std::int64_t{b.offset} + b.length;
    if (a_end > b.offset)
      context.Warning(static_cast<int>(order[k]), "bytes " + std::to_string(b.offset) + ".." + std::to_string(b_end) + " overlap " +
                                                      ParseContext::Where(static_cast<int>(order[reach])) + " (bytes " +
                                                      std::to_string(a.offset) + ".." + std::to_string(a_end) + "); both are read");
    if (b_end > a_end) reach = k;
  }
}

}  // namespace

std::size_t LumpLimit(int lump) {
  const Limit* limit = FindLimit(lump);
  return limit ? limit->count : 0;
}

std::size_t RecordCount(const ParseContext& context, int lump, std::size_t record_size, const char* record_name) {
  const std::size_t bytes = context.lumps[static_cast<std::size_t>(lump)].size();
  if (bytes % record_size != 0)
    context.Error(lump, "length " + std::to_string(bytes) + " is not a multiple of the " + std::to_string(record_size) + "-byte " +
                            record_name + "; the last " + std::to_string(bytes % record_size) + " bytes are dropped");
  std::size_t count = bytes / record_size;
  if (const Limit* limit = FindLimit(lump); limit && count > limit->count) {
    context.Error(lump, std::to_string(count) + " " + record_name + " records are over Source's limit of " +
                            std::to_string(limit->count) + " (" + limit->macro + "); the rest are dropped");
    count = limit->count;
  }
  return count;
}

bool ReadHeader(ParseContext& context, std::span<const std::byte> data) {
  const ByteReader in(data);
  if (!in.Has(0, 4) || in.U32(0) != kIdent) {
    context.FileError("not a Source BSP (the file does not start with \"VBSP\")");
    return false;
  }
  if (!in.Has(0, kBspHeaderSize)) {
    context.FileError("truncated header: " + std::to_string(data.size()) + " bytes, the header is " + std::to_string(kBspHeaderSize));
    return false;
  }
  const std::int32_t version = in.I32(4);
  if (version < kBspMinVersion || version > kBspMaxVersion) {
    context.FileError("unsupported BSP version " + std::to_string(version) + " (19, 20 and 21 are read)");
    return false;
  }
  BspFile& file = context.file;
  file.version = version;
  file.map_revision = in.I32(kBspHeaderSize - 4);
  // Left 4 Dead 2 (version 21) moved lump_t::version first. Real directories have every
  // non-empty lump after the header and inside the file; read with the wrong order, the
  // standard fields of an L4D2 lump give an offset equal to its version (0 or 1). The order with
  // fewer lumps out of range wins; a tie keeps the standard order.
  file.l4d2_header = version == 21 && CountOutOfRange(in, true) < CountOutOfRange(in, false);
  for (int i = 0; i < kBspLumpCount; ++i) {
    const RawLump raw = ReadEntry(in, i, file.l4d2_header);
    BspLumpInfo& info = file.lumps[static_cast<std::size_t>(i)];
    info.offset = static_cast<std::int32_t>(raw.offset);
    info.length = static_cast<std::int32_t>(raw.length);
    info.version = raw.version;
    info.four_cc = raw.four_cc;
  }
  return true;
}

void LoadLumps(ParseContext& context, std::span<const std::byte> data) {
  const ByteReader in(data);
  for (int i = 0; i < kBspLumpCount; ++i) {
    BspLumpInfo& info = context.file.lumps[static_cast<std::size_t>(i)];
    const RawLump raw{info.offset, info.length, info.version, info.four_cc};
    if (raw.length == 0) continue;
    if (!InRange(raw, data.size())) {
      const char* why = raw.length < 0 ? "has a negative length"
                        : raw.offset < static_cast<std::int64_t>(kBspHeaderSize) ? "starts inside the header"
                                                                                 : "runs past the end of the file";
      context.Error(i, Range(raw) + " " + why + " (" + std::to_string(data.size()) + " bytes); the lump is dropped");
      continue;
    }
    const auto bytes = in.Bytes(static_cast<std::size_t>(raw.offset), static_cast<std::size_t>(raw.length));
    // The game lump is never compressed as a whole: its entries are (gamelump.cpp).
    if (i != kLumpGameLump && IsValveLzma(bytes)) {
      info.compressed = true;
      std::string error;
      std::optional<std::vector<std::byte>> decoded = DecodeValveLzma(bytes, error);
      if (!decoded) {
        context.Error(i, "LZMA: " + error + "; the lump is dropped");
        continue;
      }
      if (info.four_cc != 0 && info.four_cc != decoded->size())
        context.Warning(i, "lump_t uncompressed size " + std::to_string(info.four_cc) + " differs from the LZMA header's actualSize " +
                               std::to_string(decoded->size()));
      context.lumps[static_cast<std::size_t>(i)] = std::move(*decoded);
      continue;
    }
    context.lumps[static_cast<std::size_t>(i)].assign(bytes.begin(), bytes.end());
  }
  CheckOverlaps(context);
}

}  // namespace bsp
}  // namespace p9
