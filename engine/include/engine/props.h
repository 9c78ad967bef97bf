// Props: prop_static / prop_dynamic / prop_physics entities and their models, read as Wavefront
// OBJ files (Source would compile them to .mdl; parallax9 reads the source mesh directly).
// Conventions (docs/entities.md "Props and OBJ models"):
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
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vmf/vmf.h"
#include "tier1/diagnostic.h"

namespace p9 {

struct PropInstance {
  int entity_id = 0;
  std::string classname;   // as written in the map
  std::string targetname;  // may be empty
  std::string model;       // the "model" key as written ("models/props/crate.obj")
  std::filesystem::path model_path;  // the file it resolved to under a game directory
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
};

// Whether `classname` is prop_static, prop_dynamic or prop_physics (case-insensitive).
bool IsPropClassname(std::string_view classname);

// `model` (the map's "model" key; backslashes allowed, a leading slash ignored) under the first
// game directory that has it, each path component matched exactly or else case-insensitively (as
// materialsystem resolves materials, and Source on Windows). nullopt when none has it or the name
// leaves the game directory ("..").
std::optional<std::filesystem::path> ResolveModelPath(std::string_view model, const std::vector<std::filesystem::path>& games);

// Every prop entity whose "model" ends in ".obj" (case-insensitive) and resolves under `games`, in
// map order. Keys: "model" (required), "origin" (x y z, required), "angles" (pitch yaw roll, default
// 0 0 0), "modelscale" (positive, default 1), "targetname". Reported to `diagnostics` with the map
// file and the entity's classname and id, the prop then left out: a missing or bad origin,
// angles or modelscale (the value quoted), a missing model key, an .obj found in no game directory
// (the directories listed). Other model formats (.mdl...) are skipped with one warning per model
// name.
std::vector<PropInstance> CollectProps(const VmfMap& map, const std::vector<std::filesystem::path>& games,
                                       Diagnostics& diagnostics);

// Reads an OBJ model (conventions above). Polygons are fan-triangulated by tinyobjloader. Every
// problem is an error naming the file (and the line where tinyobjloader gives one): unreadable
// file, tinyobjloader parse errors, face indices outside the file's vertex/normal/texcoord lists,
// non-finite values, no triangles at all. nullopt on error; never throws on bad input. Faces
// before the first usemtl go to a batch with an empty material name (with a warning). Loading is
// not cached: caching by path is the caller's business.
[[nodiscard]] std::optional<ModelMesh> LoadObjModel(const std::filesystem::path& path, Diagnostics& diagnostics);

// Where Source evaluates lighting and picks the cubemap for a model: the centre of its bounds,
// transformed to world space by the prop's model_to_world rows (evaluated in double).
glm::dvec3 LightingOrigin(const PropInstance& prop, const ModelMesh& mesh);

// The matrix3x4_t rows for origin, angles (pitch yaw roll) and a uniform scale.
std::array<float, 12> ModelToWorld(const glm::dvec3& origin, const glm::dvec3& angles, double scale);

}  // namespace p9
