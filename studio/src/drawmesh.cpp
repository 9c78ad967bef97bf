// LOD 0 at the bind pose as one triangle list (Source: studiorender's R_StudioSetupMesh /
// the software skinning path ComputeSkinMatrix: the weighted sum of the bones' skinning matrices
// bone-to-world x poseToBone). docs/studio.md.
#include <algorithm>
#include <limits>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "studio/studiomodel.h"

namespace p9 {
namespace {

glm::mat4 FromRows(const std::array<float, 12>& m) {
  glm::mat4 out(1.0f);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = m[static_cast<std::size_t>(r * 4 + c)];
  return out;
}

std::array<float, 12> ToRows(const glm::mat4& m) {
  std::array<float, 12> out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(r * 4 + c)] = m[c][r];
  return out;
}

// One skinning matrix per bone: rest bone-to-model x poseToBone.
std::vector<glm::mat4> SkinMatrices(const MdlFile& mdl) {
  const auto rest = StudioRestBoneToModel(mdl);
  std::vector<glm::mat4> out;
  for (std::size_t i = 0; i < rest.size(); ++i) out.push_back(FromRows(rest[i]) * FromRows(mdl.bones[i].pose_to_bone));
  return out;
}

StudioDrawVertex Skin(const StudioModelData& m, const std::vector<glm::mat4>& skin, int vvd_index) {
  // Source blends the matrices, not the transformed points (ComputeSkinMatrix); the same sum.
  const VvdVertex& v = m.vvd.vertices[static_cast<std::size_t>(vvd_index)];
  glm::mat4 blend(0.0f);
  for (int k = 0; k < v.num_bones; ++k)
    blend += v.weights[static_cast<std::size_t>(k)] * skin[v.bones[static_cast<std::size_t>(k)]];
  const glm::mat3 rotate(blend);
  StudioDrawVertex out;
  out.pos = glm::vec3(blend * glm::vec4(v.pos, 1.0f));
  const glm::vec3 n = rotate * v.normal;
  out.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : n;
  out.uv = v.uv;
  if (!m.vvd.tangents.empty()) {
    const glm::vec4 t = m.vvd.tangents[static_cast<std::size_t>(vvd_index)];
    const glm::vec3 s = rotate * glm::vec3(t);
    out.tangent = glm::vec4(glm::dot(s, s) > 0.0f ? glm::normalize(s) : s, t.w);
  }
  out.vvd_index = vvd_index;
  return out;
}

// A strip's triangles as strip-group vertex numbers (a triangle list as it is; a strip turned
// into a list the way D3D draws one: every other triangle's first two swapped so all keep the
// first one's winding, degenerate ones dropped).
void StripTriangles(const VtxStripGroup& group, const VtxStrip& strip, std::vector<std::uint32_t>& out) {
  const auto index = [&](int i) { return static_cast<std::uint32_t>(group.indices[static_cast<std::size_t>(strip.index_offset + i)]); };
  if ((strip.flags & kVtxStripIsTriList) != 0) {
    for (int i = 0; i < strip.num_indices; ++i) out.push_back(index(i));
    return;
  }
  for (int i = 0; i + 2 < strip.num_indices; ++i) {
    std::uint32_t a = index(i), b = index(i + 1);
    const std::uint32_t c = index(i + 2);
    if (a == b || b == c || a == c) continue;
    if (i % 2 == 1) std::swap(a, b);
    out.insert(out.end(), {a, b, c});
  }
}

}  // namespace

std::vector<StudioDrawVertex> StudioBindPoseVertices(const StudioModelData& m) {
  const std::vector<glm::mat4> skinning = SkinMatrices(m.mdl);
  std::vector<StudioDrawVertex> out;
  out.reserve(m.vvd.vertices.size());
  for (std::size_t i = 0; i < m.vvd.vertices.size(); ++i) out.push_back(Skin(m, skinning, static_cast<int>(i)));
  return out;
}

std::size_t StudioStripGroupTriangles(const VtxStripGroup& group) {
  std::vector<std::uint32_t> indices;
  for (const VtxStrip& strip : group.strips) StripTriangles(group, strip, indices);
  return indices.size() / 3;
}

std::vector<std::array<float, 12>> StudioRestBoneToModel(const MdlFile& mdl) {
  std::vector<glm::mat4> world;
  std::vector<std::array<float, 12>> out;
  for (const StudioBone& bone : mdl.bones) {
    glm::mat4 local = glm::mat4_cast(bone.quat);  // QuaternionMatrix(quat, pos, m)
    local[3] = glm::vec4(bone.pos, 1.0f);
    // Parents come first (the reader checks it): R_ConcatTransforms(parent, local).
    world.push_back(bone.parent >= 0 ? world[static_cast<std::size_t>(bone.parent)] * local : local);
    out.push_back(ToRows(world.back()));
  }
  return out;
}

std::optional<StudioDrawMesh> BuildStudioDrawMesh(const StudioModelData& m, int skin, Diagnostics& d) {
  const MdlFile& mdl = m.mdl;
  int family = skin;
  if (skin < 0 || static_cast<std::size_t>(skin) >= std::max<std::size_t>(mdl.skins.size(), 1)) {
    d.Warning({m.mdl_path, 0, 0}, "skin " + std::to_string(skin) + " is out of range (" + std::to_string(mdl.skins.size()) +
                                      " skin families): family 0 is drawn");
    family = 0;
  }
  const std::vector<StudioDrawVertex> skinned = StudioBindPoseVertices(m);
  StudioDrawMesh out;
  for (std::size_t b = 0; b < mdl.bodyparts.size(); ++b) {
    if (mdl.bodyparts[b].models.empty()) continue;
    const StudioModel& model = mdl.bodyparts[b].models[0];  // body group 0
    const VtxModelLod& lod = m.vtx.bodyparts[b].models[0].lods[0];
    for (std::size_t k = 0; k < model.meshes.size(); ++k) {
      const StudioMesh& mesh = model.meshes[k];
      int texture = mesh.material;  // no skin table: the reference is the texture
      if (!mdl.skins.empty()) texture = mdl.skins[static_cast<std::size_t>(family)][static_cast<std::size_t>(mesh.material)];
      if (texture < 0 || static_cast<std::size_t>(texture) >= mdl.textures.size()) {
        d.Error({m.mdl_path, 0, 0}, "bodypart " + std::to_string(b) + " model 0 mesh " + std::to_string(k) + ": texture " +
                                        std::to_string(texture) + " is out of range (" + std::to_string(mdl.textures.size()) + " textures)");
        return std::nullopt;
      }
      StudioDrawBatch batch{texture, static_cast<std::uint32_t>(out.indices.size()), 0};
      const int base = model.vertex_index + mesh.vertex_offset;
      for (const VtxStripGroup& group : lod.meshes[k].strip_groups) {
        const auto first = static_cast<std::uint32_t>(out.vertices.size());
        for (const VtxVertex& v : group.vertices) out.vertices.push_back(skinned[static_cast<std::size_t>(base + v.orig_mesh_vert_id)]);
        std::vector<std::uint32_t> local;
        for (const VtxStrip& strip : group.strips) StripTriangles(group, strip, local);
        for (const std::uint32_t i : local) out.indices.push_back(first + i);
      }
      batch.index_count = static_cast<std::uint32_t>(out.indices.size()) - batch.first_index;
      if (batch.index_count > 0) out.batches.push_back(batch);
    }
  }
  if (!out.vertices.empty()) {
    out.bounds_min = glm::vec3(std::numeric_limits<float>::max());
    out.bounds_max = glm::vec3(std::numeric_limits<float>::lowest());
    for (const StudioDrawVertex& v : out.vertices) {
      out.bounds_min = glm::min(out.bounds_min, v.pos);
      out.bounds_max = glm::max(out.bounds_max, v.pos);
    }
  }
  return out;
}

}  // namespace p9
