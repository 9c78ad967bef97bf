// vertexFileHeader_t (Source: public/studio.h) and the fixup table as mdlcache applies it for
// root LOD 0 (Studio_LoadVertexes: every fixup whose lod >= the root LOD copies its vertices,
// in table order, to the next free place).
#include "studio/vvd.h"

#include "reader.h"
#include "studio/mdl.h"

namespace p9 {
namespace {

using studio::Indexed;
using studio::Reader;

VvdVertex ReadVertex(const Reader& in, std::size_t at) {
  VvdVertex v;
  for (std::size_t k = 0; k < 3; ++k) v.weights[k] = in.F32(at + 4 * k);
  for (std::size_t k = 0; k < 3; ++k) v.bones[k] = in.U8(at + 12 + k);
  v.num_bones = in.U8(at + 15);
  v.pos = in.Vec3(at + 16);
  v.normal = in.Vec3(at + 28);
  v.uv = in.Vec2(at + 40);
  return v;
}

struct Fixup {
  std::int32_t lod, source, count;
};

// The raw vertex indices LOD 0 takes, in order; false (reported) on a bad table.
bool Lod0Order(const Reader& in, const VvdFile& vvd, const std::vector<Fixup>& fixups, std::int64_t raw_count,
               std::vector<std::int64_t>& order) {
  if (fixups.empty()) {
    for (std::int64_t i = 0; i < vvd.lod_vertices[0]; ++i) order.push_back(i);
    return true;
  }
  for (std::size_t f = 0; f < fixups.size(); ++f) {
    const Fixup& fix = fixups[f];
    const std::string what = Indexed("fixup", {f});
    if (fix.source < 0 || fix.count < 0 || static_cast<std::int64_t>(fix.source) + fix.count > raw_count) {
      in.Error(what + ": vertices " + std::to_string(fix.source) + "+" + std::to_string(fix.count) +
               " are out of range (the file holds " + std::to_string(raw_count) + " vertices)");
      return false;
    }
    if (fix.lod < 0) continue;  // lod >= root LOD 0 for every valid entry
    if (static_cast<std::int64_t>(order.size()) + fix.count > vvd.lod_vertices[0]) break;  // reported below
    for (std::int32_t i = 0; i < fix.count; ++i) order.push_back(fix.source + i);
  }
  std::int64_t total = 0;
  for (const Fixup& fix : fixups) total += fix.lod >= 0 ? fix.count : 0;
  if (total != vvd.lod_vertices[0]) {
    in.Error("fixup table: the fixups for LOD 0 copy " + std::to_string(total) + " vertices, numLODVertexes[0] is " +
             std::to_string(vvd.lod_vertices[0]));
    return false;
  }
  return true;
}

}  // namespace

std::optional<VvdFile> ReadVvd(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d) {
  const Reader in(bytes, file, d);
  if (!in.Has(0, 8) || in.U32(0) != 0x56534449u) {  // "IDSV"
    in.Error("not a Source vertex file (the file does not start with \"IDSV\")");
    return std::nullopt;
  }
  VvdFile vvd;
  vvd.version = in.I32(4);
  if (vvd.version != kVvdVersion) {
    in.Error("vertexFileHeader_t: unsupported version " + std::to_string(vvd.version) + " (4 is read)");
    return std::nullopt;
  }
  if (!in.Has(0, kVvdHeaderSize)) {
    in.Error("truncated header: " + std::to_string(bytes.size()) + " bytes, vertexFileHeader_t is " + std::to_string(kVvdHeaderSize));
    return std::nullopt;
  }
  vvd.checksum = in.I32(8);
  vvd.num_lods = in.I32(12);
  if (vvd.num_lods < 1 || vvd.num_lods > kStudioMaxLods) {
    in.Error("vertexFileHeader_t: numLODs " + std::to_string(vvd.num_lods) + " is out of range (1 to 8)");
    return std::nullopt;
  }
  for (std::size_t l = 0; l < kStudioMaxLods; ++l) vvd.lod_vertices[l] = in.I32(16 + 4 * l);
  vvd.num_fixups = in.I32(48);
  const std::int32_t fixup_start = in.I32(52), vertex_start = in.I32(56), tangent_start = in.I32(60);
  if (vvd.lod_vertices[0] < 0) {
    in.Error("vertexFileHeader_t: numLODVertexes[0] " + std::to_string(vvd.lod_vertices[0]) + " is negative");
    return std::nullopt;
  }
  if (!in.CheckArray("fixup table (vertexFileFixup_t)", fixup_start, vvd.num_fixups, kVvdFixupSize)) return std::nullopt;
  // The vertex block runs to the tangents (or the end of the file); its size bounds every index.
  const std::int64_t vertex_end = tangent_start != 0 ? tangent_start : static_cast<std::int64_t>(bytes.size());
  if (vertex_start < 0 || vertex_end < vertex_start || !in.Has(vertex_start, vertex_end - vertex_start)) {
    in.Error("vertexFileHeader_t: vertexDataStart " + std::to_string(vertex_start) + " or tangentDataStart " +
             std::to_string(tangent_start) + " is outside the file (" + std::to_string(bytes.size()) + " bytes)");
    return std::nullopt;
  }
  const std::int64_t raw_count = (vertex_end - vertex_start) / static_cast<std::int64_t>(kStudioVertexSize);
  // Each stored vertex is copied once at most (the fixups copy distinct runs), so LOD 0 never
  // has more vertices than the file holds.
  if (vvd.lod_vertices[0] > raw_count) {
    in.Error("vertices: numLODVertexes[0] is " + std::to_string(vvd.lod_vertices[0]) + ", the vertex data at offset " +
             std::to_string(vertex_start) + " holds " + std::to_string(raw_count) + " (truncated file?)");
    return std::nullopt;
  }
  if (tangent_start != 0 && !in.CheckArray("tangents (Vector4D)", tangent_start, raw_count, kStudioTangentSize)) return std::nullopt;
  std::vector<Fixup> fixups;
  for (std::int32_t f = 0; f < vvd.num_fixups; ++f) {
    const std::size_t at = static_cast<std::size_t>(fixup_start) + static_cast<std::size_t>(f) * kVvdFixupSize;
    fixups.push_back({in.I32(at), in.I32(at + 4), in.I32(at + 8)});
  }
  std::vector<std::int64_t> order;
  if (!Lod0Order(in, vvd, fixups, raw_count, order)) return std::nullopt;
  vvd.vertices.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    VvdVertex v = ReadVertex(in, static_cast<std::size_t>(vertex_start + order[i] * static_cast<std::int64_t>(kStudioVertexSize)));
    if (v.num_bones < 1 || v.num_bones > 3) {
      in.Error(Indexed("vertex", {i}) + ": numbones " + std::to_string(v.num_bones) + " is out of range (1 to 3)");
      return std::nullopt;
    }
    vvd.vertices.push_back(v);
    if (tangent_start != 0)
      vvd.tangents.push_back(in.Vec4(static_cast<std::size_t>(tangent_start + order[i] * static_cast<std::int64_t>(kStudioTangentSize))));
  }
  return vvd;
}

}  // namespace p9
