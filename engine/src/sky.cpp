#include "engine/sky.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <string_view>

#include <glm/geometric.hpp>

#include "entitykeys.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

constexpr VertexFormat_t kSkyFormat = VERTEX_POSITION | VERTEX_NORMAL | VERTEX_TEXCOORD_SIZE(0, 2);
constexpr VertexFormat_t kRoomFormat = kSkyFormat | VERTEX_TANGENT | VERTEX_COLOR | VERTEX_TEXCOORD_SIZE(1, 2);  // + the tangent, colour (the displacement blend) and lightmap coordinate, as the world's
constexpr std::int32_t kContentsSolid = 1;  // CONTENTS_SOLID (public/bspflags.h)

// The six materials of `name`, or the first that is missing.
bool FindFaces(const std::string& name, IMaterialSystem& materials, std::array<IMaterial*, 6>& faces, std::string& missing) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::string material = SkyFaceMaterial(name, static_cast<int>(i));
    faces[i] = materials.FindMaterial(material, TEXTURE_GROUP_SKYBOX, false);
    if (faces[i] == nullptr || faces[i]->IsErrorMaterial()) {
      missing = material;
      return false;
    }
  }
  return true;
}

// The near and far distances of a ViewProjection: row 3 is (forward, -forward.eye), the view
// depth z; row 2 is a * row 3 + (0, 0, 0, c) with a = f / (f - n), c = -n f / (f - n), so
// n = -c / a and f = a n / (a - 1). False when the rows are not such a projection.
bool NearFar(const std::array<float, 16>& m, float& n, float& f) {
  const glm::vec3 r2(m[8], m[9], m[10]), r3(m[12], m[13], m[14]);
  const float l3 = glm::length(r3);
  if (!(l3 > 0)) return false;
  const float a = glm::length(r2) / l3, c = m[11] - a * m[15];
  n = -c / a, f = a * n / (a - 1);
  return std::isfinite(f) && f > n && n > 0;
}

// tools/toolsskybox and tools/toolsskybox2d (vbsp gives them SURF_SKY / SURF_SKY2D), either slash.
bool IsSkyMaterial(std::string_view material) {
  const std::string m = ToLowerForwardSlashes(material);
  return m == "tools/toolsskybox" || m == "tools/toolsskybox2d";
}

std::string Where(const SkyCamera& c) {
  return c.owner.classname + " id " + std::to_string(c.owner.id) + " at (" + std::to_string(c.origin.x) + " " + std::to_string(c.origin.y) +
         " " + std::to_string(c.origin.z) + ")";
}

}  // namespace

std::array<SkyVertex, 4> SkyFaceQuad(int face) {
  const SkyFace& f = kSkyFaces[static_cast<std::size_t>(face)];
  std::array<SkyVertex, 4> out;
  const float st[4][2] = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};
  for (std::size_t k = 0; k < 4; ++k) {
    const float s = st[k][0], t = st[k][1];
    out[k] = {f.normal + s * f.u + t * f.up, {(s + 1) * 0.5f, 1 - (t + 1) * 0.5f}};
  }
  return out;
}

float SkyDistance(const std::array<float, 16>& view_projection) {
  float n = 0, f = 0;
  return NearFar(view_projection, n, f) ? 0.5f * f : 16384.0f;
}

std::optional<SkyCamera> FindSkyCamera(const VmfMap& map, Diagnostics& diagnostics) {
  for (const VmfEntity& e : map.entities) {
    if (!EqualsIgnoreCase(e.classname, "sky_camera")) continue;
    SkyCamera c;
    c.owner = {e.classname, std::string(e.GetOr("targetname", "")), e.id};
    const std::string what = "sky_camera id " + std::to_string(e.id) + ": ";
    const auto origin_text = e.Get("origin");
    const auto origin = origin_text ? detail::ParseTripleKey(*origin_text) : std::nullopt;
    if (!origin) {
      diagnostics.Warning({map.file, 0, 0}, what + (origin_text ? "\"origin\" " + QuoteForMessage(*origin_text) + " is not three numbers" : "has no \"origin\"") +
                                                "; no 3D skybox");
      return std::nullopt;
    }
    c.origin = *origin;
    if (const auto scale_text = e.Get("scale"); scale_text && !scale_text->empty()) {
      const auto scale = ParseFiniteNumber(*scale_text);
      if (!scale || *scale < 0) {
        diagnostics.Warning({map.file, 0, 0}, what + "\"scale\" " + QuoteForMessage(*scale_text) + " is not a number >= 0; no 3D skybox");
        return std::nullopt;
      }
      if (*scale > 0) c.scale = *scale;  // 0: the default, as the engine's sky3d params
    }
    return c;
  }
  return std::nullopt;
}

std::vector<int> SkyboxAreaFaces(const BspFile& file, const glm::vec3& point, std::string& problem) {
  const int leaf = FindLeaf(file, point);
  if (leaf < 0 || static_cast<std::size_t>(leaf) >= file.leafs.size()) {
    problem = file.nodes.empty() ? "the map has no nodes (LUMP_NODES)" : "the point is outside the map's tree";
    return {};
  }
  const BspLeaf& home = file.leafs[static_cast<std::size_t>(leaf)];
  if ((home.contents & kContentsSolid) != 0) {
    problem = "the point is in solid leaf " + std::to_string(leaf);
    return {};
  }
  std::set<int> faces;
  for (std::size_t l = 0; l < file.leafs.size(); ++l) {
    const BspLeaf& x = file.leafs[l];
    if (x.area != home.area || (x.contents & kContentsSolid) != 0) continue;
    for (std::size_t i = x.firstleafface; i < std::size_t{x.firstleafface} + x.numleaffaces; ++i) {
      if (i >= file.leaf_faces.size() || file.leaf_faces[i] >= file.faces.size()) {
        problem = "leaf " + std::to_string(l) + " lists leaf face " + std::to_string(i) + " outside LUMP_LEAFFACES or LUMP_FACES";
        return {};
      }
      faces.insert(file.leaf_faces[i]);
    }
  }
  return {faces.begin(), faces.end()};
}

Skybox3D BuildSkybox3D(const SkyCamera& camera, const std::vector<BspDrawFace>& faces, const std::vector<int>& area_faces, const BspLightmapPage* page) {
  Skybox3D room{camera, {}, {}};
  const std::set<int> wanted(area_faces.begin(), area_faces.end());
  std::map<std::string, std::vector<std::size_t>> by_material;
  std::vector<std::string> order;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!wanted.contains(faces[f].face)) continue;
    auto [it, added] = by_material.try_emplace(faces[f].material);
    if (added) order.push_back(faces[f].material);
    it->second.push_back(f);
  }
  WorldMesh& mesh = room.mesh;
  for (const std::string& material : order) {
    MeshBatch batch{material, static_cast<std::uint32_t>(mesh.indices.size()), 0};
    for (const std::size_t f : by_material[material]) {
      const BspDrawFace& face = faces[f];
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (const BspFaceVertex& v : face.vertices) mesh.vertices.push_back({v.position, v.normal, v.uv, glm::vec4(0.0f), v.alpha});
      for (std::size_t i = 0; i + 2 < face.indices.size(); i += 3) {
        for (std::size_t k = 0; k < 3; ++k) mesh.indices.push_back(base + face.indices[i + k]);
        if (page != nullptr && f < page->uvs.size())
          room.lightmap_uvs.push_back({page->uvs[f][face.indices[i]], page->uvs[f][face.indices[i + 1]], page->uvs[f][face.indices[i + 2]]});
      }
    }
    batch.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - batch.first_index;
    mesh.batches.push_back(std::move(batch));
  }
  if (room.lightmap_uvs.size() * 3 != mesh.indices.size()) room.lightmap_uvs.clear();  // not every triangle: per pixel
  return room;
}

bool BspHasSkyFaces(const BspFile& file) {
  for (const BspFace& face : file.faces) {
    if (face.texinfo < 0 || static_cast<std::size_t>(face.texinfo) >= file.texinfo.size()) continue;
    const BspTexinfo& ti = file.texinfo[static_cast<std::size_t>(face.texinfo)];
    if ((ti.flags & (kSurfSky | kSurfSky2D)) != 0) return true;
    if (ti.texdata >= 0 && static_cast<std::size_t>(ti.texdata) < file.texdata.size() && IsSkyMaterial(file.texdata[static_cast<std::size_t>(ti.texdata)].material))
      return true;
  }
  return false;
}

bool VmfHasSkyFaces(const VmfMap& map) {
  auto has = [](const VmfEntity& e) {
    for (const VmfSolid& solid : e.solids)
      for (const VmfSide& side : solid.sides)
        if (IsSkyMaterial(side.material)) return true;
    return false;
  };
  return has(map.world) || std::any_of(map.entities.begin(), map.entities.end(), has);
}

std::shared_ptr<const SkySource> LoadSkySource(const BspMap& map, const VmfMap& entities, const BspLightmapPage* page, Diagnostics& diagnostics) {
  auto out = std::make_shared<SkySource>();
  out->sky_faces = BspHasSkyFaces(map.file);
  const auto camera = FindSkyCamera(entities, diagnostics);
  if (!camera || !out->sky_faces) return out;
  std::string problem;
  const std::vector<int> area = SkyboxAreaFaces(map.file, glm::vec3(camera->origin), problem);
  if (!problem.empty()) {
    diagnostics.Warning({map.path.string(), 0, 0}, Where(*camera) + ": " + problem + "; no 3D skybox");
    return out;
  }
  out->room = std::make_shared<const Skybox3D>(BuildSkybox3D(*camera, map.faces, area, page));
  return out;
}

std::array<float, 12> SkyboxToWorld(const glm::dvec3& origin, double scale) {
  const auto s = static_cast<float>(scale);
  const glm::vec3 t = glm::vec3(-scale * origin);
  return {s, 0, 0, t.x, 0, s, 0, t.y, 0, 0, s, t.z};
}

std::array<float, 16> SkyboxViewProjection(const std::array<float, 16>& rows, double scale) {
  float n = 0, f = 0;
  if (!NearFar(rows, n, f)) return rows;
  const float far = f * static_cast<float>(scale), a = far / (far - n), c = -n * far / (far - n);
  std::array<float, 16> out = rows;
  for (std::size_t k = 0; k < 4; ++k) out[8 + k] = a * rows[12 + k];
  out[11] += c;
  return out;
}

std::unique_ptr<SkyBox> SkyBox::Load(const VmfMap& map, std::shared_ptr<const SkySource> source, IMaterialSystem& materials, IShaderAPI& api,
                                     Diagnostics& diagnostics) {
  if (!(source ? source->sky_faces : VmfHasSkyFaces(map))) return nullptr;  // the sky cannot show
  std::shared_ptr<const Skybox3D> room = source ? source->room : nullptr;
  std::unique_ptr<SkyBox> sky(new SkyBox(materials, api));
  sky->world_ = {map.world.classname, "", map.world.id};
  if (const std::string name(map.world.GetOr("skyname", "")); !name.empty()) {
    // R_LoadNamedSkys loads skybox/<name><suffix> whatever the HDR mode: an HDR sky is the same
    // materials' $hdrcompressedtexture / $hdrbasetexture, which the Sky shader picks.
    std::string missing;
    if (FindFaces(name, materials, sky->faces_, missing)) {
      sky->name_ = name;
    } else {
      diagnostics.Warning({map.file, 0, 0}, "worldspawn \"skyname\" " + QuoteForMessage(name) + ": material " + QuoteForMessage(missing) +
                                                " not found; the sky is not drawn");
    }
  }
  if (!source) {
    Diagnostics quiet;  // its key problems matter only where a 3D skybox can be drawn
    if (const auto camera = FindSkyCamera(map, quiet))
      diagnostics.Warning({map.file, 0, 0}, Where(*camera) + ": the 3D skybox is drawn for compiled maps (.bsp) only (a VMF has no leaves or areas); "
                                                             "only the 2D sky is drawn");
  }
  if (!sky->name_.empty()) sky->UploadFaces();
  if (room && !room->mesh.batches.empty()) sky->UploadRoom(std::move(room));
  if (sky->name_.empty() && !sky->room_) return nullptr;
  return sky;
}

void SkyBox::UploadFaces() {
  for (std::size_t i = 0; i < 6; ++i) {
    faces_[i]->IncrementReferenceCount();
    MeshDesc desc;
    desc.format = kSkyFormat;
    const glm::vec3 n = -kSkyFaces[i].normal;  // facing the eye
    for (const SkyVertex& v : SkyFaceQuad(static_cast<int>(i)))
      desc.vertices.insert(desc.vertices.end(), {v.position.x, v.position.y, v.position.z, n.x, n.y, n.z, v.uv.x, v.uv.y});
    desc.indices = {0, 1, 2, 0, 2, 3};
    meshes_[i] = api_.CreateMesh(desc);
  }
}

// One mesh per material batch in the world's vertex layout (position, normal, tangent, colour (0, 0, 0, blend), uv, lightmap uv).
void SkyBox::UploadRoom(std::shared_ptr<const Skybox3D> room) {
  const WorldMesh& mesh = room->mesh;
  for (const MeshBatch& batch : mesh.batches) {
    MeshDesc desc;
    desc.format = kRoomFormat;
    for (std::uint32_t i = batch.first_index; i < batch.first_index + batch.index_count; ++i) {
      const WorldVertex& v = mesh.vertices[mesh.indices[i]];
      const glm::vec2 lm = room->lightmap_uvs.empty() ? glm::vec2(0.0f) : room->lightmap_uvs[i / 3][i % 3];
      desc.vertices.insert(desc.vertices.end(), {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.tangent.x, v.tangent.y,
                                                 v.tangent.z, v.tangent.w, 0.0f, 0.0f, 0.0f, v.alpha, v.uv.x, v.uv.y, lm.x, lm.y});
      desc.indices.push_back(i - batch.first_index);
    }
    IMaterial* material = materials_.FindMaterial(batch.material, TEXTURE_GROUP_WORLD);
    material->IncrementReferenceCount();
    room_batches_.emplace_back(material, api_.CreateMesh(desc));
  }
  room_ = std::move(room);
}

SkyBox::~SkyBox() {
  if (!name_.empty())
    for (IMaterial* m : faces_) m->DecrementReferenceCount();
  for (auto& [material, mesh] : room_batches_) material->DecrementReferenceCount();
}

void SkyBox::Draw(const MaterialViewState& view, const InstanceContext& instance, std::vector<Drawn>* drawn) const {
  if (!name_.empty()) {
    // The unit cube scaled to SkyDistance and centred on the eye (MakeSkyVec adds CurrentViewOrigin).
    const float w = SkyDistance(view.view_projection);
    InstanceContext cube;
    cube.model_to_world = {w, 0, 0, view.eye_position[0], 0, w, 0, view.eye_position[1], 0, 0, w, view.eye_position[2]};
    for (std::size_t i = 0; i < 6; ++i) {
      materials_.Bind(faces_[i]);
      const int passes = materials_.DrawMesh(meshes_[i], kSkyFormat, &cube);
      if (drawn != nullptr)
        for (int p = 0; p < passes; ++p) drawn->push_back({faces_[i]->GetName(), faces_[i]->GetShaderName(), world_});
    }
  }
  // The analysis outputs (reflection, positions, normals) describe the world's own surfaces, not
  // the room seen at another place and scale.
  if (room_ && view.output_mode == 0) DrawRoom(view, instance, drawn);
}

void SkyBox::DrawRoom(const MaterialViewState& view, const InstanceContext& instance, std::vector<Drawn>* drawn) const {
  MaterialViewState sky_view = view;
  sky_view.view_projection = SkyboxViewProjection(view.view_projection, room_->camera.scale);
  materials_.SetViewState(sky_view);
  InstanceContext lit = instance;  // the world's lights and lightmap page
  lit.model_to_world = SkyboxToWorld(room_->camera.origin, room_->camera.scale);
  if (room_->lightmap_uvs.empty()) lit.lightmap = INVALID_SHADERAPI_TEXTURE_HANDLE;  // no page coordinates: per pixel
  for (const auto& [material, mesh] : room_batches_) {
    materials_.Bind(material);
    const int passes = materials_.DrawMesh(mesh, kRoomFormat, &lit);
    if (drawn != nullptr)
      for (int p = 0; p < passes; ++p) drawn->push_back({material->GetName(), material->GetShaderName(), room_->camera.owner});
  }
  const float clear[4] = {0, 0, 0, 0};
  api_.ClearBuffers(false, true, clear, 1.0f);  // the world is drawn over the whole sky
  materials_.SetViewState(view);
}

}  // namespace p9
