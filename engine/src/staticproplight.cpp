#include "engine/staticproplight.h"

#include <array>
#include <cmath>
#include <cstring>

#include "studio/studiomodel.h"

namespace p9 {
namespace {

constexpr std::size_t kHeaderSize = 40;      // HardwareVerts::FileHeader_t, pack(1)
constexpr std::size_t kMeshHeaderSize = 28;  // HardwareVerts::MeshHeader_t
constexpr int kVhvVersion = 2;               // VHV_VERSION
constexpr std::uint32_t kVertexColor = 0x4;  // VERTEX_COLOR (materialsystem/imesh.h VertexFormatFlags_t)

std::uint32_t U32(std::span<const std::byte> bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(bytes[at + i]) << (8 * i);
  return v;
}

}  // namespace

float VhvByteToLinear(std::uint8_t c) {
  // 256 possible bytes, three per vertex of every static prop: computed once.
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = std::pow(2.0f * static_cast<float>(i) / 255.0f, 2.2f);
    return t;
  }();
  return table[c];
}

std::optional<VhvFile> ReadVhv(std::span<const std::byte> bytes, const std::string& file, Diagnostics& diagnostics) {
  auto fail = [&](const std::string& message) {
    diagnostics.Error({file, 0, 0}, message);
    return std::nullopt;
  };
  if (bytes.size() < kHeaderSize)
    return fail("the file is " + std::to_string(bytes.size()) + " bytes, shorter than its " + std::to_string(kHeaderSize) + "-byte header");
  VhvFile vhv;
  vhv.version = static_cast<int>(U32(bytes, 0));
  vhv.checksum = U32(bytes, 4);
  vhv.vertex_flags = U32(bytes, 8);
  vhv.vertex_size = U32(bytes, 12);
  const std::uint32_t vertexes = U32(bytes, 16);
  const auto meshes = static_cast<std::int32_t>(U32(bytes, 20));
  if (vhv.version != kVhvVersion) return fail("FileHeader_t: version " + std::to_string(vhv.version) + " (only version 2 is known)");
  if (vhv.vertex_size != 4 || (vhv.vertex_flags & kVertexColor) == 0)
    return fail("FileHeader_t: vertex size " + std::to_string(vhv.vertex_size) + " with flags " + std::to_string(vhv.vertex_flags) +
                " (VRAD writes 4-byte colours, VERTEX_COLOR)");
  if (meshes < 0 || static_cast<std::size_t>(meshes) > (bytes.size() - kHeaderSize) / kMeshHeaderSize)
    return fail("FileHeader_t: " + std::to_string(meshes) + " meshes do not fit in the file's " + std::to_string(bytes.size()) + " bytes");
  std::uint64_t total = 0;
  for (std::int32_t m = 0; m < meshes; ++m) {
    const std::size_t at = kHeaderSize + static_cast<std::size_t>(m) * kMeshHeaderSize;
    VhvMesh mesh;
    mesh.lod = U32(bytes, at);
    const std::uint32_t count = U32(bytes, at + 4), offset = U32(bytes, at + 8);
    if (offset > bytes.size() || count > (bytes.size() - offset) / 4)
      return fail("MeshHeader_t " + std::to_string(m) + ": " + std::to_string(count) + " colours at offset " + std::to_string(offset) +
                  " run past the end of the file (" + std::to_string(bytes.size()) + " bytes)");
    mesh.light.reserve(count);
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::size_t c = offset + 4 * static_cast<std::size_t>(k);  // b, g, r, a
      mesh.light.emplace_back(VhvByteToLinear(static_cast<std::uint8_t>(bytes[c + 2])), VhvByteToLinear(static_cast<std::uint8_t>(bytes[c + 1])),
                              VhvByteToLinear(static_cast<std::uint8_t>(bytes[c])));
    }
    total += count;
    vhv.meshes.push_back(std::move(mesh));
  }
  if (total != vertexes)
    return fail("FileHeader_t: " + std::to_string(vertexes) + " vertexes, but its meshes hold " + std::to_string(total));
  return vhv;
}

std::optional<std::vector<glm::vec3>> VhvVertexLight(const VhvFile& vhv, const StudioModelData& model, const std::string& file,
                                                     Diagnostics& diagnostics) {
  auto mismatch = [&](const std::string& why) {
    diagnostics.Warning({file, 0, 0}, "does not fit " + QuoteForMessage(model.mdl_path) + " (" + why + "); the prop is lit as a dynamic one");
    return std::nullopt;
  };
  if (static_cast<std::int32_t>(vhv.checksum) != model.mdl.checksum)
    return mismatch("checksum " + std::to_string(static_cast<std::int32_t>(vhv.checksum)) + ", the model's is " + std::to_string(model.mdl.checksum));
  std::vector<glm::vec3> light(model.vvd.vertices.size(), glm::vec3(0.0f));
  std::size_t next = 0;  // the vhv mesh VRAD wrote for this strip group
  for (std::size_t b = 0; b < model.mdl.bodyparts.size() && b < model.vtx.bodyparts.size(); ++b)
    for (std::size_t m = 0; m < model.mdl.bodyparts[b].models.size() && m < model.vtx.bodyparts[b].models.size(); ++m) {
      const StudioModel& studio = model.mdl.bodyparts[b].models[m];
      const VtxModel& vtx = model.vtx.bodyparts[b].models[m];
      for (std::size_t lod = 0; lod < vtx.lods.size(); ++lod)
        for (std::size_t mesh = 0; mesh < studio.meshes.size() && mesh < vtx.lods[lod].meshes.size(); ++mesh)
          for (const VtxStripGroup& group : vtx.lods[lod].meshes[mesh].strip_groups) {
            const std::string where = "body part " + std::to_string(b) + ", model " + std::to_string(m) + ", LOD " + std::to_string(lod) +
                                      ", mesh " + std::to_string(mesh);
            if (next >= vhv.meshes.size()) return mismatch("it has " + std::to_string(vhv.meshes.size()) + " meshes, the model needs more at " + where);
            const VhvMesh& colours = vhv.meshes[next++];
            if (colours.lod != lod || colours.light.size() != group.vertices.size())
              return mismatch("mesh " + std::to_string(next - 1) + " is LOD " + std::to_string(colours.lod) + " with " +
                              std::to_string(colours.light.size()) + " colours; " + where + " has " + std::to_string(group.vertices.size()) +
                              " vertices");
            if (lod != 0) continue;
            for (std::size_t k = 0; k < group.vertices.size(); ++k) {
              // The loader checked these indices against the VVD (studiomodel.cpp).
              const std::size_t vertex = static_cast<std::size_t>(studio.vertex_index + studio.meshes[mesh].vertex_offset + group.vertices[k].orig_mesh_vert_id);
              if (vertex < light.size()) light[vertex] = colours.light[k];
            }
          }
    }
  if (next != vhv.meshes.size()) return mismatch("it has " + std::to_string(vhv.meshes.size()) + " meshes, the model " + std::to_string(next));
  return light;
}

std::optional<std::vector<glm::vec3>> StaticPropLight(const FileSystem& files, const std::string& name, const StudioModelData& model,
                                                      Diagnostics& diagnostics) {
  const FileData data = files.ReadFile(name);
  if (data.status == ReadStatus::kNotFound) return std::nullopt;
  if (!data.Ok()) {
    diagnostics.Warning({name, 0, 0}, data.error);
    return std::nullopt;
  }
  Diagnostics local;  // a malformed file costs the prop its baked light, not the map
  const std::optional<VhvFile> vhv = ReadVhv(data.bytes, data.origin, local);
  for (const Diagnostic& d : local.All()) diagnostics.Warning(d.where, d.message + "; the prop is lit as a dynamic one");
  if (!vhv) return std::nullopt;
  return VhvVertexLight(*vhv, model, data.origin, diagnostics);
}

}  // namespace p9
