// Props: prop_static / prop_dynamic / prop_physics entities and a BSP's static props, with their
// models: Source's compiled .mdl/.vvd/.dx90.vtx (the studio library) or Wavefront OBJ source meshes,
// found through the game's FileSystem (loose folders, VPKs, the map's pakfile).
// OBJ conventions (docs/entities.md "Props, studio models and OBJ models"):
//   * OBJ coordinates are Source model space: X forward, Y left, Z up, in world units;
//   * OBJ faces are counter-clockwise seen from the front; ModelMesh triangles are clockwise
//     (D3D9's front face, as the world mesh), so every triangle's winding is reversed;
//   * normals are kept as written (normalised); a face without normals gets its flat normal;
//   * texture v is flipped (v' = 1 - v): OBJ's v = 0 is the bottom of the image, D3D's (and the
//     shader API's) v = 0 is the top row, so textures stay upright (studiomdl flips SMD v alike);
//   * `usemtl NAME` names the VMT material materials/NAME.vmt; one batch per material.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "bspfile/bspfile.h"
#include "filesystem/filesystem.h"
#include "vmf/vmf.h"
#include "tier1/diagnostic.h"

namespace p9 {

struct StudioModelData;  // studio/studiomodel.h

struct PropInstance {
  int entity_id = 0;
  std::string classname;   // as written in the map
  std::string targetname;  // may be empty
  std::string model;       // the "model" key as written ("models/props/crate.obj")
  std::string model_file;  // the name the FileSystem found it under (slashes forward, no leading '/')
  std::string model_origin;  // where it was found (FileData::origin: a loose path, vpk:..., pak:...)
  int skin = 0;            // the "skin" key, or the static prop's m_Skin: the MDL's skin family
  int static_prop = -1;    // a BSP static prop's index in the sprp lump (its sp_N.vhv); -1 for entities
  // A static prop's STATIC_PROP_USE_LIGHTING_ORIGIN point; otherwise lit at the model's bounds' centre.
  std::optional<glm::dvec3> lighting_origin;
  glm::dvec3 origin{0.0};
  glm::dvec3 angles{0.0};  // pitch yaw roll, degrees
  double scale = 1;        // "modelscale"
  // Source's matrix3x4_t rows, as InstanceContext::model_to_world: world = rows . (model, 1);
  // the rotation is AngleMatrix(angles) (camera.h) times `scale`, the translation `origin`.
  std::array<float, 12> model_to_world{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  bool is_static = false;  // prop_static (CUBEMAP_APPLY_STATIC_PROPS); else a dynamic prop

  // The cubemap apply-to flag for this prop: CUBEMAP_APPLY_STATIC_PROPS or _DYNAMIC_PROPS
  // (materialsystem/icubemaptexture.h), the `geometry` argument of SelectCubemap.
  std::uint32_t CubemapGeometry() const;
};

struct ModelVertex {
  glm::vec3 pos{0.0f};     // model space
  glm::vec3 normal{0.0f};  // model space, unit length
  glm::vec2 uv{0.0f};      // D3D convention: v = 0 is the top of the texture
  int source_vertex = -1;  // an MDL's vertex: its index in the .vvd (LOD 0), for .vhv colours; -1 for OBJ
  // The tangent frame $bumpmap is read in: xyz the tangent (along +u), w the bitangent's sign
  // (bitangent = w * normal x tangent). w = 0: none given; the scene computes it
  // (engine/tangents.h). A loader with its own tangents (an MDL's VVD) sets them with w = +-1.
  glm::vec4 tangent{0.0f};
};

struct ModelBatch {
  std::string material;  // the usemtl name ("props/crate"), for materials/<name>.vmt; "" = none given
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;  // a multiple of 3
};

struct ModelMesh {
  std::vector<ModelVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list, clockwise seen from the front
  std::vector<ModelBatch> batches;     // one per material, in order of first use; no empty batches
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};  // of the vertices, model space
  // An MDL's three files as read (a static prop's .vhv colours follow its VTX); null for OBJ.
  std::shared_ptr<const StudioModelData> studio;
};

// Whether `classname` is a prop entity parallax9 draws (case-insensitive): prop_static,
// prop_dynamic, prop_dynamic_override, prop_physics, prop_physics_override.
bool IsPropClassname(std::string_view classname);

// "models\Props/Crate.mdl" -> "models/Props/Crate.mdl": the FileSystem's form of a "model" key
// (slashes forward, leading slashes dropped; case kept, the FileSystem ignores it).
std::string NormalizeModelName(std::string_view model);

// Every prop entity whose "model" ends in ".mdl" or ".obj" (case-insensitive) and is found in
// `files`, in map order. Keys: "model" (required), "origin" (x y z, required), "angles" (pitch yaw
// roll, default 0 0 0), "modelscale" (positive, default 1), "skin" (a whole number >= 0, default 0),
// "targetname". Reported to `diagnostics` with the map file and the entity's classname and id, the
// prop then left out: a missing or bad origin, angles, modelscale or skin (the value quoted), a
// missing model key, a model in no search path (the search paths listed) or leaving it (".."). Other
// model formats are skipped with one warning per model name.
std::vector<PropInstance> CollectProps(const VmfMap& map, const FileSystem& files, Diagnostics& diagnostics);

// A BSP's static props (the sprp game lump) as props, in lump order: classname "static_prop",
// entity_id the prop's index, model_to_world from origin and angles (scale: v11's uniform scale),
// skin, lighting origin when STATIC_PROP_USE_LIGHTING_ORIGIN is set. A model found in no search
// path is one warning per model (Source draws the map without it); .obj names are accepted too.
std::vector<PropInstance> CollectStaticProps(const BspStaticProps& props, const std::string& bsp_file, const FileSystem& files,
                                             Diagnostics& diagnostics);

// The prop's model as drawn: an .mdl through the studio library (LOD 0, body group 0 of each body
// part, skin family `prop.skin`, skinned to the bind pose; each batch's material the first
// $cdmaterials folder that has it, else the first candidate, drawn as the error material, with one
// warning per model), or an .obj through LoadObjModelText. nullopt, with the error reported, when
// the files are missing or malformed.
[[nodiscard]] std::optional<ModelMesh> LoadPropModel(const FileSystem& files, const PropInstance& prop, Diagnostics& diagnostics);

// The studio library's part of LoadPropModel: mdl_path's .mdl, .vvd and .dx90.vtx through `files`.
[[nodiscard]] std::optional<ModelMesh> LoadMdlModel(const FileSystem& files, const std::string& mdl_path, int skin, Diagnostics& diagnostics);

// Reads an OBJ model (conventions above). Polygons are fan-triangulated by tinyobjloader. Every
// problem is an error naming the file (and the line where tinyobjloader gives one): unreadable
// file, tinyobjloader parse errors, face indices outside the file's vertex/normal/texcoord lists,
// non-finite values, no triangles at all. nullopt on error; never throws on bad input. Faces
// before the first usemtl go to a batch with an empty material name (with a warning). Loading is
// not cached: caching by path is the caller's business.
[[nodiscard]] std::optional<ModelMesh> LoadObjModel(const std::filesystem::path& path, Diagnostics& diagnostics);
// The same from the file's text; `file` names it in messages.
[[nodiscard]] std::optional<ModelMesh> LoadObjModelText(const std::string& text, const std::string& file, Diagnostics& diagnostics);

// Where Source evaluates lighting and picks the cubemap for a model: a static prop's own lighting
// origin when it has one, else the centre of its bounds transformed to world space by the prop's
// model_to_world rows (evaluated in double).
glm::dvec3 LightingOrigin(const PropInstance& prop, const ModelMesh& mesh);

// The matrix3x4_t rows for origin, angles (pitch yaw roll) and a uniform scale.
std::array<float, 12> ModelToWorld(const glm::dvec3& origin, const glm::dvec3& angles, double scale);

}  // namespace p9
