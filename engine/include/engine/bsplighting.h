// A compiled map's own light, as VRAD baked it (docs/bsp.md, "Baked lighting"): the faces'
// lightmaps packed into one page for LightmappedGeneric's LIGHTMAP combo, and the light models
// take from the leaf they stand in (leaf ambient samples and world lights), Source's light cache.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bspfile/bspfaces.h"
#include "bspfile/bspfile.h"
#include "engine/lightmap.h"
#include "shaderapi/instancecontext.h"

namespace p9 {

// Which lumps light the map. The renderer is HDR, so the HDR lumps (53 with 58, 54, 51, 55) win
// where they hold luxels, as the engine picks them with mat_hdr_level 2; else the LDR ones.
enum class BspLightingSource { kNone, kLdr, kHdr };
std::string_view BspLightingSourceName(BspLightingSource source);  // "none", "ldr", "hdr"

struct BspLightingSummary {
  BspLightingSource source = BspLightingSource::kNone;
  int faces_lit = 0;         // faces with style-0 luxels in the chosen lumps
  std::vector<int> styles;   // every light style the faces use, ascending, once each
};
BspLightingSummary SummarizeBspLighting(const BspFile& file);

// The chosen lumps, or null for kNone; `faces` the dface_t records their lightofs belong to
// (LUMP_FACES_HDR where it is filled, else LUMP_FACES).
const BspLighting* ChosenLighting(const BspFile& file, BspLightingSource source, const std::vector<BspFace>** faces);

// The page: one block of (w + 1) x (h + 1) texels per lit face, holding its style-0 luxels
// (the flat lightmap of a SURF_BUMPLIGHT face) as linear RGB (TexLightToLinear, no further scale);
// faces without style-0 luxels (lightofs -1, SURF_NOLIGHT, or a map without light) share one
// white texel, as the engine draws them fullbright; faces whose styles lack 0 share one black texel.
// `uvs[f][v]` is drawn face f's vertex v in the page (0..1, at texel centres).
struct BspLightmapPage {
  Lightmap page;
  std::vector<std::vector<glm::vec2>> uvs;
  BspLightingSummary summary;
};
[[nodiscard]] std::optional<BspLightmapPage> BuildBspLightmap(const BspFile& file, const std::vector<BspDrawFace>& faces, std::string& error);

// A compressed ambient cube as the instance's ambient cube (+X -X +Y -Y +Z -Z, linear).
std::array<std::array<float, 3>, 6> AmbientCubeFromBsp(const BspCompressedLightCube& cube);

// How a model is lit in a compiled map (Source's light cache for a static or dynamic prop): the
// ambient cube of the leaf its lighting origin is in (the leaf's samples blended by
// 1 / (squared distance + 1), as the engine's Mod_LeafAmbientColorAtPos) and the
// kMaxInstanceLights world lights strongest there (LUMP_WORLDLIGHTS(_HDR)). Keeps its own copy of
// the tree and the lighting lumps, so it outlives the BspMap.
class BspModelLighting {
 public:
  BspModelLighting(const BspFile& file, BspLightingSource source);
  // Fills instance.ambient_cube and instance.lights; `fallback` is used where the map stores no
  // ambient sample for the leaf (a map without VRAD's lumps), and is returned as the `ambient`.
  void Light(const glm::dvec3& origin, const std::array<std::array<float, 3>, 6>& fallback, InstanceContext& instance) const;
  // The leaf `origin` is in (-1 outside the tree), and whether the map had a sample for it.
  int Leaf(const glm::dvec3& origin) const;
  const std::vector<InstanceLight>& WorldLights() const { return lights_; }

 private:
  BspFile tree_;  // planes, nodes, leafs and the chosen lighting lumps only
  BspLighting lighting_;
  std::vector<InstanceLight> lights_;
};

// A dworldlight_t as the shaders' light (the one light model, shaderapi/instancecontext.h): point,
// surface and quake lights with their three attenuation terms, spots with their cones
// (stopdot, stopdot2) and exponent along `normal`, a sky light as the directional sun travelling
// along `normal`; the colour is the intensity / 255 (VRAD's light units). Sky ambient
// (emit_skyambient) is in the leaf ambient samples already, so it gives nullopt.
std::optional<InstanceLight> InstanceLightFromWorldLight(const BspWorldLight& light);

}  // namespace p9
