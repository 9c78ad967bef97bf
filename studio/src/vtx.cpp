// OptimizedModel::FileHeader_t and its hierarchy (Source: public/optimize.h, #pragma pack(1)).
// Every offset is relative to the structure holding it; a strip's index and vertex offsets
// count elements of its strip group's arrays.
#include "studio/vtx.h"

#include "reader.h"

namespace p9 {
namespace {

using studio::OutOfRange;
using studio::Reader;

// As in mdl.cpp: records listed over and over are budgeted to the file's size.
class Walker {
 public:
  Walker(const Reader& in, bool topology)
      : in_(in), left_(static_cast<std::int64_t>(in.Size())), group_size_(topology ? kVtxStripGroupSizeTopology : kVtxStripGroupSize),
        strip_size_(topology ? kVtxStripSizeTopology : kVtxStripSize) {}

  // The array of `count` records of `size` at `base + relative`, checked and budgeted.
  [[nodiscard]] std::optional<std::size_t> Array(const std::string& what, std::size_t base, std::int32_t relative,
                                                 std::int32_t count, std::size_t size) {
    const std::int64_t at = static_cast<std::int64_t>(base) + relative;
    if (!in_.CheckArray(what, at, count, size)) return std::nullopt;
    left_ -= static_cast<std::int64_t>(count) * static_cast<std::int64_t>(size);
    if (left_ < 0) {
      in_.Error(what + ": " + std::to_string(count) + " records overlap ones already read (the structures listed are larger than the file)");
      return std::nullopt;
    }
    return static_cast<std::size_t>(at);
  }

  bool Strips(std::size_t group_at, VtxStripGroup& group, const std::string& where) {
    const auto at = Array(where + " strips (StripHeader_t)", group_at, in_.I32(group_at + 20), in_.I32(group_at + 16), strip_size_);
    if (!at) return false;
    const std::int32_t count = in_.I32(group_at + 16);
    for (std::int32_t s = 0; s < count; ++s) {
      const std::size_t p = *at + static_cast<std::size_t>(s) * strip_size_;
      const std::string what = where + " strip " + std::to_string(s);
      VtxStrip strip{in_.I32(p), in_.I32(p + 4), in_.I32(p + 8), in_.I32(p + 12), in_.I16(p + 16), in_.U8(p + 18)};
      const auto inside = [](std::int32_t offset, std::int32_t n, std::size_t size) {
        return offset >= 0 && n >= 0 && static_cast<std::int64_t>(offset) + n <= static_cast<std::int64_t>(size);
      };
      if (!inside(strip.index_offset, strip.num_indices, group.indices.size()) ||
          !inside(strip.vertex_offset, strip.num_vertices, group.vertices.size())) {
        in_.Error(what + ": indices " + std::to_string(strip.index_offset) + "+" + std::to_string(strip.num_indices) + " or vertices " +
                  std::to_string(strip.vertex_offset) + "+" + std::to_string(strip.num_vertices) + " are out of range (the strip group has " +
                  std::to_string(group.indices.size()) + " indices, " + std::to_string(group.vertices.size()) + " vertices)");
        return false;
      }
      if ((strip.flags & (kVtxStripIsTriList | kVtxStripIsTriStrip)) == 0) {
        in_.Error(what + ": flags " + std::to_string(strip.flags) + " are neither STRIP_IS_TRILIST (1) nor STRIP_IS_TRISTRIP (2)");
        return false;
      }
      if ((strip.flags & kVtxStripIsTriList) != 0 && strip.num_indices % 3 != 0) {
        in_.Error(what + ": a triangle list of " + std::to_string(strip.num_indices) + " indices (not a multiple of 3)");
        return false;
      }
      group.strips.push_back(strip);
    }
    return true;
  }

  bool StripGroup(std::size_t at, VtxStripGroup& group, const std::string& where) {
    const std::int32_t num_verts = in_.I32(at), num_indices = in_.I32(at + 8);
    const auto verts = Array(where + " vertices (Vertex_t)", at, in_.I32(at + 4), num_verts, kVtxVertexSize);
    if (!verts) return false;
    const auto indices = Array(where + " indices (unsigned short)", at, in_.I32(at + 12), num_indices, 2);
    if (!indices) return false;
    group.flags = in_.U8(at + 24);
    for (std::int32_t v = 0; v < num_verts; ++v) {
      const std::size_t p = *verts + static_cast<std::size_t>(v) * kVtxVertexSize;
      VtxVertex vertex;
      for (std::size_t k = 0; k < 3; ++k) vertex.bone_weight_index[k] = in_.U8(p + k);
      vertex.num_bones = in_.U8(p + 3);
      vertex.orig_mesh_vert_id = in_.U16(p + 4);
      for (std::size_t k = 0; k < 3; ++k) vertex.bone_id[k] = static_cast<std::int8_t>(in_.U8(p + 6 + k));
      group.vertices.push_back(vertex);
    }
    for (std::int32_t i = 0; i < num_indices; ++i) {
      const std::uint16_t index = in_.U16(*indices + 2 * static_cast<std::size_t>(i));
      if (index >= group.vertices.size()) {
        in_.Error(where + " index " + std::to_string(i) + ": " +
                  OutOfRange("vertex", index, static_cast<std::int64_t>(group.vertices.size()), "strip group vertices"));
        return false;
      }
      group.indices.push_back(index);
    }
    return Strips(at, group, where);
  }

  bool Mesh(std::size_t at, VtxMesh& mesh, const std::string& where) {
    const std::int32_t count = in_.I32(at);
    const auto groups = Array(where + " strip groups (StripGroupHeader_t)", at, in_.I32(at + 4), count, group_size_);
    if (!groups) return false;
    mesh.flags = in_.U8(at + 8);
    for (std::int32_t g = 0; g < count; ++g) {
      VtxStripGroup group;
      if (!StripGroup(*groups + static_cast<std::size_t>(g) * group_size_, group, where + " stripgroup " + std::to_string(g)))
        return false;
      mesh.strip_groups.push_back(std::move(group));
    }
    return true;
  }

  bool Model(std::size_t at, VtxModel& model, const std::string& where) {
    const std::int32_t count = in_.I32(at);
    const auto lods = Array(where + " LODs (ModelLODHeader_t)", at, in_.I32(at + 4), count, kVtxModelLodSize);
    if (!lods) return false;
    for (std::int32_t l = 0; l < count; ++l) {
      const std::size_t p = *lods + static_cast<std::size_t>(l) * kVtxModelLodSize;
      const std::string lod_where = where + " lod " + std::to_string(l);
      VtxModelLod lod;
      lod.switch_point = in_.F32(p + 8);
      const std::int32_t meshes = in_.I32(p);
      const auto mesh_at = Array(lod_where + " meshes (MeshHeader_t)", p, in_.I32(p + 4), meshes, kVtxMeshSize);
      if (!mesh_at) return false;
      for (std::int32_t m = 0; m < meshes; ++m) {
        VtxMesh mesh;
        if (!Mesh(*mesh_at + static_cast<std::size_t>(m) * kVtxMeshSize, mesh, lod_where + " mesh " + std::to_string(m))) return false;
        lod.meshes.push_back(std::move(mesh));
      }
      model.lods.push_back(std::move(lod));
    }
    return true;
  }

  bool BodyParts(VtxFile& vtx) {
    const std::int32_t count = in_.I32(28);
    const auto parts = Array("body parts (BodyPartHeader_t)", 0, in_.I32(32), count, kVtxBodyPartSize);
    if (!parts) return false;
    for (std::int32_t b = 0; b < count; ++b) {
      const std::size_t p = *parts + static_cast<std::size_t>(b) * kVtxBodyPartSize;
      const std::string where = "bodypart " + std::to_string(b);
      const std::int32_t models = in_.I32(p);
      const auto model_at = Array(where + " models (ModelHeader_t)", p, in_.I32(p + 4), models, kVtxModelSize);
      if (!model_at) return false;
      VtxBodyPart part;
      for (std::int32_t m = 0; m < models; ++m) {
        VtxModel model;
        if (!Model(*model_at + static_cast<std::size_t>(m) * kVtxModelSize, model, where + " model " + std::to_string(m))) return false;
        part.models.push_back(std::move(model));
      }
      vtx.bodyparts.push_back(std::move(part));
    }
    return true;
  }

 private:
  const Reader& in_;
  std::int64_t left_;
  std::size_t group_size_, strip_size_;
};

}  // namespace

std::optional<VtxFile> ReadVtx(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d) {
  const Reader in(bytes, file, d);
  if (!in.Has(0, 4)) {
    in.Error("truncated header: " + std::to_string(bytes.size()) + " bytes, FileHeader_t is " + std::to_string(kVtxHeaderSize));
    return std::nullopt;
  }
  VtxFile vtx;
  vtx.version = in.I32(0);
  if (vtx.version != kVtxVersion) {
    in.Error("FileHeader_t: unsupported version " + std::to_string(vtx.version) + " (7 is read; is this a .vtx file?)");
    return std::nullopt;
  }
  if (!in.Has(0, kVtxHeaderSize)) {
    in.Error("truncated header: " + std::to_string(bytes.size()) + " bytes, FileHeader_t is " + std::to_string(kVtxHeaderSize));
    return std::nullopt;
  }
  vtx.vert_cache_size = in.I32(4);
  vtx.max_bones_per_strip = in.U16(8);
  vtx.max_bones_per_tri = in.U16(10);
  vtx.max_bones_per_vert = in.I32(12);
  vtx.checksum = in.I32(16);
  vtx.num_lods = in.I32(20);
  // Source SDK 2013's layout first; the later branches' (numTopologyIndices) when it does not hold
  // (the version number is the same). Only the first layout's problems are reported.
  Diagnostics first, second;
  const Reader sdk(bytes, file, first), later(bytes, file, second);
  if (Walker(sdk, false).BodyParts(vtx)) return vtx;
  vtx.bodyparts.clear();
  if (Walker(later, true).BodyParts(vtx)) {
    vtx.topology_extension = true;
    return vtx;
  }
  for (const Diagnostic& problem : first.All()) d.Report(problem.severity, problem.where, problem.message);
  return std::nullopt;
}

}  // namespace p9
