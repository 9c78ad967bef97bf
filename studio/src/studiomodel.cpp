// The three files together (Source: mdlcache's checksum checks, studiorender's mesh build and
// LoadMaterials). docs/studio.md.
#include "studio/studiomodel.h"

#include <algorithm>
#include <cctype>

#include "filesystem/filedata.h"
#include "reader.h"

namespace p9 {
namespace {

using studio::OutOfRange;

struct Names {
  std::string mdl, vvd, vtx;
};

// "models/x.mdl" -> "models/x" (a name without ".mdl" is kept whole).
std::string StripMdl(std::string_view path) {
  std::string s(path);
  if (s.size() >= 4) {
    std::string tail = s.substr(s.size() - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (tail == ".mdl") s.resize(s.size() - 4);
  }
  return s;
}

void Error(Diagnostics& d, const std::string& file, const std::string& message) { d.Error({file, 0, 0}, message); }

bool CheckChecksums(const StudioModelData& m, const Names& n, Diagnostics& d) {
  if (m.mdl.checksum == m.vvd.checksum && m.mdl.checksum == m.vtx.checksum) return true;
  // studiorender refuses the model (mdlcache: "Error Vertex File for '%s' checksum %d should be %d").
  Error(d, n.mdl, "checksums differ: " + n.mdl + " has " + std::to_string(m.mdl.checksum) + ", " + n.vvd + " has " +
                      std::to_string(m.vvd.checksum) + ", " + n.vtx + " has " + std::to_string(m.vtx.checksum) +
                      " (the files are from different compiles)");
  return false;
}

bool CheckVertices(const StudioModelData& m, const Names& n, Diagnostics& d) {
  const auto bones = static_cast<std::int64_t>(m.mdl.bones.size());
  for (std::size_t i = 0; i < m.vvd.vertices.size(); ++i) {
    const VvdVertex& v = m.vvd.vertices[i];
    for (int k = 0; k < v.num_bones; ++k) {
      if (v.bones[static_cast<std::size_t>(k)] >= bones) {
        Error(d, n.vvd, "vertex " + std::to_string(i) + " weight " + std::to_string(k) + ": " +
                            OutOfRange("bone", v.bones[static_cast<std::size_t>(k)], bones, "bones in " + n.mdl));
        return false;
      }
    }
  }
  const auto vertices = static_cast<std::int64_t>(m.vvd.vertices.size());
  for (std::size_t b = 0; b < m.mdl.bodyparts.size(); ++b) {
    for (std::size_t j = 0; j < m.mdl.bodyparts[b].models.size(); ++j) {
      const StudioModel& model = m.mdl.bodyparts[b].models[j];
      if (static_cast<std::int64_t>(model.vertex_index) + model.num_vertices > vertices) {
        Error(d, n.mdl, "bodypart " + std::to_string(b) + " model " + std::to_string(j) + ": vertices " + std::to_string(model.vertex_index) +
                            "+" + std::to_string(model.num_vertices) + " are out of range (" + n.vvd + " has " + std::to_string(vertices) +
                            " LOD 0 vertices)");
        return false;
      }
    }
  }
  return true;
}

bool CheckMesh(const StudioMesh& mesh, const VtxMesh& vmesh, const std::string& where, const Names& n, Diagnostics& d) {
  for (std::size_t g = 0; g < vmesh.strip_groups.size(); ++g) {
    const auto& verts = vmesh.strip_groups[g].vertices;
    for (std::size_t v = 0; v < verts.size(); ++v) {
      if (verts[v].orig_mesh_vert_id >= mesh.num_vertices) {
        Error(d, n.vtx, where + " stripgroup " + std::to_string(g) + " vertex " + std::to_string(v) + ": " +
                            OutOfRange("origMeshVertID", verts[v].orig_mesh_vert_id, mesh.num_vertices, "vertices in the mesh of " + n.mdl));
        return false;
      }
    }
  }
  return true;
}

// The VTX hierarchy mirrors the MDL's body parts, models and meshes (every LOD has each mesh).
bool CheckHierarchy(const StudioModelData& m, const Names& n, Diagnostics& d) {
  const auto count_error = [&](const std::string& where, const char* what, std::size_t vtx, std::size_t mdl) {
    Error(d, n.vtx, where + std::to_string(vtx) + " " + what + ", " + n.mdl + " has " + std::to_string(mdl));
    return false;
  };
  if (m.vtx.bodyparts.size() != m.mdl.bodyparts.size()) return count_error("", "body parts", m.vtx.bodyparts.size(), m.mdl.bodyparts.size());
  for (std::size_t b = 0; b < m.mdl.bodyparts.size(); ++b) {
    const auto& models = m.mdl.bodyparts[b].models;
    const auto& vmodels = m.vtx.bodyparts[b].models;
    const std::string part = "bodypart " + std::to_string(b);
    if (vmodels.size() != models.size()) return count_error(part + ": ", "models", vmodels.size(), models.size());
    for (std::size_t j = 0; j < models.size(); ++j) {
      const std::string model = part + " model " + std::to_string(j);
      if (vmodels[j].lods.empty()) {
        Error(d, n.vtx, model + ": no LODs (LOD 0 is drawn)");
        return false;
      }
      for (std::size_t l = 0; l < vmodels[j].lods.size(); ++l) {
        const auto& vmeshes = vmodels[j].lods[l].meshes;
        const std::string lod = model + " lod " + std::to_string(l);
        if (vmeshes.size() != models[j].meshes.size()) return count_error(lod + ": ", "meshes", vmeshes.size(), models[j].meshes.size());
        for (std::size_t k = 0; k < vmeshes.size(); ++k)
          if (!CheckMesh(models[j].meshes[k], vmeshes[k], lod + " mesh " + std::to_string(k), n, d)) return false;
      }
    }
  }
  return true;
}

// `m`: the .mdl already read (an error reported when it could not be).
std::optional<StudioModelData> Load(std::string mdl_path, const Names& n, std::optional<MdlFile> m, std::span<const std::byte> vvd,
                                    std::span<const std::byte> vtx, Diagnostics& d) {
  auto v = ReadVvd(vvd, n.vvd, d);
  auto x = ReadVtx(vtx, n.vtx, d);
  if (!m || !v || !x) return std::nullopt;
  StudioModelData data{std::move(mdl_path), std::move(*m), std::move(*v), std::move(*x)};
  if (!CheckChecksums(data, n, d) || !CheckVertices(data, n, d) || !CheckHierarchy(data, n, d)) return std::nullopt;
  return data;
}

}  // namespace

std::optional<StudioModelData> LoadStudioModelFromBytes(std::string mdl_path, std::span<const std::byte> mdl, std::span<const std::byte> vvd,
                                                        std::span<const std::byte> vtx, Diagnostics& d) {
  const std::string base = StripMdl(mdl_path);
  const Names names{mdl_path, base + ".vvd", base + ".dx90.vtx"};
  auto model = ReadMdl(mdl, names.mdl, d);
  return Load(std::move(mdl_path), names, std::move(model), vvd, vtx, d);
}

std::optional<StudioModelData> LoadStudioModel(const FileSystem& fs, std::string_view mdl_path, Diagnostics& d) {
  const std::string base = StripMdl(mdl_path);
  Names names{std::string(mdl_path), base + ".vvd", base + ".dx90.vtx"};
  const auto read = [&](const std::string& name, bool report) -> std::optional<std::vector<std::byte>> {
    FileData file = fs.ReadFile(name);
    if (file.Ok()) return std::move(file.bytes);
    if (report || file.status == ReadStatus::kError)
      Error(d, name, file.status == ReadStatus::kError ? file.error : "not found in the game's search paths");
    return std::nullopt;
  };
  auto mdl = read(names.mdl, true);
  if (!mdl) return std::nullopt;
  // The .mdl first: a file that is no model says so before its siblings are looked for.
  auto model = ReadMdl(*mdl, names.mdl, d);
  if (!model) return std::nullopt;
  auto vvd = read(names.vvd, true);
  std::optional<std::vector<std::byte>> vtx;
  // Source SDK 2013 reads NAME.dx90.vtx at DX9 levels; later branches write NAME.vtx; studiomdl
  // writes the same strips into .dx80.vtx and .sw.vtx as well.
  for (const char* ext : {".dx90.vtx", ".vtx", ".dx80.vtx", ".sw.vtx"}) {
    vtx = read(base + ext, false);
    if (vtx) {
      names.vtx = base + ext;
      break;
    }
  }
  if (!vtx) Error(d, names.vtx, "not found in the game's search paths (nor " + base + ".vtx, .dx80.vtx or .sw.vtx)");
  if (!vvd || !vtx) return std::nullopt;
  return Load(std::string(mdl_path), names, std::move(model), *vvd, *vtx, d);
}

std::vector<std::string> StudioMaterialCandidates(const MdlFile& mdl, int texture) {
  std::vector<std::string> out;
  if (texture < 0 || static_cast<std::size_t>(texture) >= mdl.textures.size()) return out;
  const auto forward = [](std::string s) {
    std::replace(s.begin(), s.end(), '\\', '/');
    if (!s.empty() && s.front() == '/') s.erase(0, 1);  // "This prevents filenames like /models/blah.vmt"
    return s;
  };
  const std::string name = forward(mdl.textures[static_cast<std::size_t>(texture)]);
  for (const std::string& cd : mdl.cdmaterials) {
    std::string folder = forward(cd);
    if (!folder.empty() && folder.back() != '/') folder += '/';  // V_ComposeFileName's V_AppendSlash
    out.push_back("materials/" + folder + name + ".vmt");
  }
  return out;
}

std::optional<std::string> ResolveStudioMaterial(const MdlFile& mdl, int texture, const FileSystem& fs) {
  for (const std::string& candidate : StudioMaterialCandidates(mdl, texture))
    if (fs.Exists(candidate)) return candidate;
  return std::nullopt;
}

}  // namespace p9
