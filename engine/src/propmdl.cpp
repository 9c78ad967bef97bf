// A studiomdl model as a prop's ModelMesh: the studio library reads and skins it, this file finds
// its materials as studiorender does (CStudioRender's $cdmaterials search, studiorender/r_studio.cpp
// FindMaterial over each cdmaterials folder in order).
#include <memory>
#include <set>

#include "engine/props.h"
#include "studio/studiomodel.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

// "materials/models/props/crate.vmt" -> "models/props/crate" (IMaterialSystem::FindMaterial's name).
std::string MaterialName(std::string path) {
  constexpr std::string_view kPrefix = "materials/", kSuffix = ".vmt";
  if (HasPrefixIgnoreCase(path, kPrefix)) path.erase(0, kPrefix.size());
  if (HasSuffixIgnoreCase(path, kSuffix)) path.resize(path.size() - kSuffix.size());
  return path;
}

}  // namespace

std::optional<ModelMesh> LoadMdlModel(const FileSystem& files, const std::string& mdl_path, int skin, Diagnostics& diagnostics) {
  const std::optional<StudioModelData> model = LoadStudioModel(files, mdl_path, diagnostics);
  if (!model) return std::nullopt;
  const std::optional<StudioDrawMesh> drawn = BuildStudioDrawMesh(*model, skin, diagnostics);
  if (!drawn) return std::nullopt;
  ModelMesh mesh;
  mesh.vertices.reserve(drawn->vertices.size());
  for (const StudioDrawVertex& v : drawn->vertices) mesh.vertices.push_back({v.pos, v.normal, v.uv, v.vvd_index, v.tangent});  // VVD tangents (w = 0 without: computed)
  mesh.indices = drawn->indices;
  mesh.bounds_min = drawn->bounds_min;
  mesh.bounds_max = drawn->bounds_max;
  std::set<std::string> missing;
  for (const StudioDrawBatch& b : drawn->batches) {
    std::string material;
    if (const std::optional<std::string> found = ResolveStudioMaterial(model->mdl, b.texture, files)) {
      material = MaterialName(*found);
    } else {
      const std::vector<std::string> candidates = StudioMaterialCandidates(model->mdl, b.texture);
      material = candidates.empty() ? std::string() : MaterialName(candidates.front());
      missing.insert(material.empty() ? "texture " + std::to_string(b.texture) : material);
    }
    mesh.batches.push_back({material, b.first_index, b.index_count});
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + QuoteForMessage(m);
    diagnostics.Warning({mdl_path, 0, 0}, "materials not found in any $cdmaterials folder (drawn as the error material): " + list);
  }
  mesh.studio = std::make_shared<const StudioModelData>(std::move(*model));
  if (mesh.indices.empty()) {
    diagnostics.Error({mdl_path, 0, 0}, "the model has no triangles in LOD 0 of body group 0");
    return std::nullopt;
  }
  return mesh;
}

}  // namespace p9
