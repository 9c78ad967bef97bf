// LoadBspMapSource: a compiled BSP becomes the same MapSource parallax9's own compile does.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/bspmap.h"
#include "engine/bsplighting.h"
#include "engine/camera.h"
#include "engine/sky.h"
#include "entitykeys.h"
#include "vbsp/vpd.h"

namespace p9 {
namespace {

// The world box the unit-box rows map onto [0,1]^3, for modes forced from an OBB (sphere, aabb).
bool BoundsOfRows(const std::array<glm::dvec4, 3>& rows, glm::dvec3& lo, glm::dvec3& hi) {
  glm::dmat3 m(0.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = rows[static_cast<std::size_t>(r)][c];
  if (std::abs(glm::determinant(m)) < 1e-12) return false;
  const glm::dmat3 inverse = glm::inverse(m);
  const glm::dvec3 t(rows[0].w, rows[1].w, rows[2].w);
  lo = glm::dvec3(1e300), hi = glm::dvec3(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 u(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::dvec3 p = inverse * (u - t);
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  return true;
}

// The sample's material's parallax keys (ReadEnvmapParallaxKeys: the VDC or Mapbase convention),
// each problem a warning naming the pakfile entry. Not corrected: the sample keeps mode none.
void ParallaxFromPatches(const BspMap& map, const BspCubemapSample& sample, VpdData& vpd, Diagnostics& diagnostics) {
  const BspPatchedMaterial* m = SampleMaterial(map, sample);
  if (m == nullptr) return;
  const EnvmapParallaxKeys keys = m->Parallax();
  const SourceLocation where{map.path.string() + " pakfile materials/" + m->name + ".vmt", 0, 0};
  for (const std::string& problem : keys.problems) diagnostics.Warning(where, problem + " (" + vpd.name + ")");
  if (!keys.Corrected()) return;
  vpd.obb_rows = keys.rows;
  vpd.origin = keys.origin;
  vpd.mode = ParallaxMode::kObb;
  vpd.volume_name = m->name;
  if (!BoundsOfRows(vpd.obb_rows, vpd.aabb_min, vpd.aabb_max)) vpd.volume_name.clear();  // singular rows: no box to force modes from
}

}  // namespace

VmfMap BspEntitiesAsVmf(const BspMap& map) {
  VmfMap out;
  out.file = map.path.string();
  for (std::size_t i = 0; i < map.file.entities.size(); ++i) {
    const BspEntity& e = map.file.entities[i];
    VmfEntity v;
    v.classname = std::string(e.Get("classname"));
    const auto id = ParseFiniteNumber(e.Get("hammerid"));
    const bool in_range = id && *id == std::floor(*id) && *id >= std::numeric_limits<int>::min() && *id <= std::numeric_limits<int>::max();
    v.id = in_range ? static_cast<int>(*id) : static_cast<int>(i);  // a cast of 1e10 would be undefined
    for (const auto& [key, value] : e.keys) v.keys.push_back({key, value});
    if (EqualsIgnoreCase(v.classname, "worldspawn"))
      out.world = std::move(v);
    else
      out.entities.push_back(std::move(v));
  }
  return out;
}

namespace {

// Which entity draws each drawn face: model 0's faces are the world's (VBSP has merged
// func_detail into it), model N's the entity whose "model" is "*N" (Source: a brush entity's
// model_t). Faces of a model no entity names are not drawn, as in the engine. A map without
// LUMP_MODELS draws every face as the world's.
struct FaceOwners {
  std::vector<int> model_of_face;      // per BspFile face; -1: in no model
  std::vector<const VmfEntity*> entity_of_model;  // per model; null: none names it
};

FaceOwners OwnersOf(const BspFile& file, const VmfMap& map) {
  FaceOwners out;
  out.model_of_face.assign(file.faces.size(), file.models.empty() ? 0 : -1);
  for (std::size_t m = 0; m < file.models.size(); ++m) {
    const BspModel& model = file.models[m];
    for (std::int64_t f = model.firstface; f < std::int64_t{model.firstface} + model.numfaces; ++f)
      if (f >= 0 && f < static_cast<std::int64_t>(file.faces.size()) && out.model_of_face[static_cast<std::size_t>(f)] < 0)
        out.model_of_face[static_cast<std::size_t>(f)] = static_cast<int>(m);
  }
  out.entity_of_model.assign(std::max<std::size_t>(file.models.size(), 1), nullptr);
  out.entity_of_model[0] = &map.world;
  for (const VmfEntity& e : map.entities) {
    const std::string_view model = e.GetOr("model", "");
    if (model.size() < 2 || model[0] != '*') continue;
    const auto n = ParseFiniteNumber(model.substr(1));
    if (!n || *n < 1 || *n >= static_cast<double>(out.entity_of_model.size()) || *n != std::floor(*n)) continue;
    const auto index = static_cast<std::size_t>(*n);
    if (out.entity_of_model[index] == nullptr) out.entity_of_model[index] = &e;
  }
  return out;
}

// A brush entity's model-to-world transform: its "angles" (Source's AngleMatrix) then its
// "origin"; VBSP moved the entity's brushes to be relative to that origin.
struct Placement {
  glm::dmat3 rotation{1.0};
  glm::dvec3 origin{0.0};
};

Placement PlacementOf(const VmfEntity& e) {
  Placement p;
  if (EqualsIgnoreCase(e.classname, "worldspawn")) return p;
  p.origin = detail::ParseTripleKey(e.GetOr("origin", "")).value_or(glm::dvec3(0.0));
  p.rotation = AngleMatrix(detail::ParseTripleKey(e.GetOr("angles", "")).value_or(glm::dvec3(0.0)));
  return p;
}

DrawOwner OwnerOf(const VmfEntity& e) { return {e.classname, std::string(e.GetOr("targetname", "")), e.id}; }

// One part per drawing entity (the world first, then the brush entities in model order), each
// batched by material; returns each triangle's lightmap coordinates in the order BuildWorld reads
// them (parts, batches, triangles), empty without a page.
std::vector<std::array<glm::vec2, 3>> BuildParts(const BspMap& map, const VmfMap& entities, const BspLightmapPage* page, MapSource& source) {
  const FaceOwners owners = OwnersOf(map.file, entities);
  std::vector<std::vector<std::size_t>> faces_of_model(owners.entity_of_model.size());
  for (std::size_t f = 0; f < map.faces.size(); ++f) {
    const int model = owners.model_of_face[static_cast<std::size_t>(map.faces[f].face)];
    if (model >= 0 && owners.entity_of_model[static_cast<std::size_t>(model)] != nullptr) faces_of_model[static_cast<std::size_t>(model)].push_back(f);
  }
  std::vector<std::array<glm::vec2, 3>> uvs;
  for (std::size_t m = 0; m < faces_of_model.size(); ++m) {
    if (faces_of_model[m].empty()) continue;
    const VmfEntity& entity = *owners.entity_of_model[m];
    const Placement place = PlacementOf(entity);
    std::map<std::string, std::vector<std::size_t>> by_material;
    std::vector<std::string> order;
    for (std::size_t f : faces_of_model[m]) {
      auto [it, added] = by_material.try_emplace(map.faces[f].material);
      if (added) order.push_back(map.faces[f].material);
      it->second.push_back(f);
    }
    WorldPart part{OwnerOf(entity), {}};
    WorldMesh& mesh = part.mesh;
    for (const std::string& material : order) {
      MeshBatch batch{material, static_cast<std::uint32_t>(mesh.indices.size()), 0};
      for (std::size_t f : by_material[material]) {
        const BspDrawFace& face = map.faces[f];
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        const BspTexinfo& texinfo = map.file.texinfo[static_cast<std::size_t>(map.file.faces[static_cast<std::size_t>(face.face)].texinfo)];
        for (const BspFaceVertex& v : face.vertices) {
          const glm::dvec3 normal = place.rotation * glm::dvec3(v.normal);  // the texinfo's axes turn with the model
          const glm::vec4 tangent = SideTangent(place.rotation * glm::dvec3(texinfo.texture_vecs[0]), place.rotation * glm::dvec3(texinfo.texture_vecs[1]), normal);
          mesh.vertices.push_back({glm::vec3(place.rotation * glm::dvec3(v.position) + place.origin), glm::vec3(normal), v.uv, tangent, v.alpha});
        }
        for (std::size_t i = 0; i + 2 < face.indices.size(); i += 3) {
          for (std::size_t k = 0; k < 3; ++k) mesh.indices.push_back(base + face.indices[i + k]);
          if (page != nullptr)
            uvs.push_back({page->uvs[f][face.indices[i]], page->uvs[f][face.indices[i + 1]], page->uvs[f][face.indices[i + 2]]});
        }
      }
      batch.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - batch.first_index;
      mesh.batches.push_back(std::move(batch));
    }
    source.world.push_back(std::move(part));
  }
  return uvs;
}

}  // namespace

std::optional<MapSource> LoadBspMapSource(BspMap& map, const BspLoadOptions& options, IMaterialSystem& materials, Diagnostics& diagnostics) {
  FileSystem& files = materials.GetFileSystem();
  if (map.pakfile) files.AddPakfile(map.pakfile);  // the archive ReadBspMap opened, shared, not a second copy
  if (!options.rebuilt.empty())
    if (const std::string e = files.AddDirectory(options.rebuilt, FileSystem::kHead); !e.empty()) {
      diagnostics.Error({options.rebuilt.string(), 0, 0}, e);
      return std::nullopt;
    }
  ResolvePatchedMaterials(map, files, diagnostics);  // bases only the game holds, now it is mounted
  MapSource source;
  source.map = BspEntitiesAsVmf(map);
  source.compiled.name = map.name;
  for (const BspCubemapSample& sample : map.cubemaps) {
    VpdData vpd;
    vpd.name = CubemapName(glm::dvec3(sample.origin));
    vpd.origin = glm::dvec3(sample.origin);
    vpd.size = sample.size;
    vpd.auto_mode = false;
    ParallaxFromPatches(map, sample, vpd, diagnostics);
    ITexture* texture = materials.FindTexture(sample.texture, TEXTURE_GROUP_CUBE_MAP, true, static_cast<int>(TEXTUREFLAGS_PARALLAX_CUBEMAP));
    ICubemapTexture* cubemap = GetCubemapInterface(texture);
    if (cubemap != nullptr) cubemap->SetParallaxParams(ParallaxParamsFromVpd(vpd));
    source.compiled.cubemaps.push_back({std::move(vpd), texture, cubemap});
  }
  std::string error;
  std::optional<BspLightmapPage> page = BuildBspLightmap(map.file, map.faces, error);
  if (!page) diagnostics.Warning({map.path.string(), 0, 0}, "the map's lightmaps: " + error + "; the world is lit from its light entities instead");
  std::vector<std::array<glm::vec2, 3>> uvs = BuildParts(map, source.map, page ? &*page : nullptr, source);
  source.sky = LoadSkySource(map, source.map, page ? &*page : nullptr, diagnostics);  // the 3D skybox reads the same page
  // A map VRAD lit brings its models' light; one without it keeps the light entities'.
  const BspLightingSource lighting = page ? page->summary.source : SummarizeBspLighting(map.file).source;
  if (const BspLighting* lit = ChosenLighting(map.file, lighting, nullptr); lit && !lit->Empty())
    source.model_lighting = std::make_shared<BspModelLighting>(map.file, lighting);
  if (page) {
    source.lightmap = std::move(page->page);  // the texels move on to the scene's lightmap texture
    source.lightmap->uvs = std::move(uvs);
  }
  source.static_props = CollectStaticProps(map.file.static_props, map.path.string(), files, diagnostics);
  if (lighting != BspLightingSource::kNone) source.vhv_prefix = lighting == BspLightingSource::kHdr ? "sp_hdr_" : "sp_";
  return source;
}

}  // namespace p9
