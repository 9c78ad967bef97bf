#include "studio_writer.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace p9::test {
namespace {

class Bytes {
 public:
  std::size_t Size() const { return out.size(); }
  void U8(std::uint8_t v) { out.push_back(static_cast<std::byte>(v)); }
  void U16(std::uint16_t v) { U8(static_cast<std::uint8_t>(v & 0xFF)), U8(static_cast<std::uint8_t>(v >> 8)); }
  void I16(std::int16_t v) { U16(std::bit_cast<std::uint16_t>(v)); }
  void I32(std::int32_t v) {
    const auto u = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i) U8(static_cast<std::uint8_t>((u >> (8 * i)) & 0xFF));
  }
  void F32(float v) { I32(std::bit_cast<std::int32_t>(v)); }
  void Vec3(const glm::vec3& v) { F32(v.x), F32(v.y), F32(v.z); }
  void Zeros(std::size_t n) { out.insert(out.end(), n, std::byte{0}); }
  void Align(std::size_t a) { Zeros((a - Size() % a) % a); }
  void Chars(const std::string& s, std::size_t field) {
    for (std::size_t i = 0; i < field; ++i) U8(i < s.size() ? static_cast<std::uint8_t>(s[i]) : 0);
  }
  void PatchI32(std::size_t at, std::int32_t v) {
    const auto u = std::bit_cast<std::uint32_t>(v);
    for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::byte>((u >> (8 * i)) & 0xFF);
  }
  std::vector<std::byte> out;
};

int I(std::size_t v) { return static_cast<int>(v); }

// studiomdl's string table: every name once, at the end, each field holding the name's offset
// from the structure that owns it.
class Strings {
 public:
  void Add(std::size_t field, std::size_t base, std::string text) { refs_.push_back({field, base, std::move(text)}); }
  void Write(Bytes& out) {
    std::map<std::string, std::size_t> at;
    for (const Ref& r : refs_) {
      if (!at.contains(r.text)) {
        at[r.text] = out.Size();
        out.Chars(r.text, r.text.size() + 1);
      }
    }
    for (const Ref& r : refs_) out.PatchI32(r.field, I(at[r.text]) - I(r.base));
  }

 private:
  struct Ref {
    std::size_t field, base;
    std::string text;
  };
  std::vector<Ref> refs_;
};

glm::mat4 RestBoneToModel(const StudioFixtureDesc& desc, std::size_t i) {
  const StudioFixtureBone& b = desc.bones[i];
  glm::mat4 local = glm::mat4_cast(b.quat);
  local[3] = glm::vec4(b.pos, 1.0f);
  return b.parent >= 0 ? RestBoneToModel(desc, static_cast<std::size_t>(b.parent)) * local : local;
}

std::array<float, 12> Rows(const glm::mat4& m) {
  std::array<float, 12> out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(r * 4 + c)] = m[c][r];
  return out;
}

// The LOD 0 vertex list of the whole model, in MDL order, and each model's first vertex.
std::vector<StudioFixtureVertex> AllVertices(const StudioFixtureDesc& desc, std::vector<std::vector<std::size_t>>& model_first) {
  std::vector<StudioFixtureVertex> all;
  for (const auto& part : desc.bodyparts) {
    model_first.emplace_back();
    for (const auto& model : part.models) {
      model_first.back().push_back(all.size());
      for (const auto& mesh : model.meshes) all.insert(all.end(), mesh.vertices.begin(), mesh.vertices.end());
    }
  }
  return all;
}

void WriteBones(const StudioFixtureDesc& desc, Bytes& out, Strings& strings) {
  for (std::size_t i = 0; i < desc.bones.size(); ++i) {
    const StudioFixtureBone& b = desc.bones[i];
    const std::size_t at = out.Size();
    strings.Add(at, at, b.name);
    out.I32(0);  // sznameindex
    out.I32(b.parent);
    for (int k = 0; k < 6; ++k) out.I32(-1);  // bonecontroller
    out.Vec3(b.pos);
    out.F32(b.quat.x), out.F32(b.quat.y), out.F32(b.quat.z), out.F32(b.quat.w);
    const glm::vec3 euler = glm::eulerAngles(b.quat);  // RadianEuler (not read by the renderer)
    out.Vec3(euler);
    out.Vec3(glm::vec3(1.0f / 32.0f)), out.Vec3(glm::vec3(1.0f / 32.0f));  // posscale, rotscale
    const auto pose = b.pose_to_bone ? *b.pose_to_bone : Rows(glm::inverse(RestBoneToModel(desc, i)));
    for (const float f : pose) out.F32(f);
    out.F32(0), out.F32(0), out.F32(0), out.F32(1);  // qAlignment
    out.I32(0x00000100);                             // flags: BONE_USED_BY_VERTEX_LOD0
    out.I32(0), out.I32(0), out.I32(0);              // proctype, procindex, physicsbone
    strings.Add(out.Size(), at, "default");
    out.I32(0);  // surfacepropidx
    out.I32(1);  // contents: CONTENTS_SOLID
    out.Zeros(32);
  }
}

// Body parts, then each part's models, then each model's meshes (studiomdl's order), with the
// offsets patched as each level lands.
void WriteBodyParts(const StudioFixtureDesc& desc, const std::vector<std::vector<std::size_t>>& model_first, Bytes& out, Strings& strings,
                    StudioFixtureLayout& layout) {
  const auto header = [&](std::size_t at, std::int32_t v) { out.PatchI32(at, v); };
  layout.mdl_bodyparts = out.Size();
  header(232, I(desc.bodyparts.size())), header(236, I(out.Size()));
  std::vector<std::size_t> part_at;
  int base = 1;
  for (const auto& part : desc.bodyparts) {
    part_at.push_back(out.Size());
    strings.Add(out.Size(), out.Size(), part.name);
    out.I32(0), out.I32(I(part.models.size())), out.I32(base), out.I32(0);
    base *= std::max<int>(1, I(part.models.size()));
  }
  bool first_model = true, first_mesh = true;
  for (std::size_t b = 0; b < desc.bodyparts.size(); ++b) {
    const auto& part = desc.bodyparts[b];
    out.PatchI32(part_at[b] + 12, I(out.Size()) - I(part_at[b]));
    std::vector<std::size_t> model_at;
    for (std::size_t m = 0; m < part.models.size(); ++m) {
      const auto& model = part.models[m];
      if (first_model) layout.mdl_first_model = out.Size(), first_model = false;
      model_at.push_back(out.Size());
      std::size_t vertices = 0;
      for (const auto& mesh : model.meshes) vertices += mesh.vertices.size();
      out.Chars(model.name, 64);
      out.I32(0), out.F32(32.0f);                       // type, boundingradius
      out.I32(I(model.meshes.size())), out.I32(0);     // nummeshes, meshindex (patched)
      out.I32(I(vertices)), out.I32(I(model_first[b][m] * 48)), out.I32(I(model_first[b][m] * 16));
      out.Zeros(4 * 4 + 8 + 32);  // attachments, eyeballs, vertexdata, unused
    }
    for (std::size_t m = 0; m < part.models.size(); ++m) {
      out.PatchI32(model_at[m] + 76, I(out.Size()) - I(model_at[m]));
      int offset = 0;
      for (std::size_t k = 0; k < part.models[m].meshes.size(); ++k) {
        const auto& mesh = part.models[m].meshes[k];
        if (first_mesh) layout.mdl_first_mesh = out.Size(), first_mesh = false;
        const std::size_t at = out.Size();
        out.I32(mesh.material), out.I32(I(model_at[m]) - I(at)), out.I32(I(mesh.vertices.size())), out.I32(offset);
        out.I32(0), out.I32(0), out.I32(0), out.I32(0), out.I32(I(k));  // flexes, materialtype/param, meshid
        glm::vec3 center(0);
        for (const auto& v : mesh.vertices) center += v.pos / static_cast<float>(mesh.vertices.size());
        out.Vec3(center);
        out.I32(0);  // vertexdata.modelvertexdata (a run-time pointer)
        for (int l = 0; l < 8; ++l) out.I32(l < desc.num_lods ? I(mesh.vertices.size()) : 0);  // numLODVertexes
        out.Zeros(32);
        offset += I(mesh.vertices.size());
      }
    }
  }

}

// Textures, $cdmaterials offsets and the skin table.
void WriteTextures(const StudioFixtureDesc& desc, Bytes& out, Strings& strings, StudioFixtureLayout& layout) {
  const auto header = [&](std::size_t at, std::int32_t v) { out.PatchI32(at, v); };
  layout.mdl_textures = out.Size();
  header(204, I(desc.textures.size())), header(208, I(out.Size()));
  for (const std::string& t : desc.textures) {
    strings.Add(out.Size(), out.Size(), t);
    out.I32(0);
    out.Zeros(60);
  }
  header(212, I(desc.cdmaterials.size())), header(216, I(out.Size()));
  for (const std::string& cd : desc.cdmaterials) {
    strings.Add(out.Size(), 0, cd);  // from the header
    out.I32(0);
  }
  std::vector<std::vector<int>> skins = desc.skins;
  std::size_t refs = 0;
  for (const auto& part : desc.bodyparts)
    for (const auto& model : part.models)
      for (const auto& mesh : model.meshes) refs = std::max(refs, static_cast<std::size_t>(mesh.material + 1));
  if (skins.empty()) {
    skins.emplace_back();
    for (std::size_t r = 0; r < refs; ++r) skins.back().push_back(I(r));
  }
  layout.mdl_skins = out.Size();
  header(220, I(skins.front().size())), header(224, I(skins.size())), header(228, I(out.Size()));
  for (const auto& family : skins)
    for (const int t : family) out.I16(static_cast<std::int16_t>(t));
}

std::vector<std::byte> WriteMdl(const StudioFixtureDesc& desc, const std::vector<std::vector<std::size_t>>& model_first,
                                StudioFixtureLayout& layout) {
  Bytes out;
  Strings strings;
  out.Zeros(408);
  const auto header = [&](std::size_t at, std::int32_t v) { out.PatchI32(at, v); };
  std::memcpy(out.out.data(), "IDST", 4);
  header(4, desc.version);
  header(8, desc.checksum);
  for (std::size_t i = 0; i < desc.name.size() && i < 63; ++i) out.out[12 + i] = static_cast<std::byte>(desc.name[i]);
  const glm::vec3 vecs[6] = {desc.eye_position, desc.illum_position, desc.hull_min, desc.hull_max, desc.view_min, desc.view_max};
  for (std::size_t v = 0; v < 6; ++v)
    for (std::size_t k = 0; k < 3; ++k) header(80 + 12 * v + 4 * k, std::bit_cast<std::int32_t>(vecs[v][static_cast<int>(k)]));
  header(152, desc.flags);
  header(332, 1);  // contents: CONTENTS_SOLID
  header(328, std::bit_cast<std::int32_t>(1.0f));  // mass
  strings.Add(308, 0, "default");  // surfacepropindex (from the header)

  layout.mdl_bones = out.Size();
  header(156, I(desc.bones.size())), header(160, I(out.Size()));
  WriteBones(desc, out, strings);

  WriteBodyParts(desc, model_first, out, strings, layout);
  WriteTextures(desc, out, strings, layout);
  out.Align(4);
  layout.mdl_strings = out.Size();
  strings.Write(out);
  out.Align(4);
  header(76, I(out.Size()));  // length
  return out.out;
}

std::vector<std::byte> WriteVvd(const StudioFixtureDesc& desc, const std::vector<StudioFixtureVertex>& all, StudioFixtureLayout& layout) {
  Bytes out;
  out.Zeros(64);
  std::memcpy(out.out.data(), "IDSV", 4);
  out.PatchI32(4, 4);
  out.PatchI32(8, desc.checksum);
  const int lods = desc.lod_fixups ? std::max(desc.num_lods, 2) : desc.num_lods;
  out.PatchI32(12, lods);
  const std::size_t n = all.size(), h = n / 2;
  for (int l = 0; l < lods; ++l) out.PatchI32(16 + 4 * static_cast<std::size_t>(l), I(desc.lod_fixups && l > 0 ? n - h : n));
  std::vector<std::size_t> stored;  // LOD 0 vertex at each stored place
  for (std::size_t i = 0; i < n; ++i) stored.push_back(i);
  layout.vvd_fixups = out.Size();
  out.PatchI32(52, I(out.Size()));
  if (desc.lod_fixups) {
    // Stored: v[h..n) then v[0..h). Fixup 0 (lod 0) copies stored [n-h, n) = v[0..h) first;
    // fixup 1 (lod 1, also used by LOD 1) copies stored [0, n-h) = v[h..n) after it.
    stored.clear();
    for (std::size_t i = h; i < n; ++i) stored.push_back(i);
    for (std::size_t i = 0; i < h; ++i) stored.push_back(i);
    out.PatchI32(48, 2);
    out.I32(0), out.I32(I(n - h)), out.I32(I(h));
    out.I32(1), out.I32(0), out.I32(I(n - h));
  }
  out.Align(16);
  layout.vvd_vertices = out.Size();
  out.PatchI32(56, I(out.Size()));
  for (const std::size_t i : stored) {
    const StudioFixtureVertex& v = all[i];
    for (const float w : v.weights) out.F32(w);
    for (const std::uint8_t b : v.bones) out.U8(b);
    out.U8(static_cast<std::uint8_t>(v.num_bones));
    out.Vec3(v.pos), out.Vec3(v.normal), out.F32(v.uv.x), out.F32(v.uv.y);
  }
  if (desc.tangents) {
    out.Align(16);
    layout.vvd_tangents = out.Size();
    out.PatchI32(60, I(out.Size()));
    for (const std::size_t i : stored) out.F32(all[i].tangent.x), out.F32(all[i].tangent.y), out.F32(all[i].tangent.z), out.F32(all[i].tangent.w);
  }
  return out.out;
}

// One mesh's strip group: vertices in first-use order (as optimize.cpp emits them), indices
// into them, one triangle-list strip.
struct Group {
  std::vector<int> orig;  // group vertex -> mesh vertex
  std::vector<std::uint16_t> indices;
};

Group MakeGroup(const StudioFixtureMesh& mesh) {
  Group g;
  std::map<int, std::uint16_t> at;
  for (const auto& tri : mesh.triangles)
    for (const int v : tri) {
      if (!at.contains(v)) at[v] = static_cast<std::uint16_t>(g.orig.size()), g.orig.push_back(v);
      g.indices.push_back(at[v]);
    }
  return g;
}

std::vector<std::byte> WriteVtx(const StudioFixtureDesc& desc, StudioFixtureLayout& layout) {
  Bytes out;
  out.I32(7), out.I32(24), out.U16(53), out.U16(9), out.I32(3);  // version, vertCacheSize, maxBones per strip/tri/vert
  out.I32(desc.checksum), out.I32(desc.num_lods), out.I32(0);   // checkSum, numLODs, materialReplacementListOffset
  out.I32(I(desc.bodyparts.size())), out.I32(36);               // numBodyParts, bodyPartOffset
  layout.vtx_bodyparts = out.Size();
  // Level by level as optimize.cpp writes them; each parent's offset patched when its children land.
  std::vector<std::size_t> parts, models, lods, meshes, groups, strips;
  std::vector<const StudioFixtureMesh*> mesh_of;
  for (const auto& part : desc.bodyparts) parts.push_back(out.Size()), out.I32(I(part.models.size())), out.I32(0);
  for (std::size_t b = 0; b < desc.bodyparts.size(); ++b) {
    out.PatchI32(parts[b] + 4, I(out.Size()) - I(parts[b]));
    for (std::size_t m = 0; m < desc.bodyparts[b].models.size(); ++m) models.push_back(out.Size()), out.I32(desc.num_lods), out.I32(0);
  }
  std::vector<const StudioFixtureModel*> model_of;
  for (const auto& part : desc.bodyparts)
    for (const auto& model : part.models) model_of.push_back(&model);
  std::vector<const StudioFixtureModel*> lod_model;
  for (std::size_t m = 0; m < models.size(); ++m) {
    out.PatchI32(models[m] + 4, I(out.Size()) - I(models[m]));
    for (int l = 0; l < desc.num_lods; ++l)
      lods.push_back(out.Size()), lod_model.push_back(model_of[m]), out.I32(I(model_of[m]->meshes.size())), out.I32(0), out.F32(static_cast<float>(l) * 40.0f);
  }
  for (std::size_t l = 0; l < lods.size(); ++l) {
    out.PatchI32(lods[l] + 4, I(out.Size()) - I(lods[l]));
    for (const auto& mesh : lod_model[l]->meshes) meshes.push_back(out.Size()), mesh_of.push_back(&mesh), out.I32(1), out.I32(0), out.U8(0);
  }
  std::vector<Group> group_data;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    out.PatchI32(meshes[k] + 4, I(out.Size()) - I(meshes[k]));
    group_data.push_back(MakeGroup(*mesh_of[k]));
    groups.push_back(out.Size());
    out.I32(I(group_data.back().orig.size())), out.I32(0), out.I32(I(group_data.back().indices.size())), out.I32(0);
    out.I32(desc.strips_per_group), out.I32(0), out.U8(0x02);  // STRIPGROUP_IS_HWSKINNED
    if (desc.vtx_topology) out.I32(0), out.I32(0);              // numTopologyIndices, topologyOffset
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    out.PatchI32(groups[g] + 20, I(out.Size()) - I(groups[g]));
    const int triangles = I(group_data[g].indices.size()) / 3;
    for (int s = 0; s < desc.strips_per_group; ++s) {
      const int first = triangles * s / desc.strips_per_group, last = triangles * (s + 1) / desc.strips_per_group;
      if (s == 0) strips.push_back(out.Size());
      out.I32(3 * (last - first)), out.I32(3 * first), out.I32(I(group_data[g].orig.size())), out.I32(0);
      out.I16(static_cast<std::int16_t>(desc.bones.size())), out.U8(0x01), out.I32(0), out.I32(0);  // STRIP_IS_TRILIST
      if (desc.vtx_topology) out.I32(0), out.I32(0);
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    out.PatchI32(groups[g] + 4, I(out.Size()) - I(groups[g]));
    if (g == 0) layout.vtx_first_vertices = out.Size();
    for (const int v : group_data[g].orig) {
      const StudioFixtureVertex& sv = mesh_of[g]->vertices[static_cast<std::size_t>(v)];
      out.U8(0), out.U8(1), out.U8(2), out.U8(static_cast<std::uint8_t>(sv.num_bones));
      out.U16(static_cast<std::uint16_t>(v));
      for (const std::uint8_t b : sv.bones) out.U8(b);
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    out.PatchI32(groups[g] + 12, I(out.Size()) - I(groups[g]));
    if (g == 0) layout.vtx_first_indices = out.Size();
    for (const std::uint16_t i : group_data[g].indices) out.U16(i);
  }
  // The material replacement lists, one per LOD, none replaced.
  out.PatchI32(24, I(out.Size()));
  for (int l = 0; l < desc.num_lods; ++l) out.I32(0), out.I32(0);
  if (!groups.empty()) layout.vtx_first_strip_group = groups[0], layout.vtx_first_strip = strips[0];
  return out.out;
}

}  // namespace

StudioFixture WriteStudioModel(const StudioFixtureDesc& desc) {
  StudioFixture f;
  std::vector<std::vector<std::size_t>> model_first;
  const auto all = AllVertices(desc, model_first);
  f.mdl = WriteMdl(desc, model_first, f.layout);
  f.vvd = WriteVvd(desc, all, f.layout);
  f.vtx = WriteVtx(desc, f.layout);
  return f;
}

std::vector<StudioFixtureFile> StudioFixtureFiles(const std::string& mdl_path, const StudioFixture& fixture) {
  const std::string base = mdl_path.size() >= 4 ? mdl_path.substr(0, mdl_path.size() - 4) : mdl_path;
  return {{mdl_path, &fixture.mdl}, {base + ".vvd", &fixture.vvd}, {base + ".dx90.vtx", &fixture.vtx}};
}

bool WriteStudioFixtureFiles(const std::filesystem::path& folder, const std::string& mdl_path, const StudioFixture& fixture) {
  for (const StudioFixtureFile& f : StudioFixtureFiles(mdl_path, fixture)) {
    const std::filesystem::path path = folder / f.name;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(f.bytes->data()), static_cast<std::streamsize>(f.bytes->size()));
    if (!out) return false;
  }
  return true;
}

StudioFixtureMesh CubeMesh(float half, int material, glm::vec3 center) {
  // Per face: outward normal n and axes u, v with u x v = n; corners c0..c3 counter-clockwise
  // from the front, so the triangles (0,2,1), (0,3,2) are clockwise, as studiomdl stores them.
  const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  const std::array<std::array<glm::vec3, 3>, 6> faces{{{X, Y, Z}, {-X, Z, Y}, {Y, Z, X}, {-Y, X, Z}, {Z, X, Y}, {-Z, Y, X}}};
  StudioFixtureMesh mesh;
  mesh.material = material;
  for (const auto& [n, u, v] : faces) {
    const int first = I(mesh.vertices.size());
    const std::array<glm::vec2, 4> corners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    for (const glm::vec2 c : corners) {
      StudioFixtureVertex vertex;
      vertex.pos = center + half * (n + c.x * u + c.y * v);
      vertex.normal = n;
      vertex.uv = {(c.x + 1) / 2, (1 - c.y) / 2};
      vertex.tangent = glm::vec4(u, 1);
      mesh.vertices.push_back(vertex);
    }
    mesh.triangles.push_back({first, first + 2, first + 1});
    mesh.triangles.push_back({first, first + 3, first + 2});
  }
  return mesh;
}

StudioFixtureDesc CubeModelDesc(float half) {
  StudioFixtureDesc desc;
  desc.flags = 0x10;  // STUDIOHDR_FLAGS_STATIC_PROP
  desc.hull_min = desc.view_min = glm::vec3(-half);
  desc.hull_max = desc.view_max = glm::vec3(half);
  desc.illum_position = glm::vec3(0, 0, 1);
  desc.bodyparts = {{"body", {{"cube", {CubeMesh(half)}}}}};
  return desc;
}

StudioFixture WriteCubeModel(float half) { return WriteStudioModel(CubeModelDesc(half)); }

StudioFixtureDesc TwoBodyPartsDesc() {
  StudioFixtureDesc desc = CubeModelDesc(16.0f);
  desc.name = "test/twoparts.mdl";
  desc.textures = {"cube", "hat", "cube_red"};
  desc.bodyparts.push_back({"hat", {{"hat", {CubeMesh(4.0f, 1, glm::vec3(0, 0, 24))}}, {"none", {}}}});
  desc.skins = {{0, 1}, {2, 1}};
  return desc;
}

StudioFixtureDesc TwoBoneDesc() {
  StudioFixtureDesc desc;
  desc.name = "test/twobone.mdl";
  desc.bones = {{"root", -1, glm::vec3(0), glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)),
                 std::array<float, 12>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}},
                {"arm", 0, glm::vec3(10, 0, 0), glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)),
                 std::array<float, 12>{1, 0, 0, -10, 0, 1, 0, 0, 0, 0, 1, 0}}};
  StudioFixtureMesh mesh;
  const auto vertex = [](glm::vec3 pos, glm::vec3 normal, std::array<float, 3> w, std::array<std::uint8_t, 3> b, int n) {
    StudioFixtureVertex v;
    v.pos = pos, v.normal = normal, v.weights = w, v.bones = b, v.num_bones = n;
    return v;
  };
  mesh.vertices = {vertex({12, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, 1), vertex({0, 2, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 0}, 1),
                   vertex({10, 0, 5}, {0, 0, 1}, {0.75f, 0.25f, 0}, {1, 0, 0}, 2), vertex({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 0}, 1)};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  desc.bodyparts = {{"body", {{"arm", {mesh}}}}};
  return desc;
}

}  // namespace p9::test
