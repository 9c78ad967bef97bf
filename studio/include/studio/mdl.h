// The .mdl file (Source: public/studio.h, studiohdr_t versions 44-49): what the renderer needs of
// it — name, checksum, flags, hulls, bones with their rest pose and poseToBone, textures,
// $cdmaterials folders, skin families, body parts, models and meshes. Animations, sequences,
// hitboxes, attachments, flexes and studiohdr2_t are not read. docs/studio.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "tier1/diagnostic.h"

namespace p9 {

inline constexpr int kStudioVersionMin = 44;
inline constexpr int kStudioVersionMax = 49;
inline constexpr std::size_t kStudioHeaderSize = 408;  // sizeof(studiohdr_t)
inline constexpr std::size_t kStudioBoneSize = 216;    // sizeof(mstudiobone_t)
inline constexpr std::size_t kStudioTextureSize = 64;  // sizeof(mstudiotexture_t)
inline constexpr std::size_t kStudioBodyPartSize = 16; // sizeof(mstudiobodyparts_t)
inline constexpr std::size_t kStudioModelSize = 148;   // sizeof(mstudiomodel_t)
inline constexpr std::size_t kStudioMeshSize = 116;    // sizeof(mstudiomesh_t)
inline constexpr std::size_t kStudioVertexSize = 48;   // sizeof(mstudiovertex_t)
inline constexpr std::size_t kStudioTangentSize = 16;  // sizeof(Vector4D)
inline constexpr int kStudioMaxBones = 128;            // MAXSTUDIOBONES

struct StudioBone {
  std::string name;
  int parent = -1;                    // -1 or an earlier bone (studiomdl sorts parents first)
  glm::vec3 pos{0};                   // rest position relative to the parent
  glm::quat quat{1, 0, 0, 0};         // rest rotation relative to the parent (glm: w first)
  std::array<float, 12> pose_to_bone{};  // matrix3x4_t rows: model (pose) space -> bone space
};

struct StudioMesh {
  int material = 0;       // skin reference: column of the skin table
  int num_vertices = 0;
  int vertex_offset = 0;  // first vertex, relative to the model's first
};

struct StudioModel {
  std::string name;
  int num_vertices = 0;
  // First vertex in the VVD's LOD 0 vertices (mstudiomodel_t::vertexindex is this times 48, a
  // byte offset; the tangents' tangentsindex is the same vertex times 16).
  int vertex_index = 0;
  std::vector<StudioMesh> meshes;
};

struct StudioBodyPart {
  std::string name;
  int base = 1;  // body value stride of this part (Source's body group arithmetic)
  std::vector<StudioModel> models;
};

struct MdlFile {
  int version = 0;
  std::int32_t checksum = 0;
  std::string name;
  std::int32_t flags = 0;
  glm::vec3 eye_position{0}, illum_position{0}, hull_min{0}, hull_max{0}, view_min{0}, view_max{0};
  std::vector<StudioBone> bones;
  std::vector<std::string> textures;     // mstudiotexture_t names, as stored
  std::vector<std::string> cdmaterials;  // $cdmaterials folders, in order, as stored
  std::vector<std::vector<int>> skins;   // family x skin reference -> texture index
  std::vector<StudioBodyPart> bodyparts;
};

// `file` names the file in messages. Nothing on errors (every one reported in `d`).
[[nodiscard]] std::optional<MdlFile> ReadMdl(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d);

}  // namespace p9
