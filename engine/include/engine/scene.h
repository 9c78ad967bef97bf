// A map ready to draw: the world's brushes as meshes with their (patched) materials, props with
// their own cubemaps, the lights, and every cubemap sample's CCubemapTexture from map load
// (Source: the engine's world model, static/dynamic props and light cache, condensed).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/mapload.h"
#include "engine/mapsource.h"
#include "engine/props.h"
#include "vmf/vmf.h"
#include "materialsystem/imaterialsystem.h"

namespace p9 {

struct SceneOptions {
  std::vector<std::filesystem::path> games;  // content (materials/, models/), searched after the compile output
  std::filesystem::path compiled;            // the compile step's OUTDIR for this map
};

// One sample of a blended draw, as the trace shows it (docs/trace-schema.md, "blend").
struct SceneBlendSlot {
  std::string sample;     // the sample's cubemap texture, "maps/<map>/c<x>_<y>_<z>"
  int place = 0;          // in the blending order (0 = first: highest priority, smallest influence)
  int slot = 0;           // register slot (the samples sorted by mode)
  std::string mode;       // its parallax mode
  bool base = false;      // the draw's own (K = 1) sample, which takes the uncovered weight
  std::string influence;  // "box", "sphere" or "everywhere"
  float blend_distance = 0;
  int priority = 0;
  int pixel_register = 0;   // first of its six pixel registers
  int vertex_register = 0;  // first of its three vertex registers (the influence rows)
  int sampler = 0;          // its cube sampler
};

// One device draw the scene issued: what material and entity it was for.
struct SceneDraw {
  std::string material;
  std::string shader;
  DrawOwner entity;
  std::vector<SceneBlendSlot> blend;  // empty unless the draw blended samples
};

// The material system searches the compile output first: it holds the patched materials and, once
// buildcubemaps has run, the cubemaps (OUTDIR/materials/maps/<map>/c*.exr).
class Scene {
 public:
  // Loads a VMF with its compile output (options.compiled) through LoadVmfMapSource; errors
  // (unreadable map, missing compile output) are reported and give nullptr. Missing materials,
  // textures and models are warnings (one per name).
  [[nodiscard]] static std::unique_ptr<Scene> Load(const std::filesystem::path& vmf, const SceneOptions& options, IMaterialSystem& materials,
                                                   IShaderAPI& api, Diagnostics& diagnostics);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // A map from either source (mapsource.h), drawn the same way. The material system must already
  // search what the source's materials come from.
  // Models are read through the material system's FileSystem (the game, the pakfile).
  [[nodiscard]] static std::unique_ptr<Scene> FromSource(MapSource source, IMaterialSystem& materials, IShaderAPI& api, Diagnostics& diagnostics);

  const VmfMap& Map() const;
  const LoadedMap& Compiled() const;
  // Draws the world and the props from `view` into the bound render target; appends one entry per
  // device draw to `draws` when given. `skip_props` leaves props out. The device's registers are
  // reset first (IShaderAPI::ResetRegisters): each view starts as on a new device.
  void Draw(const MaterialViewState& view, std::vector<SceneDraw>* draws = nullptr, bool skip_props = false);
  // Forces every sample to `mode` where its data allows it (none always; sphere, aabb and obb from
  // the volume's bounds or box; convex and concave only where the compile packed that geometry).
  // Returns one message per sample that keeps its own mode.
  [[nodiscard]] std::vector<std::string> ForceMode(ParallaxMode mode);
  // Every sample back to the data map load gave it (after ForceMode).
  void RestoreModes();
  // Re-reads the cubemap textures from disk after buildcubemaps wrote them (keeps their data).
  void ReloadCubemaps(Diagnostics& diagnostics);
  // After cubemap textures or their parallax data changed: materials re-snapshot, props' instance
  // data is rebuilt.
  void CubemapsChanged();
  // Most cubemap samples blended per pixel (--blend K, 1..4; docs/blending.md). 1 is Source's one
  // sample per draw and the default; from 2 on, every reflective draw gets the samples whose
  // influence meets its bounds (engine/cubemapblend.h), carried in its per-instance data.
  void SetBlend(int max_samples);
  int Blend() const;
  // Whether the world's brushes read the lightmap baked at load (engine/lightmap.h; the default
  // when it fitted) or light per pixel from the same lights; the two agree within the goldens'
  // tolerance (docs/performance.md, "Lightmaps"). Blended draws always light per pixel.
  void SetLightmapped(bool lightmapped);
  bool Lightmapped() const;
  // Moves every prop named `targetname` to `origin` (its model's origin), re-choosing its cubemap
  // and samples. False when no prop has the name.
  [[nodiscard]] bool MoveProp(std::string_view targetname, const glm::vec3& origin);
  // World bounds of the props named `targetname`; nullopt when none has the name.
  std::optional<std::pair<glm::vec3, glm::vec3>> PropBounds(std::string_view targetname) const;
  // The same in the order Draw issues them from `eye` (the world's batches nearest first, then the
  // props), for measuring overdraw.
  std::vector<std::array<glm::vec3, 3>> TrianglesAsDrawn(const std::array<float, 3>& eye) const;
  // Every drawn triangle in world space (world brushes and props), for ray tracing.
  std::vector<std::array<glm::vec3, 3>> Triangles() const;

 private:
  struct Impl;
  explicit Scene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace p9
