// The drawable world: brush faces triangulated, with Source's texture coordinates, batched by
// material (what vbsp's faces and the engine's world model become for rendering here).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/ext/vector_int2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vbsp/brush.h"

namespace p9 {

struct WorldVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec2 uv{0.0f};  // base texture coordinates (u right, v down, in texture widths/heights)
  glm::vec4 tangent{0.0f};  // SideTangent: the tangent frame $bumpmap is read in
  // WorldVertexTransition's blend, 0..1 ($basetexture at 0, $basetexture2 at 1): a displacement
  // vertex's alpha / 255 (VMF "alphas", BSP CDispVert::m_flAlpha; DisplacementBlend), 0 on brush faces. The stream
  // carries it as the vertex colour's alpha, where Source's shader reads it (docs/stdshaders.md).
  float alpha = 0.0f;
};

struct MeshBatch {
  std::string material;  // as written in the map
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
};

struct WorldMesh {
  std::vector<WorldVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, clockwise seen from the front (D3D9 front face)
  std::vector<MeshBatch> batches;      // one per material, in first-use order
};

// Brush entities drawn with the world (worldspawn, func_detail, func_brush, func_wall...) versus
// entities whose brushes only define volumes (trigger_*, parallax_obb, cubemap_obb, areaportals...).
bool IsDrawnBrushEntity(std::string_view classname);

// Width and height in texels of a material's base texture (Source divides the texture axes by
// it); return {0, 0} when unknown and the mesh uses 1 x 1 (UVs in world units / scale).
using MaterialSizeFn = std::function<glm::ivec2(std::string_view material)>;

// Source's texture coordinates of `position` on a side: u = (dot(p, uaxis) / uscale + ushift) /
// width, v likewise.
glm::vec2 SideTexCoord(const VmfTextureAxis& u, const VmfTextureAxis& v, const glm::dvec3& position, glm::ivec2 size);

// Source's tangent frame of a brush face (mathlib/bumpvects.cpp GetBumpNormals, the basis VRAD's
// bump lightmaps and the normal map share): xyz = the texture's s axis made perpendicular to
// `normal`, w = the bitangent's sign: bitangent = w * normalize(normal x s), w = -1 when s x t
// points against the normal (a floor's usual mapping, u east and v south, is one). A zero s
// (or one along the normal) gives (0, 0, 0, 1).
glm::vec4 SideTangent(const glm::dvec3& s, const glm::dvec3& t, const glm::dvec3& normal);

// Triangulates every drawn face of every drawn brush. A brush with a displacement side draws only
// its displacements, as vbsp removes such brushes from the world: each becomes its grid of
// 2 * 4^power triangles (BuildDisplacementSurface) in the side's material batch, with the side's
// texture coordinates at the undisplaced positions and per-vertex normals of the displaced surface.
WorldMesh BuildWorldMesh(const std::vector<CompiledBrush>& brushes, const MaterialSizeFn& material_size = {});

}  // namespace p9
