// The compile step ("vbsp" here): a VMF becomes everything map load and the shaders need.
//
//   OUTDIR/cubemaps/c<x>_<y>_<z>.vpd          one per cubemap sample (vpd.h)
//   OUTDIR/cubemaps/geometry.exr              convex planes / concave triangles (texturepack)
//   OUTDIR/materials/maps/<map>/*.vmt         patched materials for faces that reflect env_cubemap
//   OUTDIR/maps/<map>.json                    the manifest: samples, geometry, face assignments
//
// Every output is staged and replaced together at the end (tier1 StagedFiles), the manifest
// last, so a failed or interrupted compile leaves an earlier OUTDIR as it was. docs/compile.md.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vbsp/brush.h"
#include "vbsp/cubemaps.h"
#include "vbsp/facecubemaps.h"
#include "vmf/vmf.h"
#include "vbsp/vpd.h"
#include "texturepack/layout.h"

namespace p9 {

// The compile's output format: bumped whenever what the compile writes changes (2: concave samples
// carry their convex hull's row; 3: VPDs carry their rows' plane/triangle counts; 4: geometry
// layout 2, convex rows carry their edges, and only right-angled boxes are OBBs), so render caches
// built by an older compile are rebuilt.
inline constexpr int kCompiledMapVersion = 4;

struct CompileOptions {
  std::vector<std::filesystem::path> games;  // where materials/ are found (Source's -game)
  GeometryPrecision precision = GeometryPrecision::kRGBA32F;
};

struct PatchedMaterial {
  std::string name;      // "maps/<map>/<material>_<x>_<y>_<z>"
  std::string original;  // the material the face had, as the map writes it
  int sample = -1;
  std::string text;      // the patch VMT
};

struct CompiledMap {
  std::string name;    // the map's file stem
  std::string source;  // the VMF's absolute path (the manifest's "source", for rendering a compile output)
  std::vector<CompiledBrush> brushes;
  std::vector<CubemapSample> samples;
  std::vector<VpdData> vpds;  // per sample, rounded as stored (what load reads back)
  std::vector<FaceCubemap> faces;
  std::vector<PatchedMaterial> materials;
  std::map<int, std::string> side_materials;  // side id -> patched material name
  GeometryTexture geometry;                   // one row per convex/concave sample
};

// Builds brushes, samples, modes, face assignments, patched materials and the geometry texture.
// Missing materials are warnings (one per name); geometry that cannot be packed (over the
// texture's limits) is an error for that sample, which falls back to its box or no correction.
CompiledMap CompileMap(const VmfMap& map, const CompileOptions& options, Diagnostics& diagnostics);

// Writes every output under `out_dir` (see above). `progress` gets one line per file written.
// Returns an empty string or the error; on error nothing under out_dir has changed.
[[nodiscard]] std::string WriteCompiledMap(const CompiledMap& map, const std::filesystem::path& out_dir,
                                           const std::function<void(const std::string&)>& progress = {});

// The manifest's path for `map_name` under `out_dir`.
std::filesystem::path ManifestPath(const std::filesystem::path& out_dir, std::string_view map_name);

}  // namespace p9
