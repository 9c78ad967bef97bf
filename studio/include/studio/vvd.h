// The .vvd file (Source: public/studio.h vertexFileHeader_t, version 4): LOD vertex counts, the
// fixup table, vertices and tangents. The vertices are kept as Source's mdlcache keeps them for
// root LOD 0: after the fixup table has been applied (Studio_LoadVertexes). docs/studio.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "tier1/diagnostic.h"

namespace p9 {

inline constexpr int kVvdVersion = 4;
inline constexpr std::size_t kVvdHeaderSize = 64;
inline constexpr std::size_t kVvdFixupSize = 12;
inline constexpr int kStudioMaxLods = 8;  // MAX_NUM_LODS

struct VvdVertex {
  std::array<float, 3> weights{};
  std::array<std::uint8_t, 3> bones{};
  int num_bones = 0;  // 1..3
  glm::vec3 pos{0}, normal{0};
  glm::vec2 uv{0};
};

struct VvdFile {
  int version = 0;
  std::int32_t checksum = 0;
  int num_lods = 0;
  std::array<int, kStudioMaxLods> lod_vertices{};
  int num_fixups = 0;                // as stored (the fixups are applied below)
  std::vector<VvdVertex> vertices;   // LOD 0, after the fixups
  std::vector<glm::vec4> tangents;   // the same order; empty when the file has none
};

[[nodiscard]] std::optional<VvdFile> ReadVvd(std::span<const std::byte> bytes, const std::string& file, Diagnostics& d);

}  // namespace p9
