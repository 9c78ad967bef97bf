// A studio model as studiorender draws it: the .mdl, .vvd and .dx90.vtx read together (checksums
// and cross-file indices checked), LOD 0 of body group 0 skinned to the bind pose as one triangle
// list with a batch per mesh, and the model's materials found by studiorender's rule.
// docs/studio.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "filesystem/filesystem.h"
#include "studio/mdl.h"
#include "studio/vtx.h"
#include "studio/vvd.h"
#include "tier1/diagnostic.h"

namespace p9 {

struct StudioModelData {
  std::string mdl_path;  // as given ("models/x.mdl")
  MdlFile mdl;
  VvdFile vvd;
  VtxFile vtx;
};

// Reads mdl_path ("models/x.mdl", either slash, any case) and its siblings through `fs`: NAME.vvd,
// and NAME.dx90.vtx (Source SDK 2013's DX9 name), else NAME.vtx (the later branches' name), else
// NAME.dx80.vtx, else NAME.sw.vtx (studiomdl writes the same strips into each). Checksums and
// every index between the files are checked.
[[nodiscard]] std::optional<StudioModelData> LoadStudioModel(const FileSystem& fs, std::string_view mdl_path, Diagnostics& d);
// The same from bytes; the messages name mdl_path and the siblings' names derived from it
// (NAME.vvd, NAME.dx90.vtx).
[[nodiscard]] std::optional<StudioModelData> LoadStudioModelFromBytes(std::string mdl_path, std::span<const std::byte> mdl,
                                                                      std::span<const std::byte> vvd,
                                                                      std::span<const std::byte> vtx, Diagnostics& d);

struct StudioDrawVertex {
  glm::vec3 pos{0}, normal{0};
  glm::vec2 uv{0};
  glm::vec4 tangent{0};  // xyz skinned, w (the bitangent sign) kept; zero when the VVD has none
  int vvd_index = 0;     // index into vvd.vertices (LOD 0)
};

struct StudioDrawBatch {
  int texture = 0;  // mdl.textures index after the skin remap
  std::uint32_t first_index = 0, index_count = 0;
};

struct StudioDrawMesh {
  std::vector<StudioDrawVertex> vertices;
  // Triangle list, CLOCKWISE seen from the front (D3D9's front face, as the engine's ModelMesh
  // and world mesh): studiomdl already stores them so (docs/studio.md, "Winding").
  std::vector<std::uint32_t> indices;
  std::vector<StudioDrawBatch> batches;
  glm::vec3 bounds_min{0}, bounds_max{0};
};

// LOD 0, body group 0 (models[0]) of each body part, skin family `skin` (out of range: family 0
// and a warning), each vertex skinned to the bind pose: the weighted sum over its bones of
// bone-to-model(rest) x poseToBone. Order: body part, model, mesh; one batch per mesh that has
// triangles. `m` is a model LoadStudioModel* returned (whose cross-file indices are checked).
[[nodiscard]] std::optional<StudioDrawMesh> BuildStudioDrawMesh(const StudioModelData& m, int skin, Diagnostics& d);

// Every VVD LOD 0 vertex skinned to the bind pose as BuildStudioDrawMesh skins it (index i is
// vvd.vertices[i]); the bounds of all of them are the model's LOD 0 bounds.
std::vector<StudioDrawVertex> StudioBindPoseVertices(const StudioModelData& m);
// The triangles a strip group draws (a triangle list's indices / 3; a strip's non-degenerate ones).
std::size_t StudioStripGroupTriangles(const VtxStripGroup& group);

// Each bone's rest bone-to-model transform (Source: the rest pos/quat concatenated down the
// parent chain as R_ConcatTransforms does), rows of a matrix3x4_t.
std::vector<std::array<float, 12>> StudioRestBoneToModel(const MdlFile& mdl);

// "materials/<cdmaterials[i]><texture>.vmt" for each $cdmaterials folder in order, joined as
// studiorender's LoadMaterials does (a leading slash dropped from both, a slash added after a
// folder that lacks one, backslashes made forward). Empty when `texture` is out of range.
std::vector<std::string> StudioMaterialCandidates(const MdlFile& mdl, int texture);
// The first candidate `fs` has, or nothing.
[[nodiscard]] std::optional<std::string> ResolveStudioMaterial(const MdlFile& mdl, int texture, const FileSystem& fs);

}  // namespace p9
