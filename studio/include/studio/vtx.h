// The .dx90.vtx file (Source: public/optimize.h, OptimizedModel::FileHeader_t version 7, packed
// to 1 byte): body parts -> models -> LODs -> meshes -> strip groups -> strips, with each strip
// group's vertices (origMeshVertID into the MDL mesh) and 16-bit indices into those vertices.
// Source SDK 2013's layout (25-byte strip groups, 27-byte strips) is read, or, when the file does
// not hold together that way, the later branches' (33 and 35 bytes: numTopologyIndices) (docs/studio.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tier1/diagnostic.h"

namespace p9 {

inline constexpr int kVtxVersion = 7;
inline constexpr std::size_t kVtxHeaderSize = 36;
inline constexpr std::size_t kVtxBodyPartSize = 8;
inline constexpr std::size_t kVtxModelSize = 8;
inline constexpr std::size_t kVtxModelLodSize = 12;
inline constexpr std::size_t kVtxMeshSize = 9;
inline constexpr std::size_t kVtxStripGroupSize = 25;
inline constexpr std::size_t kVtxStripSize = 27;
// The later branches' records (Left 4 Dead 2, Portal 2, CS:GO: numTopologyIndices, topologyOffset
// appended), same version number.
inline constexpr std::size_t kVtxStripGroupSizeTopology = 33;
inline constexpr std::size_t kVtxStripSizeTopology = 35;
inline constexpr std::size_t kVtxVertexSize = 9;
inline constexpr std::uint8_t kVtxStripIsTriList = 0x01;   // STRIP_IS_TRILIST
inline constexpr std::uint8_t kVtxStripIsTriStrip = 0x02;  // STRIP_IS_TRISTRIP

struct VtxVertex {
  std::array<std::uint8_t, 3> bone_weight_index{};
  int num_bones = 0;
  int orig_mesh_vert_id = 0;  // vertex of the MDL mesh (relative to its vertex_offset)
  std::array<std::int8_t, 3> bone_id{};
};

struct VtxStrip {
  int num_indices = 0, index_offset = 0;    // into the strip group's indices
  int num_vertices = 0, vertex_offset = 0;  // into the strip group's vertices
  int num_bones = 0;
  std::uint8_t flags = 0;
};

struct VtxStripGroup {
  std::vector<VtxVertex> vertices;
  std::vector<std::uint16_t> indices;  // into `vertices`, checked
  std::vector<VtxStrip> strips;        // ranges checked
  std::uint8_t flags = 0;
};

struct VtxMesh {
  std::vector<VtxStripGroup> strip_groups;
  std::uint8_t flags = 0;
};

struct VtxModelLod {
  std::vector<VtxMesh> meshes;
  float switch_point = 0;
};

struct VtxModel {
  std::vector<VtxModelLod> lods;
};

struct VtxBodyPart {
  std::vector<VtxModel> models;
};

struct VtxFile {
  int version = 0;
  int vert_cache_size = 0;
  int max_bones_per_strip = 0, max_bones_per_tri = 0, max_bones_per_vert = 0;
  std::int32_t checksum = 0;
  int num_lods = 0;
  bool topology_extension = false;  // read with the 33/35-byte strip group and strip records
  std::vector<VtxBodyPart> bodyparts;
};

[[nodiscard]] std::optional<VtxFile> ReadVtx(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d);

}  // namespace p9
