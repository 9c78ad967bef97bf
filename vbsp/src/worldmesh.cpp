#include "vbsp/worldmesh.h"

#include <cctype>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "tier1/dispblend.h"
#include "tier1/toolmaterials.h"
#include "vbsp/displacement.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

bool StartsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// A displacement side's grid: texture coordinates from the flat (base quad) positions, as
// CCoreDispInfo::CalcDispSurfCoords interpolates the base face's corner coordinates (the same
// thing, since Source's coordinates are affine in the position).
void AddDisplacement(const BrushSide& side, std::vector<std::uint32_t>& indices, glm::ivec2 size, WorldMesh& mesh) {
  const auto surface = BuildDisplacementSurface(side.winding, side.plane.normal, *side.dispinfo);
  if (!surface) return;  // BuildBrush already reported a face that is not a quad
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (std::size_t i = 0; i < surface->positions.size(); ++i) {
    WorldVertex v;
    v.position = glm::vec3(surface->positions[i]);
    v.normal = glm::vec3(surface->normals[i]);
    v.uv = SideTexCoord(side.uaxis, side.vaxis, surface->flat_positions[i], size);
    v.tangent = SideTangent(side.uaxis.axis, side.vaxis.axis, surface->normals[i]);
    // LoadVmf checked the rows' lengths (one alpha per vertex); an empty array is an older map's.
    if (i < side.dispinfo->alphas.size()) v.alpha = DisplacementBlend(side.dispinfo->alphas[i]);
    mesh.vertices.push_back(v);
  }
  for (const std::uint32_t index : surface->indices) indices.push_back(base + index);
}

}  // namespace

bool IsDrawnBrushEntity(std::string_view classname) {
  static const char* const kVolumes[] = {"parallax_obb", "cubemap_obb", "func_areaportal", "func_areaportalwindow",
                                         "func_occluder", "func_viewportal", "func_clip_vphysics", "func_precipitation",
                                         "func_vehicleclip", "func_ladderendpoint", "func_buyzone", "func_bomb_target"};
  const std::string name = ToLowerForwardSlashes(classname);
  if (StartsWith(name, "trigger_")) return false;
  for (const char* volume : kVolumes)
    if (name == volume) return false;
  return true;
}

glm::vec2 SideTexCoord(const VmfTextureAxis& u, const VmfTextureAxis& v, const glm::dvec3& position, glm::ivec2 size) {
  const double width = size.x > 0 ? size.x : 1.0, height = size.y > 0 ? size.y : 1.0;
  const double us = u.scale != 0 ? u.scale : 1.0, vs = v.scale != 0 ? v.scale : 1.0;
  return {static_cast<float>((glm::dot(position, u.axis) / us + u.shift) / width),
          static_cast<float>((glm::dot(position, v.axis) / vs + v.shift) / height)};
}

glm::vec4 SideTangent(const glm::dvec3& s, const glm::dvec3& t, const glm::dvec3& normal) {
  glm::dvec3 bitangent = glm::cross(normal, s);  // GetBumpNormals: smoothBasis[1] = N x s
  if (glm::dot(bitangent, bitangent) < 1e-20)  // no usable s axis: any frame around the normal, never a zero one
    bitangent = glm::cross(normal, std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
  const glm::dvec3 tangent = glm::normalize(glm::cross(bitangent, normal));  // smoothBasis[0]
  const bool left_handed = glm::dot(normal, glm::cross(s, t)) < 0;
  return {glm::vec3(tangent), left_handed ? -1.0f : 1.0f};
}

WorldMesh BuildWorldMesh(const std::vector<CompiledBrush>& brushes, const MaterialSizeFn& material_size) {
  // Collect triangles per material first so each material's batch is contiguous.
  std::vector<std::string> order;
  std::unordered_map<std::string, std::vector<std::uint32_t>> per_material;
  std::unordered_map<std::string, glm::ivec2> sizes;
  WorldMesh mesh;
  auto batch = [&](const std::string& material) -> std::vector<std::uint32_t>& {
    if (!per_material.count(material)) {
      order.push_back(material);
      sizes[material] = material_size ? material_size(material) : glm::ivec2(0);
    }
    return per_material[material];
  };
  for (const CompiledBrush& brush : brushes) {
    if (!IsDrawnBrushEntity(brush.owner.classname)) continue;
    // vbsp removes a brush with a displacement from the world and keeps only its displacement
    // surfaces (LoadSolidCallback: HasDispInfo -> DispGetFaceInfo, numsides = 0).
    bool displaced = false;
    for (const BrushSide& side : brush.sides) displaced = displaced || side.has_dispinfo;
    for (const BrushSide& side : brush.sides) {
      if (side.winding.size() < 3 || IsNeverDrawnToolMaterial(side.material)) continue;
      if (displaced) {
        if (side.dispinfo) AddDisplacement(side, batch(side.material), sizes[side.material], mesh);
        continue;
      }
      auto& indices = batch(side.material);
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (const glm::dvec3& p : side.winding) {
        WorldVertex v;
        v.position = glm::vec3(p);
        v.normal = glm::vec3(side.plane.normal);
        v.uv = SideTexCoord(side.uaxis, side.vaxis, p, sizes[side.material]);
        v.tangent = SideTangent(side.uaxis.axis, side.vaxis.axis, side.plane.normal);
        mesh.vertices.push_back(v);
      }
      // A fan keeps the winding's clockwise order.
      for (std::uint32_t i = 2; i < side.winding.size(); ++i) indices.insert(indices.end(), {base, base + i - 1, base + i});
    }
  }
  for (const std::string& material : order) {
    const auto& indices = per_material[material];
    mesh.batches.push_back({material, static_cast<std::uint32_t>(mesh.indices.size()), static_cast<std::uint32_t>(indices.size())});
    mesh.indices.insert(mesh.indices.end(), indices.begin(), indices.end());
  }
  return mesh;
}

}  // namespace p9
