// Finds a texture's file(s) in the search paths and loads them into TextureBits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "filesystem/filesystem.h"
#include "texture.h"

namespace p9 {

enum class LoadStatus : std::uint8_t { kOk, kNotFound, kError };

struct LoadResult {
  LoadStatus status = LoadStatus::kNotFound;
  TextureBits bits;
  std::string path;   // the file (or first face) loaded
  std::string error;  // kError: the file and what is wrong with it
};

// Source's skybox face suffixes in D3DCUBEMAP_FACES order: rt = +X, lf = -X, bk = +Y, ft = -Y,
// up = +Z, dn = -Z (Source's world is Z-up; VTF cube faces use the same order).
inline constexpr const char* kCubeFaceSuffixes[6] = {"rt", "lf", "bk", "ft", "up", "dn"};

// Each search path in order: for environment maps (TEXTUREFLAGS_ENVMAP or _PARALLAX_CUBEMAP)
// materials/NAME.hdr.vtf first, then materials/NAME.vtf (from a loose folder, VPK or pakfile),
// then the image formats and six faces (loose folders only: OpenImageIO reads files).
[[nodiscard]] LoadResult LoadTexture(const FileSystem& filesystem, const std::string& name, std::uint32_t flags);

}  // namespace p9
