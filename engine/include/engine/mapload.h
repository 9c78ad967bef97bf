// Map load: reads what the compile step wrote (it recomputes nothing) and gives every cubemap
// sample its texture, made with FindTexture(..., TEXTUREFLAGS_PARALLAX_CUBEMAP), with the sample's
// parallax data in its ICubemapTexture (the dissertation's "Attempt #2").
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vbsp/facecubemaps.h"
#include "vbsp/vpd.h"
#include "materialsystem/imaterialsystem.h"
#include "texturepack/layout.h"

namespace p9 {

struct LoadedCubemap {
  VpdData vpd;
  ITexture* texture = nullptr;          // "maps/<map>/c<x>_<y>_<z>"
  ICubemapTexture* cubemap = nullptr;   // its parallax interface (never null after a load)
};

struct LoadedMap {
  std::string name;
  std::vector<LoadedCubemap> cubemaps;  // in the manifest's order (the compile's sample order)
  std::optional<GeometryTexture> geometry;
  std::vector<FaceCubemap> faces;
  std::map<int, std::string> side_materials;  // side id -> patched material
};

// The CCubemapTexture data a VPD describes: origin, mode, unit-box rows (for aabb as well as obb),
// radius, bounds, geometry row, apply-to, priority and the priority volume (sphere around the
// origin, or the parallax volume as an OBB — its box rows, or its bounds for other shapes).
CubemapParallaxParams ParallaxParamsFromVpd(const VpdData& vpd);
// World -> unit box [0,1]^3 rows of the axis-aligned box lo..hi (a degenerate axis gives a 0 row).
ObbMatrix BoundsRows(const glm::dvec3& lo, const glm::dvec3& hi);

// Finishes a compile that was killed while committing its outputs (tier1's roll-forward journal
// in OUTDIR), so OUTDIR holds one whole compile; false, with an error naming the journal, when the
// journal is malformed. LoadCompiledMap calls it first.
[[nodiscard]] bool RecoverCompileOutput(const std::filesystem::path& out_dir, Diagnostics& diagnostics);

// Reads OUTDIR/maps/<map>.json and the files it names. Missing or malformed files are reported
// naming them; returns nullopt when the manifest or a VPD cannot be read.
[[nodiscard]] std::optional<LoadedMap> LoadCompiledMap(const std::filesystem::path& out_dir, std::string_view map_name,
                                                       IMaterialSystem& materials, Diagnostics& diagnostics);

// The VMF a compile output was made from: the "source" of its manifest OUTDIR/maps/<map>.json (the
// first by file name when there are several), read as LoadCompiledMap reads manifests, after
// RecoverCompileOutput. No manifest, one that is not a parallax9 manifest, and one without a
// "source" string are errors naming the folder or the manifest, and give nullopt.
[[nodiscard]] std::optional<std::filesystem::path> CompiledMapSource(const std::filesystem::path& out_dir, Diagnostics& diagnostics);

}  // namespace p9
