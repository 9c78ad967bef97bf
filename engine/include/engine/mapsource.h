// The map a Scene draws, whichever file it came from: parallax9's own compile of a VMF, or a BSP
// that VBSP compiled (docs/bsp.md). Both become the same MapSource — entities, the world's meshes
// per owning entity, and every cubemap sample's CCubemapTexture — so the renderer, the trace and
// `tradeoff` have one path (Source: the engine's world model, filled by Mod_LoadBrushModel).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/bsplighting.h"
#include "engine/lightmap.h"
#include "engine/mapload.h"
#include "engine/props.h"
#include "materialsystem/imaterialsystem.h"
#include "vbsp/worldmesh.h"
#include "vmf/vmf.h"

namespace p9 {

struct SkySource;  // engine/sky.h

// Who a draw belongs to, for the per-draw trace.
struct DrawOwner {
  std::string classname;
  std::string targetname;
  int id = 0;
};

// One entity's drawn faces (the world's, or a brush entity's).
struct WorldPart {
  DrawOwner owner;
  WorldMesh mesh;
};

struct MapSource {
  VmfMap map;          // entities (worldspawn's keys, lights, props, cameras); solids only from a VMF
  LoadedMap compiled;  // cubemap samples with their textures and parallax data
  std::vector<WorldPart> world;
  // The world's lightmap when the map brings its own (a BSP's VRAD luxels, engine/bsplighting.h),
  // its `uvs` per triangle in the order of `world`'s parts, batches and triangles; otherwise the
  // scene bakes one from the light entities (engine/lightmap.h).
  std::optional<Lightmap> lightmap;
  // How models are lit when the map says (a BSP's leaf ambient samples and world lights);
  // null: from the light entities, as a VMF.
  std::shared_ptr<const BspModelLighting> model_lighting;
  // A compiled map's sky faces and 3D skybox room (engine/sky.h LoadSkySource); null for a VMF,
  // whose sides say where its sky is.
  std::shared_ptr<const SkySource> sky = nullptr;
  // A compiled map's static props (the sprp game lump, CollectStaticProps); a VMF's are entities.
  std::vector<PropInstance> static_props;
  // Which of the pakfile's static prop lighting files a BSP's lighting reads: "sp_hdr_" (HDR) or
  // "sp_" (LDR), then N.vhv; empty: none (a VMF, or a map VRAD did not light).
  std::string vhv_prefix;
};

// A VMF and its compile output: brushes rebuilt from the VMF (the compile output keeps no mesh),
// sides given their patched materials, then map load (LoadCompiledMap). Materials must already
// search `compiled` first. Errors give nullopt.
[[nodiscard]] std::optional<MapSource> LoadVmfMapSource(const std::filesystem::path& vmf, const std::filesystem::path& compiled,
                                                        IMaterialSystem& materials, Diagnostics& diagnostics);

// The drawn faces of `brushes`, one part per owning entity (ids ascending), sized by their
// materials' base textures.
std::vector<WorldPart> BuildWorldParts(std::vector<CompiledBrush> brushes, IMaterialSystem& materials);

}  // namespace p9
