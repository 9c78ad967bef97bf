// studiohdr_t and the records below it (Source: public/studio.h). Offsets are those of the SDK
// 2013 header; versions 44-49 share them for everything read here (docs/studio.md).
#include "studio/mdl.h"

#include <algorithm>

#include "reader.h"

namespace p9 {
namespace {

using studio::Indexed;
using studio::OutOfRange;
using studio::Reader;

// studiohdr_t field offsets.
constexpr std::size_t kLength = 76, kEye = 80, kIllum = 92, kHullMin = 104, kHullMax = 116, kViewMin = 128,
                      kViewMax = 140, kFlags = 152, kNumBones = 156, kNumTextures = 204, kNumCdTextures = 212,
                      kNumSkinRef = 220, kNumSkinFamilies = 224, kSkinIndex = 228, kNumBodyParts = 232;

// Real files never list one byte under two records; garbage can list the same bytes over and
// over, so the records read are budgeted to the file's size (each a distinct part of it).
struct Budget {
  std::int64_t left;
  [[nodiscard]] bool Take(const Reader& in, const std::string& what, std::int64_t count, std::size_t size) {
    left -= count * static_cast<std::int64_t>(size);
    if (left >= 0) return true;
    in.Error(what + ": " + std::to_string(count) + " records overlap ones already read (the structures listed are larger than the file)");
    return false;
  }
};

bool ReadBones(const Reader& in, MdlFile& mdl) {
  const std::int32_t count = in.I32(kNumBones), index = in.I32(kNumBones + 4);
  if (count > kStudioMaxBones) {
    in.Error("studiohdr_t: numbones " + std::to_string(count) + " is over Source's MAXSTUDIOBONES (128)");
    return false;
  }
  if (!in.CheckArray("bones (mstudiobone_t)", index, count, kStudioBoneSize)) return false;
  for (std::int32_t i = 0; i < count; ++i) {
    const std::size_t at = static_cast<std::size_t>(index) + static_cast<std::size_t>(i) * kStudioBoneSize;
    const std::string what = Indexed("bone", {static_cast<std::size_t>(i)});
    StudioBone bone;
    auto name = in.String(what, static_cast<std::int64_t>(at) + in.I32(at));
    if (!name) return false;
    bone.name = *name;
    bone.parent = in.I32(at + 4);
    if (bone.parent < -1 || bone.parent >= i) {
      in.Error(what + " (" + QuoteForMessage(bone.name) + "): " +
               OutOfRange("parent", bone.parent, i, "earlier bones; -1 for a root"));
      return false;
    }
    bone.pos = in.Vec3(at + 32);
    const glm::vec4 q = in.Vec4(at + 44);  // Quaternion: x, y, z, w
    bone.quat = glm::quat(q.w, q.x, q.y, q.z);
    for (std::size_t k = 0; k < 12; ++k) bone.pose_to_bone[k] = in.F32(at + 96 + 4 * k);
    mdl.bones.push_back(std::move(bone));
  }
  return true;
}

bool ReadTextures(const Reader& in, MdlFile& mdl) {
  const std::int32_t count = in.I32(kNumTextures), index = in.I32(kNumTextures + 4);
  if (!in.CheckArray("textures (mstudiotexture_t)", index, count, kStudioTextureSize)) return false;
  for (std::int32_t i = 0; i < count; ++i) {
    const std::size_t at = static_cast<std::size_t>(index) + static_cast<std::size_t>(i) * kStudioTextureSize;
    auto name = in.String(Indexed("texture", {static_cast<std::size_t>(i)}), static_cast<std::int64_t>(at) + in.I32(at));
    if (!name) return false;
    mdl.textures.push_back(*name);
  }
  const std::int32_t cd_count = in.I32(kNumCdTextures), cd_index = in.I32(kNumCdTextures + 4);
  if (!in.CheckArray("$cdmaterials offsets", cd_index, cd_count, 4)) return false;
  for (std::int32_t i = 0; i < cd_count; ++i) {
    // Offsets from the start of the header (studiohdr_t::pCdtexture).
    auto folder = in.String(Indexed("cdmaterials", {static_cast<std::size_t>(i)}), in.I32(static_cast<std::size_t>(cd_index) + 4 * static_cast<std::size_t>(i)));
    if (!folder) return false;
    mdl.cdmaterials.push_back(*folder);
  }
  return true;
}

bool ReadSkins(const Reader& in, MdlFile& mdl, std::int32_t& num_skinref) {
  num_skinref = in.I32(kNumSkinRef);
  const std::int32_t families = in.I32(kNumSkinFamilies), index = in.I32(kSkinIndex);
  if (num_skinref < 0 || families < 0) {
    in.Error("studiohdr_t: numskinref " + std::to_string(num_skinref) + " or numskinfamilies " + std::to_string(families) + " is negative");
    return false;
  }
  // A family costs at least one entry's bytes even without references, so a garbage family count
  // cannot make a huge empty table.
  if (!in.CheckArray("skin table (short)", index, static_cast<std::int64_t>(std::max(num_skinref, 1)) * families, 2)) return false;
  for (std::int32_t f = 0; f < families; ++f) {
    std::vector<int> row;
    for (std::int32_t r = 0; r < num_skinref; ++r) {
      const std::size_t at = static_cast<std::size_t>(index) + 2 * (static_cast<std::size_t>(f) * static_cast<std::size_t>(num_skinref) + static_cast<std::size_t>(r));
      const int texture = in.I16(at);
      if (texture < 0 || static_cast<std::size_t>(texture) >= mdl.textures.size()) {
        in.Error(Indexed("skin family", {static_cast<std::size_t>(f)}) + " reference " + std::to_string(r) + ": " +
                 OutOfRange("texture", texture, static_cast<std::int64_t>(mdl.textures.size()), "textures"));
        return false;
      }
      row.push_back(texture);
    }
    mdl.skins.push_back(std::move(row));
  }
  return true;
}

bool ReadMeshes(const Reader& in, std::size_t model_at, StudioModel& model, std::int32_t num_skinref, const std::string& where,
                Budget& budget) {
  const std::int32_t count = in.I32(model_at + 72);
  const std::int64_t index = static_cast<std::int64_t>(model_at) + in.I32(model_at + 76);
  if (!in.CheckArray(where + " meshes (mstudiomesh_t)", index, count, kStudioMeshSize) ||
      !budget.Take(in, where + " meshes", count, kStudioMeshSize))
    return false;
  for (std::int32_t m = 0; m < count; ++m) {
    const std::size_t at = static_cast<std::size_t>(index) + static_cast<std::size_t>(m) * kStudioMeshSize;
    const std::string what = where + " mesh " + std::to_string(m);
    StudioMesh mesh{in.I32(at), in.I32(at + 8), in.I32(at + 12)};
    if (mesh.material < 0 || mesh.material >= num_skinref) {
      in.Error(what + ": " + OutOfRange("material", mesh.material, num_skinref, "skin references"));
      return false;
    }
    if (mesh.num_vertices < 0 || mesh.vertex_offset < 0 ||
        static_cast<std::int64_t>(mesh.vertex_offset) + mesh.num_vertices > model.num_vertices) {
      in.Error(what + ": vertices " + std::to_string(mesh.vertex_offset) + "+" + std::to_string(mesh.num_vertices) +
               " are out of range (the model has " + std::to_string(model.num_vertices) + ")");
      return false;
    }
    model.meshes.push_back(mesh);
  }
  return true;
}

bool ReadBodyParts(const Reader& in, MdlFile& mdl, std::int32_t num_skinref) {
  const std::int32_t count = in.I32(kNumBodyParts), index = in.I32(kNumBodyParts + 4);
  if (!in.CheckArray("body parts (mstudiobodyparts_t)", index, count, kStudioBodyPartSize)) return false;
  Budget budget{static_cast<std::int64_t>(in.Size())};
  for (std::int32_t b = 0; b < count; ++b) {
    const std::size_t at = static_cast<std::size_t>(index) + static_cast<std::size_t>(b) * kStudioBodyPartSize;
    const std::string where = "bodypart " + std::to_string(b);
    StudioBodyPart part;
    auto name = in.String(where, static_cast<std::int64_t>(at) + in.I32(at));
    if (!name) return false;
    part.name = *name;
    const std::int32_t models = in.I32(at + 4);
    part.base = in.I32(at + 8);
    const std::int64_t model_index = static_cast<std::int64_t>(at) + in.I32(at + 12);
    if (!in.CheckArray(where + " models (mstudiomodel_t)", model_index, models, kStudioModelSize) ||
        !budget.Take(in, where + " models", models, kStudioModelSize))
      return false;
    for (std::int32_t m = 0; m < models; ++m) {
      const std::size_t model_at = static_cast<std::size_t>(model_index) + static_cast<std::size_t>(m) * kStudioModelSize;
      const std::string model_where = where + " model " + std::to_string(m);
      StudioModel model;
      model.name = in.FixedString(model_at, 64);
      model.num_vertices = in.I32(model_at + 80);
      const std::int32_t vertex_bytes = in.I32(model_at + 84);
      if (model.num_vertices < 0 || vertex_bytes < 0 || vertex_bytes % static_cast<std::int32_t>(kStudioVertexSize) != 0) {
        in.Error(model_where + " (" + QuoteForMessage(model.name) + "): numvertices " + std::to_string(model.num_vertices) +
                 " or vertexindex " + std::to_string(vertex_bytes) + " is not a whole, non-negative number of 48-byte vertices");
        return false;
      }
      model.vertex_index = vertex_bytes / static_cast<std::int32_t>(kStudioVertexSize);
      if (!ReadMeshes(in, model_at, model, num_skinref, model_where, budget)) return false;
      part.models.push_back(std::move(model));
    }
    mdl.bodyparts.push_back(std::move(part));
  }
  return true;
}

}  // namespace

std::optional<MdlFile> ReadMdl(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d) {
  const Reader in(bytes, file, d);
  if (!in.Has(0, 8) || in.U32(0) != 0x54534449u) {  // "IDST"
    in.Error("not a Source model (the file does not start with \"IDST\")");
    return std::nullopt;
  }
  MdlFile mdl;
  mdl.version = in.I32(4);
  if (mdl.version < kStudioVersionMin || mdl.version > kStudioVersionMax) {
    in.Error("studiohdr_t: unsupported version " + std::to_string(mdl.version) + " (44 to 49 are read)");
    return std::nullopt;
  }
  if (!in.Has(0, kStudioHeaderSize)) {
    in.Error("truncated header: " + std::to_string(bytes.size()) + " bytes, studiohdr_t is " + std::to_string(kStudioHeaderSize));
    return std::nullopt;
  }
  const std::int32_t length = in.I32(kLength);
  if (length < 0 || static_cast<std::size_t>(length) > bytes.size()) {
    in.Error("truncated file: studiohdr_t length is " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));
    return std::nullopt;
  }
  mdl.checksum = in.I32(8);
  mdl.name = in.FixedString(12, 64);
  mdl.eye_position = in.Vec3(kEye);
  mdl.illum_position = in.Vec3(kIllum);
  mdl.hull_min = in.Vec3(kHullMin);
  mdl.hull_max = in.Vec3(kHullMax);
  mdl.view_min = in.Vec3(kViewMin);
  mdl.view_max = in.Vec3(kViewMax);
  mdl.flags = in.I32(kFlags);
  std::int32_t num_skinref = 0;
  if (!ReadBones(in, mdl) || !ReadTextures(in, mdl) || !ReadSkins(in, mdl, num_skinref) || !ReadBodyParts(in, mdl, num_skinref))
    return std::nullopt;
  return mdl;
}

}  // namespace p9
