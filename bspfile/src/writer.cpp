// WriteBsp: the same layouts ParseBsp reads (public/bspfile.h), for tests and fuzz seeds.
#include <algorithm>

#include "bytes.h"
#include "layout.h"
#include "lzma_codec.h"
#include "records.h"
#include "staticprops.h"
#include "tier1/keyvalues.h"

namespace p9 {
namespace {

using bsp::ByteWriter;

void WriteEntities(const BspFile& f, ByteWriter& out) {
  if (f.entities.empty()) return;
  std::string text;
  for (const BspEntity& e : f.entities) {
    text += "{\n";
    for (const auto& [key, value] : e.keys) text += "\"" + key + "\" \"" + value + "\"\n";
    text += "}\n";
  }
  out.Append(std::as_bytes(std::span(text)));
  out.U8(0);  // the lump is NUL-terminated
}

void WriteFace(const BspFace& f, ByteWriter& out) {
  out.U16(f.planenum), out.U8(f.side), out.U8(f.on_node);
  out.I32(f.firstedge), out.I16(f.numedges), out.I16(f.texinfo), out.I16(f.dispinfo), out.I16(f.surface_fog_volume_id);
  for (const std::uint8_t s : f.styles) out.U8(s);
  out.I32(f.lightofs), out.F32(f.area);
  for (const std::int32_t v : f.lightmap_texture_mins_in_luxels) out.I32(v);
  for (const std::int32_t v : f.lightmap_texture_size_in_luxels) out.I32(v);
  out.I32(f.orig_face), out.U16(f.num_prims), out.U16(f.first_prim_id), out.U32(f.smoothing_groups);
}

void WriteDispInfo(const BspDispInfo& d, ByteWriter& out) {
  out.Vec3(d.start_position);
  out.I32(d.disp_vert_start), out.I32(d.disp_tri_start), out.I32(d.power), out.I32(d.min_tess);
  out.F32(d.smoothing_angle), out.I32(d.contents);
  out.U16(d.map_face), out.Zeros(2);
  out.I32(d.lightmap_alpha_start), out.I32(d.lightmap_sample_position_start);
  for (const std::uint8_t b : d.neighbors) out.U8(b);
}

const std::vector<std::byte>* RawLump(const BspFile& f, int lump) {
  for (const auto& [index, bytes] : f.other_lumps)
    if (index == lump) return &bytes;
  return nullptr;
}

// Every lump but the game lump, uncompressed; a lump in other_lumps is written from there.
std::vector<std::byte> EncodeLump(const BspFile& f, int lump) {
  ByteWriter out;
  if (const std::vector<std::byte>* raw = RawLump(f, lump)) {
    out.Append(*raw);
    return std::move(out.Bytes());
  }
  if (bsp::EncodeTreeLump(f, lump, out) || bsp::EncodeLightingLump(f, lump, out)) return std::move(out.Bytes());
  switch (lump) {
    case kLumpEntities: WriteEntities(f, out); break;
    case kLumpPlanes: for (const BspPlane& p : f.planes) out.Vec3(p.normal), out.F32(p.dist), out.I32(p.type); break;
    case kLumpTexdata:
      for (const BspTexdata& t : f.texdata)
        out.Vec3(t.reflectivity), out.I32(t.name_string_table_id), out.I32(t.width), out.I32(t.height), out.I32(t.view_width), out.I32(t.view_height);
      break;
    case kLumpVertexes: for (const glm::vec3& v : f.vertexes) out.Vec3(v); break;
    case kLumpTexinfo:
      for (const BspTexinfo& t : f.texinfo) {
        for (const glm::vec4& v : t.texture_vecs) out.Vec4(v);
        for (const glm::vec4& v : t.lightmap_vecs) out.Vec4(v);
        out.I32(t.flags), out.I32(t.texdata);
      }
      break;
    case kLumpFaces: for (const BspFace& face : f.faces) WriteFace(face, out); break;
    case kLumpFacesHdr: for (const BspFace& face : f.hdr.faces) WriteFace(face, out); break;
    case kLumpEdges: for (const BspEdge& e : f.edges) out.U16(e.v[0]), out.U16(e.v[1]); break;
    case kLumpSurfedges: for (const std::int32_t s : f.surfedges) out.I32(s); break;
    case kLumpDispinfo: for (const BspDispInfo& d : f.dispinfo) WriteDispInfo(d, out); break;
    case kLumpDispVerts: for (const BspDispVert& v : f.disp_verts) out.Vec3(v.vec), out.F32(v.dist), out.F32(v.alpha); break;
    case kLumpDispTris: for (const BspDispTri& t : f.disp_tris) out.U16(t.tags); break;
    case kLumpCubemaps:
      for (const BspCubemap& c : f.cubemaps)
        out.I32(c.origin.x), out.I32(c.origin.y), out.I32(c.origin.z), out.U8(static_cast<std::uint8_t>(c.size)), out.Zeros(3);
      break;
    case kLumpTexdataStringData: out.Append(std::as_bytes(std::span(f.texdata_string_data))); break;
    case kLumpTexdataStringTable: for (const std::int32_t o : f.texdata_string_table) out.I32(o); break;
    case kLumpPakfile: out.Append(f.pakfile); break;
    default: break;
  }
  return std::move(out.Bytes());
}

// `data` LZMA-compressed when `compress` is set and the encoder succeeds; otherwise nullopt and the
// data is stored as it is (an uncompressed lump is always valid; a failed encode is not data).
std::optional<std::vector<std::byte>> Compressed(bool compress, std::span<const std::byte> data, const BspWriteOptions& options,
                                                 int lump, const std::string& what) {
  if (!compress) return std::nullopt;
  std::string error;
  std::optional<std::vector<std::byte>> packed = bsp::EncodeValveLzma(data, error);
  if (!packed && options.diagnostics)
    options.diagnostics->Warning({options.name, 0, 0}, "lump " + std::to_string(lump) + " (" + std::string(BspLumpName(lump)) + ")" +
                                                           what + ": " + error + "; stored uncompressed");
  return packed;
}

// The game lump placed at `offset` in the file (its entries' fileofs are file offsets).
std::vector<std::byte> EncodeGameLump(const BspFile& f, std::size_t offset, bool compress, const BspWriteOptions& options) {
  std::vector<BspGameLump> entries;
  if (f.static_props.version != 0 && bsp::CanEncodeStaticProps(f.static_props))
    entries.push_back({kGameLumpStaticProps, 0, static_cast<std::uint16_t>(f.static_props.version), bsp::EncodeStaticProps(f.static_props)});
  entries.insert(entries.end(), f.game_lumps.begin(), f.game_lumps.end());
  if (entries.empty()) return {};
  const std::size_t directory = 4 + (entries.size() + (compress ? 1 : 0)) * bsp::kGameLumpEntrySize;
  ByteWriter head, body;
  head.I32(static_cast<std::int32_t>(entries.size() + (compress ? 1 : 0)));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const BspGameLump& e = entries[i];
    std::optional<std::vector<std::byte>> packed = Compressed(compress, e.data, options, kLumpGameLump, " game lump " + std::to_string(i));
    const std::vector<std::byte>& stored = packed ? *packed : e.data;
    head.U32(e.id), head.U16(static_cast<std::uint16_t>(e.flags | (packed ? 1 : 0))), head.U16(e.version);
    head.I32(static_cast<std::int32_t>(offset + directory + body.Size()));
    head.I32(static_cast<std::int32_t>(e.data.size()));  // compressed entries keep the uncompressed size here
    body.Append(stored);
  }
  if (compress) head.U32(0), head.U16(0), head.U16(0), head.I32(static_cast<std::int32_t>(offset + directory + body.Size())), head.I32(0);
  head.Append(body.Bytes());
  return std::move(head.Bytes());
}

}  // namespace

std::vector<std::byte> WriteBsp(const BspFile& file, const BspWriteOptions& options) {
  ByteWriter out;
  out.Zeros(kBspHeaderSize);
  out.PatchU32(0, 0x50534256u);  // "VBSP"
  out.PatchU32(4, static_cast<std::uint32_t>(options.version));
  out.PatchU32(kBspHeaderSize - 4, static_cast<std::uint32_t>(file.map_revision));
  for (int i = 0; i < kBspLumpCount; ++i) {
    const std::size_t offset = (out.Size() + 3) / 4 * 4;  // LUMP_ALIGNMENT
    const bool compress = options.compress.contains(i);
    std::vector<std::byte> bytes = i == kLumpGameLump ? EncodeGameLump(file, offset, compress, options) : EncodeLump(file, i);
    std::uint32_t uncompressed = 0;
    if (i != kLumpGameLump)
      if (std::optional<std::vector<std::byte>> packed = Compressed(compress && !bytes.empty(), bytes, options, i, "")) {
        uncompressed = static_cast<std::uint32_t>(bytes.size());
        bytes = std::move(*packed);
      }
    // The leaf layout written is leaf_version's (bsplib's LoadLeafs reads it from the lump version).
    const bool leafs = i == kLumpLeafs && !file.leafs.empty() && !RawLump(file, i);
    const std::int32_t version = leafs ? file.leaf_version : file.lumps[static_cast<std::size_t>(i)].version;
    const std::size_t at = 8 + static_cast<std::size_t>(i) * 16;
    const auto ofs = static_cast<std::uint32_t>(bytes.empty() ? 0 : offset);
    const auto len = static_cast<std::uint32_t>(bytes.size());
    out.PatchU32(at + (options.l4d2_header ? 4 : 0), ofs);
    out.PatchU32(at + (options.l4d2_header ? 8 : 4), len);
    out.PatchU32(at + (options.l4d2_header ? 0 : 8), static_cast<std::uint32_t>(version));
    out.PatchU32(at + 12, uncompressed);
    if (bytes.empty()) continue;
    out.Zeros(offset - out.Size());
    out.Append(bytes);
  }
  return std::move(out.Bytes());
}

void BuildTexdataStrings(BspFile& file) {
  file.texdata_string_data.clear();
  file.texdata_string_table.clear();
  std::vector<std::string> names;
  for (BspTexdata& t : file.texdata) {
    auto it = std::find(names.begin(), names.end(), t.material);
    if (it == names.end()) {
      names.push_back(t.material);
      file.texdata_string_table.push_back(static_cast<std::int32_t>(file.texdata_string_data.size()));
      file.texdata_string_data += t.material;
      file.texdata_string_data += '\0';
      it = names.end() - 1;
    }
    t.name_string_table_id = static_cast<std::int32_t>(it - names.begin());
  }
}

}  // namespace p9
