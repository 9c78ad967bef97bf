// `parallax9 inspect MODEL.mdl [--game DIR]... [--json]`: what studiorender would draw of a model
// (docs/studio.md, "inspect").
#include "inspect_mdl.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>

#include "command.h"
#include "error_style.h"
#include "studio/studiomodel.h"

namespace p9::tools {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The model's name inside a game ("models/x/y.mdl": from its last `models` folder on) and the
// folder that holds that tree; a model outside any `models` folder is named by its file name in
// its own folder.
struct GamePath {
  std::filesystem::path root;
  std::string relative;
};

GamePath SplitGamePath(const std::filesystem::path& file) {
  const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
  std::vector<std::filesystem::path> parts(absolute.begin(), absolute.end());
  for (std::size_t i = parts.size(); i-- > 1;) {
    if (Lower(parts[i - 1].string()) != "models") continue;
    std::filesystem::path root, relative;
    for (std::size_t k = 0; k + 1 < i; ++k) root /= parts[k];
    for (std::size_t k = i - 1; k < parts.size(); ++k) relative /= parts[k];
    return {root, relative.generic_string()};
  }
  return {absolute.parent_path(), absolute.filename().string()};
}

struct ModelView {
  glm::vec3 min{0}, max{0};
  std::vector<std::optional<std::string>> materials;  // resolved, by texture
};

nlohmann::ordered_json Vec(const glm::vec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

// Texture index of a mesh under skin family 0 (the "materials" entry it draws with).
int MeshTexture(const MdlFile& mdl, const StudioMesh& mesh) {
  return mdl.skins.empty() ? mesh.material : mdl.skins[0][static_cast<std::size_t>(mesh.material)];
}

std::size_t MeshTriangles(const VtxMesh& mesh) {
  std::size_t n = 0;
  for (const VtxStripGroup& g : mesh.strip_groups) n += StudioStripGroupTriangles(g);
  return n;
}

nlohmann::ordered_json Json(const StudioModelData& m, const ModelView& view) {
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < m.mdl.bodyparts.size(); ++b) {
    nlohmann::ordered_json models = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < m.mdl.bodyparts[b].models.size(); ++j) {
      const StudioModel& model = m.mdl.bodyparts[b].models[j];
      const VtxModelLod& lod = m.vtx.bodyparts[b].models[j].lods[0];
      nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
      std::size_t triangles = 0;
      for (std::size_t k = 0; k < model.meshes.size(); ++k) {
        const std::size_t t = MeshTriangles(lod.meshes[k]);
        triangles += t;
        meshes.push_back({{"material", MeshTexture(m.mdl, model.meshes[k])}, {"triangles", t}});
      }
      models.push_back({{"name", model.name}, {"vertices", model.num_vertices}, {"triangles", triangles}, {"meshes", meshes}});
    }
    parts.push_back({{"name", m.mdl.bodyparts[b].name}, {"models", models}});
  }
  nlohmann::ordered_json materials = nlohmann::ordered_json::array();
  for (std::size_t t = 0; t < view.materials.size(); ++t) {
    if (view.materials[t])
      materials.push_back(*view.materials[t]);
    else
      materials.push_back({{"name", m.mdl.textures[t]}, {"missing", true}});
  }
  return {{"format", "mdl"}, {"version", m.mdl.version}, {"name", m.mdl.name}, {"checksum", m.mdl.checksum},
          {"flags", m.mdl.flags}, {"bones", m.mdl.bones.size()}, {"bounds", {Vec(view.min), Vec(view.max)}},
          {"bodyparts", parts}, {"materials", materials}, {"skins", m.mdl.skins.size()}};
}

void PrintText(const StudioModelData& m, const ModelView& view) {
  std::printf("%s: studio model '%s', version %d, checksum %d, flags 0x%X, %zu bones, %zu body parts, %zu textures, %zu skins\n",
              m.mdl_path.c_str(), m.mdl.name.c_str(), m.mdl.version, m.mdl.checksum, static_cast<unsigned>(m.mdl.flags),
              m.mdl.bones.size(), m.mdl.bodyparts.size(), m.mdl.textures.size(), m.mdl.skins.size());
  std::printf("  bounds (%g %g %g) to (%g %g %g)\n", view.min.x, view.min.y, view.min.z, view.max.x, view.max.y, view.max.z);
  for (std::size_t b = 0; b < m.mdl.bodyparts.size(); ++b) {
    std::printf("  bodypart %zu '%s'\n", b, m.mdl.bodyparts[b].name.c_str());
    for (std::size_t j = 0; j < m.mdl.bodyparts[b].models.size(); ++j) {
      const StudioModel& model = m.mdl.bodyparts[b].models[j];
      const VtxModelLod& lod = m.vtx.bodyparts[b].models[j].lods[0];
      std::size_t triangles = 0;
      for (const VtxMesh& mesh : lod.meshes) triangles += MeshTriangles(mesh);
      std::printf("    model %zu '%s': %d vertices, %zu triangles, %zu meshes\n", j, model.name.c_str(), model.num_vertices, triangles,
                  model.meshes.size());
    }
  }
  for (std::size_t t = 0; t < view.materials.size(); ++t)
    std::printf("  material %zu: %s\n", t, view.materials[t] ? view.materials[t]->c_str() : (m.mdl.textures[t] + " (missing)").c_str());
}

}  // namespace

bool IsMdlPath(const std::string& path) { return Lower(std::filesystem::path(path).extension().string()) == ".mdl"; }

int RunInspectMdl(const std::string& path, bool json, const std::vector<std::string>& games) {
  if (const std::string problem = InputProblem(path, false); !problem.empty()) {
    std::fprintf(stderr, "%s: error: cannot read: %s\n", path.c_str(), problem.c_str());
    return kExitFailed;
  }
  Diagnostics diagnostics;
  const GamePath where = SplitGamePath(path);
  // The siblings next to the .mdl first, then the games' copies; materials in the games, or in
  // the model's own tree when no game is given.
  FileSystem files, materials;
  if (const std::string e = files.AddDirectory(where.root); !e.empty()) diagnostics.Error({path, 0, 0}, e);
  for (const std::string& game : games) {
    static_cast<void>(files.AddGame(game, diagnostics));  // reported by AddGame
    static_cast<void>(materials.AddGame(game, diagnostics));
  }
  // The same folder as `files` has, whose problem is reported above.
  if (games.empty()) static_cast<void>(materials.AddDirectory(where.root));
  std::optional<StudioModelData> model;
  if (!diagnostics.HasErrors()) model = LoadStudioModel(files, where.relative, diagnostics);
  ModelView view;
  if (model) {
    const auto vertices = StudioBindPoseVertices(*model);
    if (!vertices.empty()) {
      view.min = glm::vec3(std::numeric_limits<float>::max());
      view.max = glm::vec3(std::numeric_limits<float>::lowest());
      for (const StudioDrawVertex& v : vertices) view.min = glm::min(view.min, v.pos), view.max = glm::max(view.max, v.pos);
    }
    for (std::size_t t = 0; t < model->mdl.textures.size(); ++t) {
      view.materials.push_back(ResolveStudioMaterial(model->mdl, static_cast<int>(t), materials));
      if (!view.materials.back())
        diagnostics.Warning({where.relative, 0, 0}, "material " + QuoteForMessage(model->mdl.textures[t]) + " is in none of the " +
                                                        std::to_string(model->mdl.cdmaterials.size()) + " $cdmaterials folders");
    }
  }
  // Messages name the files as found (the loose path, or the game's archive entry), not the
  // names the filesystem was asked for.
  for (Diagnostic d : diagnostics.All()) {
    if (const auto found = files.Find(d.where.file)) d.where.file = found->origin;
    std::fprintf(stderr, "%s\n", d.ToString().c_str());
  }
  if (!model) return kExitFailed;
  if (json)
    std::printf("%s\n", Json(*model, view).dump(2).c_str());
  else
    PrintText(*model, view);
  return diagnostics.HasErrors() ? kExitFailed : kExitOk;
}

}  // namespace p9::tools
