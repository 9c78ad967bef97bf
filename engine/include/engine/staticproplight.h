// A BSP static prop's baked light: VRAD's per-vertex colours in the pakfile's sp_N.vhv (LDR) or
// sp_hdr_N.vhv (HDR), N the prop's index in the sprp lump. The layout is Source SDK 2013's
// materialsystem/hardwareverts.h (HardwareVerts::FileHeader_t, version 2, packed: a 40-byte header,
// 28-byte mesh headers, then each mesh's colours at its offset); the order of the meshes and their
// colours is vrad/vradstaticprops.cpp's ApplyLightingToStaticProp + SerializeLighting: for every
// body part, model, VTX LOD, mesh and strip group, one mesh of that strip group's vertex count,
// vertex k lit as the model's vertex (mesh vertexoffset + the strip group vertex's origMeshVertID).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "filesystem/filesystem.h"
#include "tier1/diagnostic.h"

namespace p9 {

struct StudioModelData;  // studio/studio.h

struct VhvMesh {
  std::uint32_t lod = 0;
  std::vector<glm::vec3> light;  // linear, per strip-group vertex (VhvByteToLinear of each byte)
};

struct VhvFile {
  int version = 0;
  std::uint32_t checksum = 0;      // the .mdl's
  std::uint32_t vertex_flags = 0;  // VERTEX_COLOR (0x4) as VRAD writes it
  std::uint32_t vertex_size = 0;   // 4: b, g, r, a
  std::vector<VhvMesh> meshes;
};

// VRAD stores LinearToVertexLight(x) = min(1, 0.5 x^(1/2.2)) (mathlib BuildGammaTable, overbright 2)
// in bytes; the vertex shader's GammaToLinear(2 c) (common_vs_fxc.h DoLighting, cOverbright = 2)
// undoes it: (2 c / 255)^2.2.
float VhvByteToLinear(std::uint8_t c);

// Every problem is an error naming `file`, the structure and the value: a short header, a version
// other than 2, a vertex size other than 4, a mesh header or colour range past the end, a count that
// disagrees with the meshes' sum.
[[nodiscard]] std::optional<VhvFile> ReadVhv(std::span<const std::byte> bytes, const std::string& file, Diagnostics& diagnostics);

// The baked light of each .vvd vertex (LOD 0), from the file's LOD-0 meshes walked as VRAD wrote
// them. A checksum other than the model's, or meshes that do not match its VTX (count, LOD, vertex
// counts), is a warning naming `file` and gives nullopt: the prop is then lit as a dynamic one, as
// the engine falls back when a colour mesh does not fit.
[[nodiscard]] std::optional<std::vector<glm::vec3>> VhvVertexLight(const VhvFile& vhv, const StudioModelData& model, const std::string& file,
                                                                   Diagnostics& diagnostics);

// `name` ("sp_hdr_3.vhv") through `files` (the pakfile is searched first), read and matched to
// `model`: each .vvd vertex's light, or nullopt when the file is missing (silently: the caller
// counts those) or does not fit (reported).
[[nodiscard]] std::optional<std::vector<glm::vec3>> StaticPropLight(const FileSystem& files, const std::string& name, const StudioModelData& model,
                                                                    Diagnostics& diagnostics);

}  // namespace p9
