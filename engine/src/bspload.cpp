// LoadBspMapSource: a compiled BSP becomes the same MapSource parallax9's own compile does.
#include <algorithm>
#include <map>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/bspmap.h"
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

VmfMap EntitiesAsVmf(const BspMap& map) {
  VmfMap out;
  out.file = map.path.string();
  for (std::size_t i = 0; i < map.file.entities.size(); ++i) {
    const BspEntity& e = map.file.entities[i];
    VmfEntity v;
    v.classname = std::string(e.Get("classname"));
    const auto id = ParseFiniteNumber(e.Get("hammerid"));
    v.id = id ? static_cast<int>(*id) : static_cast<int>(i);
    for (const auto& [key, value] : e.keys) v.keys.push_back({key, value});
    if (EqualsIgnoreCase(v.classname, "worldspawn"))
      out.world = std::move(v);
    else
      out.entities.push_back(std::move(v));
  }
  return out;
}

// One part (worldspawn: VBSP has merged func_detail into the world), batched by material.
WorldPart WorldFromFaces(const std::vector<BspDrawFace>& faces, const VmfEntity& world) {
  std::map<std::string, std::vector<const BspDrawFace*>> by_material;
  std::vector<std::string> order;
  for (const BspDrawFace& f : faces) {
    auto [it, added] = by_material.try_emplace(f.material);
    if (added) order.push_back(f.material);
    it->second.push_back(&f);
  }
  WorldPart part{{"worldspawn", std::string(world.GetOr("targetname", "")), world.id}, {}};
  WorldMesh& mesh = part.mesh;
  for (const std::string& material : order) {
    MeshBatch batch{material, static_cast<std::uint32_t>(mesh.indices.size()), 0};
    for (const BspDrawFace* f : by_material[material]) {
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (const BspFaceVertex& v : f->vertices) mesh.vertices.push_back({v.position, v.normal, v.uv});
      for (std::uint32_t i : f->indices) mesh.indices.push_back(base + i);
    }
    batch.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - batch.first_index;
    mesh.batches.push_back(std::move(batch));
  }
  return part;
}

void ReportStaticProps(const BspMap& map, Diagnostics& diagnostics) {
  std::map<std::string, int> counts;
  for (const BspStaticProp& p : map.file.static_props.props) ++counts[p.model];
  for (const auto& [model, n] : counts)
    diagnostics.Warning({map.path.string(), 0, 0}, "static prop model " + QuoteForMessage(model) + " (" + std::to_string(n) +
                                                       (n == 1 ? " prop" : " props") + ") is not drawn: MDL models are not supported");
}

}  // namespace

std::optional<MapSource> LoadBspMapSource(BspMap& map, const BspLoadOptions& options, IMaterialSystem& materials, Diagnostics& diagnostics) {
  FileSystem& files = materials.GetFileSystem();
  if (map.pakfile)
    if (const std::string e = files.AddPakfile(map.file.pakfile, map.path.string() + " pakfile"); !e.empty()) {
      diagnostics.Error({map.path.string(), 0, 0}, e);
      return std::nullopt;
    }
  if (!options.rebuilt.empty())
    if (const std::string e = files.AddDirectory(options.rebuilt, FileSystem::kHead); !e.empty()) {
      diagnostics.Error({options.rebuilt.string(), 0, 0}, e);
      return std::nullopt;
    }
  ResolvePatchedMaterials(map, files, diagnostics);  // bases only the game holds, now it is mounted
  MapSource source;
  source.map = EntitiesAsVmf(map);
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
  source.world.push_back(WorldFromFaces(map.faces, source.map.world));
  ReportStaticProps(map, diagnostics);
  return source;
}

}  // namespace p9
