#include "engine/scene.h"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "engine/cubemapblend.h"
#include "engine/cubemapselect.h"
#include "engine/lightmap.h"
#include "engine/sky.h"
#include "engine/staticproplight.h"
#include "engine/tangents.h"
#include "vbsp/worldmesh.h"
#include "scenelights.h"
#include "shaderapi/commandbuffer.h"
#include "stdshaders/envmapblend.h"
#include "stdshaders/envmapparallax.h"

namespace p9 {
namespace {

// Both carry the tangent frame $bumpmap is read in (ModelVertex::tangent, WorldVertex::tangent);
// the world adds the lightmap coordinate and its vertex colour (0, 0, 0, WorldVertex::alpha): the
// displacement blend WorldVertexTransition reads in the alpha, as Source's does; the rgb is zero so
// a VertexLitGeneric brush, which adds the colour as baked light, gets none.
constexpr VertexFormat_t kModelFormat = VERTEX_POSITION | VERTEX_NORMAL | VERTEX_TANGENT | VERTEX_TEXCOORD_SIZE(0, 2);
constexpr VertexFormat_t kWorldFormat = kModelFormat | VERTEX_COLOR | VERTEX_TEXCOORD_SIZE(1, 2);
// + a static prop's baked light (the vertex shader passes it on; other meshes read GL's default
// attribute, (0, 0, 0, 1), and add no light).
constexpr VertexFormat_t kVertexLitModelFormat = kModelFormat | VERTEX_COLOR;

struct Batch {
  std::vector<std::array<glm::vec3, 3>> triangles;  // world space, kept for ray tracing
  MeshHandle mesh = 0;
  IMaterial* material = nullptr;
  std::string material_name;
  DrawOwner owner;
  // Blended draws (--blend K >= 2): the batch's own instance, carrying its samples.
  InstanceContext blend_instance;
  bool blended = false;
  glm::vec3 lo{0.0f}, hi{0.0f};  // world bounds, for the front-to-back order
};

// World bounds of triangles.
std::pair<glm::vec3, glm::vec3> Bounds(const std::vector<std::array<glm::vec3, 3>>& triangles) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const auto& t : triangles)
    for (const glm::vec3& v : t) lo = glm::min(lo, v), hi = glm::max(hi, v);
  return {lo, hi};
}

struct PropDraw {
  PropInstance prop;
  std::vector<Batch> batches;
  glm::dvec3 lighting_origin{0.0};
  int cubemap = -1;
  InstanceContext instance;
  VertexFormat_t format = kModelFormat;  // kVertexLitModelFormat: lit by its baked vertex colours
};

// Fills a procedural texture from RGBA texels made on the CPU: the compile step's geometry
// texture, the baked lightmap (Source: a procedural texture's regenerator).
class TexelRegenerator final : public ITextureRegenerator {
 public:
  TexelRegenerator(int width, int height, std::vector<float> texels) : width_(width), height_(height), texels_(std::move(texels)) {}
  void RegenerateTextureBits(ITexture*, Image& bits) override {
    bits = Image(width_, height_);
    std::copy(texels_.begin(), texels_.end(), bits.pixels.begin());
  }
  void Release() override { delete this; }

 private:
  int width_, height_;
  std::vector<float> texels_;
};

template <typename Vertex, typename Emit>
MeshHandle UploadBatch(IShaderAPI& api, const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices, std::uint32_t first,
                       std::uint32_t count, Emit&& emit) {
  MeshDesc desc;
  desc.format = kModelFormat;
  std::map<std::uint32_t, std::uint32_t> remap;  // compact the batch's vertices
  for (std::uint32_t i = first; i < first + count; ++i) {
    const std::uint32_t v = indices[i];
    auto [it, added] = remap.emplace(v, static_cast<std::uint32_t>(remap.size()));
    if (added) emit(vertices[v], desc.vertices);
    desc.indices.push_back(it->second);
  }
  return api.CreateMesh(desc);
}

// A world batch with each triangle's lightmap coordinates (`uvs`, in the order of the batch's
// triangles): a vertex is shared where its triangles give it one lightmap coordinate (a face's
// chart), and split where they do not (triangles with charts of their own).
MeshHandle UploadWorldBatch(IShaderAPI& api, const WorldMesh& mesh, const MeshBatch& batch, const std::array<glm::vec2, 3>* uvs) {
  MeshDesc desc;
  desc.format = kWorldFormat;
  std::map<std::tuple<std::uint32_t, float, float>, std::uint32_t> remap;
  for (std::uint32_t i = 0; i + 2 < batch.index_count; i += 3, ++uvs)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t index = mesh.indices[batch.first_index + i + k];
      const glm::vec2 lightmap = (*uvs)[k];
      auto [it, added] = remap.emplace(std::make_tuple(index, lightmap.x, lightmap.y), static_cast<std::uint32_t>(remap.size()));
      if (added) {
        const WorldVertex& v = mesh.vertices[index];
        desc.vertices.insert(desc.vertices.end(), {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.tangent.x,
                                                   v.tangent.y, v.tangent.z, v.tangent.w, 0.0f, 0.0f, 0.0f, v.alpha, v.uv.x, v.uv.y,
                                                   lightmap.x, lightmap.y});
      }
      desc.indices.push_back(it->second);
    }
  return api.CreateMesh(desc);
}

// The faces of a batch for the lightmap: its triangles joined through the vertices they share
// (the compile gives each brush face vertices of its own, so a component is a face, or a
// displacement, which BakeLightmap finds not flat and charts per triangle). Numbered from `next`.
std::vector<int> BatchFaces(const WorldMesh& mesh, const MeshBatch& batch, int& next) {
  std::map<std::uint32_t, std::uint32_t> parent;  // union-find over the batch's vertex indices
  auto root = [&](std::uint32_t v) {
    parent.try_emplace(v, v);
    while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving; every parent is a key
    return v;
  };
  const std::uint32_t* index = mesh.indices.data() + batch.first_index;
  for (std::uint32_t i = 0; i + 2 < batch.index_count; i += 3) {
    parent[root(index[i + 1])] = root(index[i]);
    parent[root(index[i + 2])] = root(index[i]);
  }
  std::map<std::uint32_t, int> numbers;
  std::vector<int> faces;
  for (std::uint32_t i = 0; i + 2 < batch.index_count; i += 3) {
    auto [it, added] = numbers.try_emplace(root(index[i]), next);
    if (added) ++next;
    faces.push_back(it->second);
  }
  return faces;
}

void EmitModelVertex(const ModelVertex& v, std::vector<float>& out) {
  out.insert(out.end(), {v.pos.x, v.pos.y, v.pos.z, v.normal.x, v.normal.y, v.normal.z, v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w, v.uv.x, v.uv.y});
}

// A static prop's batch with VRAD's light per vertex in the colour stream (Source: the prop's colour
// mesh, a second vertex stream; here one interleaved stream per prop).
MeshHandle UploadVertexLitBatch(IShaderAPI& api, const ModelMesh& mesh, const std::vector<glm::vec3>& light, const ModelBatch& batch) {
  MeshDesc desc;
  desc.format = kVertexLitModelFormat;
  std::map<std::uint32_t, std::uint32_t> remap;
  for (std::uint32_t i = batch.first_index; i < batch.first_index + batch.index_count; ++i) {
    const std::uint32_t index = mesh.indices[i];
    auto [it, added] = remap.emplace(index, static_cast<std::uint32_t>(remap.size()));
    if (added) {
      const ModelVertex& v = mesh.vertices[index];
      const auto source = static_cast<std::size_t>(v.source_vertex);
      const glm::vec3 c = v.source_vertex >= 0 && source < light.size() ? light[source] : glm::vec3(0.0f);
      desc.vertices.insert(desc.vertices.end(), {v.pos.x, v.pos.y, v.pos.z, v.normal.x, v.normal.y, v.normal.z, v.tangent.x, v.tangent.y, v.tangent.z,
                                                 v.tangent.w, c.r, c.g, c.b, 1.0f, v.uv.x, v.uv.y});
    }
    desc.indices.push_back(it->second);
  }
  return api.CreateMesh(desc);
}

// Whether any of the box lo..hi can be inside the view volume of `view_projection` (rows, world ->
// clip, D3D9's 0 <= z <= w): false only when all of it is outside one of the six planes (the
// box's corner furthest along each plane's normal is behind it). Source culls the world's
// leaves and props against the view frustum the same way (R_CullBox).
bool BoxInView(const std::array<float, 16>& view_projection, const glm::vec3& lo, const glm::vec3& hi) {
  auto row = [&](std::size_t r) { return glm::vec4(view_projection[4 * r], view_projection[4 * r + 1], view_projection[4 * r + 2], view_projection[4 * r + 3]); };
  const glm::vec4 x = row(0), y = row(1), z = row(2), w = row(3);
  for (const glm::vec4& plane : {w + x, w - x, w + y, w - y, z, w - z}) {
    const glm::vec3 far(plane.x >= 0 ? hi.x : lo.x, plane.y >= 0 ? hi.y : lo.y, plane.z >= 0 ? hi.z : lo.z);
    if (glm::dot(glm::vec3(plane), far) + plane.w < 0) return false;
  }
  return true;
}

// Makes a material take a new snapshot and rebuild its command buffers (its cubemap changed).
void TouchEnvmap(IMaterial* material) {
  bool found = false;
  IMaterialVar* envmap = material->FindVar("$envmap", &found, false);
  if (found && envmap->IsTexture()) envmap->SetTextureValue(envmap->GetTextureValue());
}

}  // namespace

struct Scene::Impl {
  Impl(IMaterialSystem& m, IShaderAPI& a) : materials(m), api(a) {}
  IMaterialSystem& materials;
  IShaderAPI& api;
  VmfMap map;
  LoadedMap compiled;
  SceneLights lights;
  std::vector<Batch> world;
  InstanceContext world_instance;
  std::vector<PropDraw> props;
  ITexture* geometry = nullptr;
  ITexture* lightmap = nullptr;  // the world's baked lighting (null: lit per pixel)
  int blend = 1;  // most samples per pixel (--blend K)
  std::unique_ptr<SkyBox> sky;  // worldspawn's skyname (engine/sky.h), drawn first; null: none
  std::shared_ptr<const BspModelLighting> model_lighting;  // null: models lit from the light entities

  // A model's ambient cube and lights at its lighting origin (Source's light cache).
  void LightModel(const glm::dvec3& origin, InstanceContext& instance) const {
    if (model_lighting) return model_lighting->Light(origin, lights.ambient, instance);
    instance.lights = StrongestLights(lights.lights, origin, static_cast<std::size_t>(kMaxInstanceLights));
    instance.ambient_cube = lights.ambient;
  }

  void UpdateBlend();
  std::vector<std::size_t> WorldOrder(const std::array<float, 3>& eye) const;
  std::vector<SceneBlendSlot> BlendTrace(const Batch& b, const InstanceContext& instance) const;
  int SampleOf(IMaterial* material) const;
  std::vector<const ICubemapTexture*> Candidates() const {
    std::vector<const ICubemapTexture*> out;
    for (const LoadedCubemap& c : compiled.cubemaps) out.push_back(c.cubemap);
    return out;
  }

  void DrawSky(const MaterialViewState& view, std::vector<SceneDraw>* draws) {
    std::vector<SkyBox::Drawn> drawn;
    sky->Draw(view, world_instance, draws != nullptr ? &drawn : nullptr);
    for (SkyBox::Drawn& d : drawn) draws->push_back({std::move(d.material), std::move(d.shader), std::move(d.owner), {}});
  }
  void BuildWorld(std::vector<WorldPart> parts, std::optional<Lightmap> own, Diagnostics& diagnostics);
  void BuildProps(std::vector<PropInstance> static_props, const std::string& vhv_prefix, Diagnostics& diagnostics);
  void UploadGeometry();
  void UpdatePropInstances();
  IMaterial* Material(const std::string& name, const char* group) {
    IMaterial* material = materials.FindMaterial(name, group);
    material->IncrementReferenceCount();
    return material;
  }
};

void Scene::Impl::BuildWorld(std::vector<WorldPart> parts, std::optional<Lightmap> own, Diagnostics& diagnostics) {
  world_instance.lights = StrongestLights(lights.lights, glm::dvec3(0.0), static_cast<std::size_t>(kMaxInstanceLights));
  world_instance.ambient_cube = lights.ambient;
  // The world's lighting, baked into a page (engine/lightmap.h).
  std::vector<LightmapTriangle> lit;
  int next_face = 0;
  for (const WorldPart& part : parts)
    for (const MeshBatch& batch : part.mesh.batches) {
      const std::vector<int> faces = BatchFaces(part.mesh, batch, next_face);
      for (std::uint32_t i = batch.first_index, t = 0; i + 2 < batch.first_index + batch.index_count; i += 3, ++t) {
        const auto& v = part.mesh.vertices;
        const auto& idx = part.mesh.indices;
        lit.push_back({{v[idx[i]].position, v[idx[i + 1]].position, v[idx[i + 2]].position},
                       {v[idx[i]].normal, v[idx[i + 1]].normal, v[idx[i + 2]].normal},
                       faces[t]});
      }
    }
  // A map that brings its own lightmap (a BSP's VRAD luxels) is drawn with it. A VMF's bake takes
  // every light, shadowed, and the sky ambient (engine/lightmap.h); the per-pixel path keeps the
  // four strongest at the origin, unshadowed.
  const BakeLighting bake{lights.lights, lights.any ? lights.sky_ambient : std::array<float, 3>{1, 1, 1}, lights.any};
  LightmapResult baked = own && own->uvs.size() == lit.size() ? LightmapResult{std::move(own), ""} : BakeLightmap(lit, bake);
  std::vector<std::array<glm::vec2, 3>> uvs(lit.size());
  if (baked.lightmap) {
    Lightmap& page = *baked.lightmap;
    lightmap = materials.CreateProceduralTexture("maps/" + compiled.name + "/lightmap", TEXTURE_GROUP_LIGHTMAP, page.width, page.height, ImageFormat::kRGBA16F,
                                                 static_cast<int>(TEXTUREFLAGS_NOMIP | TEXTUREFLAGS_CLAMPS | TEXTUREFLAGS_CLAMPT));
    lightmap->SetTextureRegenerator(new TexelRegenerator(page.width, page.height, std::move(page.texels)));
    lightmap->Download();
    world_instance.lightmap = lightmap->GetTextureHandle();
    uvs = std::move(page.uvs);
  } else {
    diagnostics.Warning({map.file, 0, 0}, "the world's lightmap: " + baked.error + "; it is lit per pixel instead");
  }
  std::size_t next = 0;
  for (WorldPart& part : parts) {
    const WorldMesh& mesh = part.mesh;
    for (const MeshBatch& batch : mesh.batches) {
      const MeshHandle handle = UploadWorldBatch(api, mesh, batch, uvs.data() + next);
      std::vector<std::array<glm::vec3, 3>> triangles;  // what `lit` already holds, in the same order
      for (std::size_t end = next + batch.index_count / 3; next < end; ++next) triangles.push_back(lit[next].position);
      const auto [lo, hi] = Bounds(triangles);
      world.push_back({std::move(triangles), handle, Material(batch.material, TEXTURE_GROUP_WORLD), batch.material, part.owner, {}, false, lo, hi});
    }
  }
}

void Scene::Impl::BuildProps(std::vector<PropInstance> static_props, const std::string& vhv_prefix, Diagnostics& diagnostics) {
  const FileSystem& files = materials.GetFileSystem();
  std::vector<PropInstance> all = std::move(static_props);
  int unlit_static = 0;  // static props of a lit map without (usable) baked vertex light
  for (PropInstance& p : CollectProps(map, files, diagnostics)) all.push_back(std::move(p));
  std::map<std::pair<std::string, int>, std::optional<ModelMesh>> models;  // by (FileSystem key, skin)
  for (PropInstance& prop : all) {
    auto [it, added] = models.try_emplace(std::make_pair(NormalizeFileKey(prop.model_file), prop.skin));
    if (added) {
      it->second = LoadPropModel(files, prop, diagnostics);
      if (it->second) ComputeMissingTangents(*it->second);  // the vertex-stream hook: a loader's own tangents (w != 0) stay
    }
    if (!it->second) continue;
    const ModelMesh& mesh = *it->second;
    PropDraw draw;
    draw.lighting_origin = LightingOrigin(prop, mesh);
    // A static prop VRAD lit brings its vertex colours (sp_N.vhv); the others take the light cache.
    std::optional<std::vector<glm::vec3>> light;
    if (prop.static_prop >= 0 && !vhv_prefix.empty() && mesh.studio) {
      light = StaticPropLight(files, vhv_prefix + std::to_string(prop.static_prop) + ".vhv", *mesh.studio, diagnostics);
      if (!light) ++unlit_static;
    }
    for (const ModelBatch& batch : mesh.batches) {
      IMaterial* material = Material(batch.material, TEXTURE_GROUP_MODEL);
      material->FindVar("$p9_geometrywidth", nullptr, false)->SetIntValue(geometry != nullptr ? geometry->GetActualWidth() : 0);
      std::vector<std::array<glm::vec3, 3>> triangles;
      const auto& m = prop.model_to_world;
      auto world_point = [&](const glm::vec3& p) {
        return glm::vec3(m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
                         m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]);
      };
      for (std::uint32_t i = batch.first_index; i + 2 < batch.first_index + batch.index_count; i += 3)
        triangles.push_back({world_point(mesh.vertices[mesh.indices[i]].pos), world_point(mesh.vertices[mesh.indices[i + 1]].pos),
                             world_point(mesh.vertices[mesh.indices[i + 2]].pos)});
      const MeshHandle handle = light ? UploadVertexLitBatch(api, mesh, *light, batch)
                                      : UploadBatch(api, mesh.vertices, mesh.indices, batch.first_index, batch.index_count, EmitModelVertex);
      draw.batches.push_back({std::move(triangles), handle, material, batch.material, {prop.classname, prop.targetname, prop.entity_id}, {}, false,
                              glm::vec3(0.0f), glm::vec3(0.0f)});
    }
    draw.cubemap = SelectCubemap(glm::vec3(draw.lighting_origin), prop.CubemapGeometry(), Candidates());
    draw.instance.model_to_world = prop.model_to_world;
    LightModel(draw.lighting_origin, draw.instance);
    if (light) draw.format = kVertexLitModelFormat;  // UpdatePropInstances sets its light
    draw.prop = std::move(prop);
    props.push_back(std::move(draw));
  }
  if (unlit_static > 0)
    diagnostics.Warning({map.file, 0, 0}, std::to_string(unlit_static) + " static prop" + (unlit_static == 1 ? " has" : "s have") + " no " + vhv_prefix +
                                              "N.vhv vertex light in the pakfile; lit from the leaf ambient cube and world lights instead");
}

void Scene::Impl::UploadGeometry() {
  if (!compiled.geometry || compiled.geometry->rows == 0) return;
  const GeometryTexture& g = *compiled.geometry;
  const ImageFormat format = g.precision == GeometryPrecision::kRGBA16F ? ImageFormat::kRGBA16F : ImageFormat::kRGBA32F;
  geometry = materials.CreateProceduralTexture("maps/" + compiled.name + "/geometry", TEXTURE_GROUP_OTHER, g.width, g.rows, format,
                                               static_cast<int>(TEXTUREFLAGS_NOMIP | TEXTUREFLAGS_POINTSAMPLE | TEXTUREFLAGS_CLAMPS |
                                                                TEXTUREFLAGS_CLAMPT));
  geometry->SetTextureRegenerator(new TexelRegenerator(g.width, g.rows, g.texels));
  geometry->Download();
  for (const LoadedCubemap& c : compiled.cubemaps)
    if (c.vpd.geometry_row >= 0) c.cubemap->SetGeometryTexture(geometry);
}

// The per-instance cubemap and parallax data; re-made when cubemaps are reloaded or re-moded.
void Scene::Impl::UpdatePropInstances() {
  for (PropDraw& p : props) {
    if (p.format == kVertexLitModelFormat) {
      // VRAD's light replaces the light cache's (its world lights are baked in), except in the
      // blended shaders, which have no vertex output left for it (common/vs_body.inc).
      if (blend >= 2) {
        LightModel(p.lighting_origin, p.instance);
      } else {
        p.instance.lights.clear();
        p.instance.ambient_cube = {};
      }
    }
    if (p.cubemap < 0) {
      p.instance.env_cubemap = INVALID_SHADERAPI_TEXTURE_HANDLE;
      p.instance.extension.clear();
      continue;
    }
    const LoadedCubemap& c = compiled.cubemaps[static_cast<std::size_t>(p.cubemap)];
    p.instance.env_cubemap = c.texture->GetTextureHandle();
    p.instance.extension = PackEnvmapParallaxData(MakeEnvmapParallaxData(c.cubemap->GetParallaxParams(), c.cubemap->GetGeometryTexture()));
  }
}

// The world's batches nearest first (by the distance from the eye to each batch's bounds; ties
// keep the map's order). The world is opaque, so the order changes no pixel, but llvmpipe's early
// depth test then skips shading what nearer faces already cover (frame_bench's overdraw lines).
std::vector<std::size_t> Scene::Impl::WorldOrder(const std::array<float, 3>& eye) const {
  const glm::vec3 e(eye[0], eye[1], eye[2]);
  std::vector<std::pair<float, std::size_t>> keyed;
  keyed.reserve(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const glm::vec3 d = glm::clamp(e, world[i].lo, world[i].hi) - e;
    keyed.emplace_back(glm::dot(d, d), i);
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> order;
  order.reserve(keyed.size());
  for (const auto& k : keyed) order.push_back(k.second);
  return order;
}

// The samples a blended draw used, for the trace (the layout of stdshaders/envmapblend.h).
std::vector<SceneBlendSlot> Scene::Impl::BlendTrace(const Batch& b, const InstanceContext& instance) const {
  EnvmapBlendData data;
  // The cheap test first: this runs for every draw of every view.
  if (!IsEnvmapBlendData(instance.extension) || b.material->FindVar("$p9_blend", nullptr, false)->GetIntValue() < 2 ||
      !UnpackEnvmapBlendData(instance.extension, data))
    return {};
  const std::array<int, kMaxBlendSamples> by_mode = BlendSlotsByMode(data);
  std::vector<SceneBlendSlot> out;
  for (int k = 0; k < data.count; ++k) {
    const int place = by_mode[static_cast<std::size_t>(k)];
    const EnvmapBlendSlot& slot = data.slots[static_cast<std::size_t>(place)];
    SceneBlendSlot t;
    t.place = place, t.slot = k;
    t.mode = std::string(ParallaxModeName(static_cast<ParallaxMode>(slot.mode)));
    t.base = slot.pixel[4 * 5 + 3] > 0.5f;
    t.pixel_register = kBlendFirstPixelRegister + kBlendSlotPixelRegisters * k;
    t.vertex_register = kBlendFirstVertexRegister + kBlendSlotVertexRegisters * k;
    t.sampler = static_cast<int>(BlendCubeSampler(k));
    for (const LoadedCubemap& c : compiled.cubemaps)
      if (c.texture->GetTextureHandle() == slot.cubemap) {
        const CubemapParallaxParams& p = c.cubemap->GetParallaxParams();
        const BlendInfluence influence = MakeBlendInfluence(p);
        t.sample = c.texture->GetName();
        t.influence = influence.everywhere ? "everywhere" : influence.shape == InfluenceShape::kSphere ? "sphere" : "box";
        t.blend_distance = p.blend_distance, t.priority = p.priority;
      }
    out.push_back(std::move(t));
  }
  return out;
}

// The map sample a brush material's $envmap is, or -1 (no cubemap, or not one of the map's).
int Scene::Impl::SampleOf(IMaterial* material) const {
  bool found = false;
  IMaterialVar* envmap = material->FindVar("$envmap", &found, false);
  if (!found || !envmap->IsTexture()) return -1;
  const ICubemapTexture* cubemap = GetCubemapInterface(envmap->GetTextureValue());
  for (std::size_t i = 0; i < compiled.cubemaps.size(); ++i)
    if (compiled.cubemaps[i].cubemap == cubemap) return static_cast<int>(i);
  return -1;
}

// Blending: each draw's samples (engine/cubemapblend.h) into its instance, and each material's
// blend vars (a var change re-snapshots, so only changed values are written). A material blends
// when every draw of it has a map sample of its own (else it keeps K = 1); its profile is ps_3_0
// when any of its draws needs it, and its loop bounds are its draws' largest.
void Scene::Impl::UpdateBlend() {
  struct Use {
    Batch* batch;
    InstanceContext* instance;  // the instance the draw is issued with
    int base;
    std::uint32_t geometry;
    glm::vec3 lo, hi;
  };
  struct MaterialBlend {
    bool blend = true, ps30 = false;
    int planes = 1, triangles = 1;
  };
  const std::vector<const ICubemapTexture*> candidates = Candidates();
  std::vector<Use> uses;
  for (Batch& b : world)  // the world's bounds were kept at build; only props move
    uses.push_back({&b, &b.blend_instance, SampleOf(b.material), CUBEMAP_APPLY_BRUSHES, b.lo, b.hi});
  for (PropDraw& p : props)
    for (Batch& b : p.batches) {
      const auto [lo, hi] = Bounds(b.triangles);
      uses.push_back({&b, &p.instance, p.cubemap, p.prop.CubemapGeometry(), lo, hi});
    }
  std::map<IMaterial*, MaterialBlend> blends;
  for (const Use& u : uses) {
    MaterialBlend& m = blends[u.batch->material];
    const bool model = std::string_view(u.batch->material->GetShaderName()) == "VertexLitGeneric";
    m.blend = m.blend && blend >= 2 && (u.base >= 0 || model) &&
              (u.base < 0 || FitsBlendLoops(candidates[static_cast<std::size_t>(u.base)]->GetParallaxParams()));
    m.ps30 = m.ps30 || model || (u.base >= 0 && BlendNeedsPs30(u.base, u.lo, u.hi, u.geometry, candidates, blend));
  }
  const ShaderAPITextureHandle_t geometry_handle = geometry != nullptr ? geometry->GetTextureHandle() : INVALID_SHADERAPI_TEXTURE_HANDLE;
  for (const Use& u : uses) {
    MaterialBlend& m = blends[u.batch->material];
    if (u.instance == &u.batch->blend_instance) u.batch->blended = m.blend;
    if (!m.blend) continue;
    EnvmapBlendData data;
    data.geometry = geometry_handle;
    if (u.base >= 0) {  // a prop without any sample keeps an empty extension: no reflection
      const BlendChoice choice = ChooseBlendSamples(u.base, u.lo, u.hi, u.geometry, candidates, blend, m.ps30);
      m.planes = std::max(m.planes, choice.planes), m.triangles = std::max(m.triangles, choice.triangles);
      for (int i : choice.samples) {
        const LoadedCubemap& c = compiled.cubemaps[static_cast<std::size_t>(i)];
        data.slots[static_cast<std::size_t>(data.count++)] =
            MakeEnvmapBlendSlot(c.cubemap->GetParallaxParams(), c.texture->GetTextureHandle(), c.cubemap->GetGeometryTexture(), i == u.base);
      }
    }
    if (u.instance == &u.batch->blend_instance) u.batch->blend_instance = world_instance;  // a brush: the world's lights
    u.instance->extension = data.count > 0 ? PackEnvmapBlendData(data) : std::vector<std::byte>{};
  }
  auto set = [](IMaterial* material, const char* name, int value) {
    IMaterialVar* var = material->FindVar(name, nullptr, false);
    if (var->GetIntValue() != value) var->SetIntValue(value);
  };
  for (const auto& [material, m] : blends) {
    set(material, "$p9_blend", m.blend ? blend : 0);
    set(material, "$p9_blendps30", m.blend && m.ps30 ? 1 : 0);
    set(material, "$p9_blendplanes", m.planes);
    set(material, "$p9_blendtriangles", m.triangles);
  }
}

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Scene::~Scene() = default;

std::unique_ptr<Scene> Scene::Load(const std::filesystem::path& vmf, const SceneOptions& options, IMaterialSystem& materials,
                                   IShaderAPI& api, Diagnostics& diagnostics) {
  materials.AddSearchPath(options.compiled.string());  // patched materials and built cubemaps
  for (const auto& game : options.games)  // gameinfo.txt SearchPaths, or the folder itself
    if (!materials.GetFileSystem().AddGame(game, diagnostics)) return nullptr;
  auto source = LoadVmfMapSource(vmf, options.compiled, materials, diagnostics);
  if (!source) return nullptr;
  return FromSource(std::move(*source), materials, api, diagnostics);
}

std::unique_ptr<Scene> Scene::FromSource(MapSource source, IMaterialSystem& materials, IShaderAPI& api, Diagnostics& diagnostics) {
  auto impl = std::make_unique<Impl>(materials, api);
  impl->map = std::move(source.map);
  impl->compiled = std::move(source.compiled);
  impl->model_lighting = std::move(source.model_lighting);
  impl->lights = CollectLights(impl->map, diagnostics);
  impl->UploadGeometry();
  impl->BuildWorld(std::move(source.world), std::move(source.lightmap), diagnostics);
  impl->BuildProps(std::move(source.static_props), source.vhv_prefix, diagnostics);
  impl->UpdatePropInstances();
  impl->sky = SkyBox::Load(impl->map, source.sky, materials, api, diagnostics);
  return std::unique_ptr<Scene>(new Scene(std::move(impl)));
}

const VmfMap& Scene::Map() const { return impl_->map; }
const LoadedMap& Scene::Compiled() const { return impl_->compiled; }

void Scene::Draw(const MaterialViewState& view, std::vector<SceneDraw>* draws, bool skip_props) {
  IMaterialSystem& materials = impl_->materials;
  // A view starts with the registers of a new device, so neither its image nor its trace depends
  // on what an earlier view (a buildcubemaps face, another frame) left in a register its draws
  // declare but do not write (docs/trace-schema.md).
  impl_->api.ResetRegisters();
  materials.SetViewState(view);
  auto draw = [&](const Batch& b, VertexFormat_t format, const InstanceContext& instance) {
    materials.Bind(b.material);
    const int passes = materials.DrawMesh(b.mesh, format, &instance);
    if (draws != nullptr)
      for (int i = 0; i < passes; ++i) draws->push_back({b.material_name, b.material->GetShaderName(), b.owner, impl_->BlendTrace(b, instance)});
  };
  if (impl_->sky) impl_->DrawSky(view, draws);  // behind everything: depth neither tested nor written
  for (const std::size_t i : impl_->WorldOrder(view.eye_position)) {
    const Batch& b = impl_->world[i];
    if (!BoxInView(view.view_projection, b.lo, b.hi)) continue;  // nothing of it can reach the target
    draw(b, kWorldFormat, b.blended ? b.blend_instance : impl_->world_instance);
  }
  if (skip_props) return;
  for (const PropDraw& p : impl_->props)
    for (const Batch& b : p.batches) draw(b, p.format, p.instance);
}

std::vector<std::array<glm::vec3, 3>> Scene::TrianglesAsDrawn(const std::array<float, 3>& eye) const {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const std::size_t i : impl_->WorldOrder(eye)) out.insert(out.end(), impl_->world[i].triangles.begin(), impl_->world[i].triangles.end());
  for (const PropDraw& p : impl_->props)
    for (const Batch& b : p.batches) out.insert(out.end(), b.triangles.begin(), b.triangles.end());
  return out;
}

std::vector<std::array<glm::vec3, 3>> Scene::Triangles() const {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const Batch& b : impl_->world) out.insert(out.end(), b.triangles.begin(), b.triangles.end());
  for (const PropDraw& p : impl_->props)
    for (const Batch& b : p.batches) out.insert(out.end(), b.triangles.begin(), b.triangles.end());
  return out;
}

void Scene::ReloadCubemaps(Diagnostics& diagnostics) {
  for (const LoadedCubemap& c : impl_->compiled.cubemaps)
    if (!impl_->materials.ReloadTexture(c.texture))
      diagnostics.Warning({c.vpd.name, 0, 0}, "cubemap texture could not be reloaded after building it");
  CubemapsChanged();
}

void Scene::CubemapsChanged() {
  for (const Batch& b : impl_->world) TouchEnvmap(b.material);
  impl_->UpdatePropInstances();
  if (impl_->blend >= 2) impl_->UpdateBlend();
}

void Scene::SetBlend(int max_samples) {
  impl_->blend = std::clamp(max_samples, 1, kMaxBlendSamples);
  impl_->UpdatePropInstances();  // K = 1 data back in the props' instances
  for (Batch& b : impl_->world) b.blended = false;
  impl_->UpdateBlend();
}

int Scene::Blend() const { return impl_->blend; }

void Scene::SetLightmapped(bool lightmapped) {
  impl_->world_instance.lightmap = lightmapped && impl_->lightmap != nullptr ? impl_->lightmap->GetTextureHandle() : INVALID_SHADERAPI_TEXTURE_HANDLE;
  for (Batch& b : impl_->world)
    if (b.blended) b.blend_instance.lightmap = impl_->world_instance.lightmap;
}

bool Scene::Lightmapped() const { return impl_->world_instance.lightmap != INVALID_SHADERAPI_TEXTURE_HANDLE; }

bool Scene::MoveProp(std::string_view targetname, const glm::vec3& origin) {
  bool moved = false;
  for (PropDraw& p : impl_->props) {
    if (p.prop.targetname != targetname) continue;
    auto& m = p.prop.model_to_world;
    const glm::vec3 delta = origin - glm::vec3(m[3], m[7], m[11]);
    m[3] = origin.x, m[7] = origin.y, m[11] = origin.z;
    p.instance.model_to_world = m;
    for (Batch& b : p.batches)
      for (auto& t : b.triangles)
        for (glm::vec3& v : t) v += delta;
    p.lighting_origin += glm::dvec3(delta);
    p.cubemap = SelectCubemap(glm::vec3(p.lighting_origin), p.prop.CubemapGeometry(), impl_->Candidates());
    impl_->LightModel(p.lighting_origin, p.instance);
    moved = true;
  }
  if (!moved) return false;
  impl_->UpdatePropInstances();
  if (impl_->blend >= 2) impl_->UpdateBlend();
  return true;
}

std::optional<std::pair<glm::vec3, glm::vec3>> Scene::PropBounds(std::string_view targetname) const {
  std::vector<std::array<glm::vec3, 3>> triangles;
  for (const PropDraw& p : impl_->props)
    if (p.prop.targetname == targetname)
      for (const Batch& b : p.batches) triangles.insert(triangles.end(), b.triangles.begin(), b.triangles.end());
  if (triangles.empty()) return std::nullopt;
  return Bounds(triangles);
}

}  // namespace p9
