// ICubemapTexture: an env_cubemap that knows how it is to be applied (the dissertation's
// "Attempt #2": parallax-corrected cubemaps carried by the texture itself). FindTexture returns
// a CCubemapTexture, which is a CTexture, when nAdditionalCreationFlags has
// TEXTUREFLAGS_PARALLAX_CUBEMAP; everything else sees a plain ITexture, and code that knows asks
// for this interface with GetCubemapInterface().
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "materialsystem/itexture.h"

namespace p9 {

// How the reflection vector is corrected before the cube lookup. The one definition: the map
// compiler (engine) chooses it, the texture carries it, the shaders specialise on it.
enum class ParallaxMode : std::uint8_t { kNone, kSphere, kAabb, kObb, kConvex, kConcave };
// "none", "sphere", "aabb", "obb", "convex", "concave" (the names maps, VPD files and traces use).
std::string_view ParallaxModeName(ParallaxMode mode);
// The mode named `name`, case-insensitively; nullopt for anything else (including "auto").
[[nodiscard]] std::optional<ParallaxMode> ParseParallaxMode(std::string_view name);

// Which volume, if any, gives the cubemap priority over its neighbours.
enum class PriorityVolume : std::uint8_t { kNone, kSphere, kObb };

// Which geometry the cubemap is applied to.
enum CubemapApplyTo : std::uint32_t {
  CUBEMAP_APPLY_BRUSHES = 0x1,
  CUBEMAP_APPLY_STATIC_PROPS = 0x2,
  CUBEMAP_APPLY_DYNAMIC_PROPS = 0x4,
  CUBEMAP_APPLY_ALL = 0x7,
};

// Three rows of a 3x4 affine matrix: unit = rows * vec4(world, 1). The unit box is [0, 1]^3, as in
// the dissertation and Mapbase's $envmapparallaxobb1..3.
using ObbMatrix = std::array<glm::vec4, 3>;

// env_cubemap "blenddistance" when a map does not set it: Godot 4's and Unity's 1 m probe blend
// distance is 39 units at Source's 1 unit = 1 inch, rounded to Hammer's 32 grid (docs/blending.md).
inline constexpr float kDefaultBlendDistance = 32.0f;

struct CubemapParallaxParams {
  glm::vec3 origin{0.0f};  // where the cubemap was sampled (env_cubemap origin)
  ParallaxMode mode = ParallaxMode::kNone;
  ObbMatrix obb{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)};  // world -> unit box
  float sphere_radius = 0.0f;
  glm::vec3 aabb_min{0.0f};
  glm::vec3 aabb_max{0.0f};
  int geometry_row = -1;  // row of the convex/concave geometry texture; -1 = none
  // Planes (convex) or triangles (concave) in that row, so a shader's loop bound can be the
  // sample's own ("model only what the scene requires"); 0 = unknown: the row's width bounds it.
  int geometry_count = 0;
  // Concave: the row of the volume's convex hull planes (the clamp and the edge fade) and their
  // count; -1 / 0 when it has none (the position is then not clamped and the fade is 1).
  int hull_row = -1;
  int hull_count = 0;
  std::uint32_t apply_to = CUBEMAP_APPLY_ALL;
  int priority = 0;
  PriorityVolume influence = PriorityVolume::kNone;
  float influence_radius = 0.0f;  // kSphere, centred on `origin`
  ObbMatrix influence_obb{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)};  // kObb: world -> unit box
  bool require_inside = false;  // apply only to points inside the priority volume
  // Blending (--blend K >= 2): the weight rises from 0 on the influence boundary to 1 this far
  // inside it (env_cubemap "blenddistance"; docs/blending.md).
  float blend_distance = kDefaultBlendDistance;

  friend bool operator==(const CubemapParallaxParams&, const CubemapParallaxParams&) = default;
};

class ICubemapTexture {
 public:
  virtual const CubemapParallaxParams& GetParallaxParams() const = 0;
  virtual void SetParallaxParams(const CubemapParallaxParams& params) = 0;
  // False until SetParallaxParams: a cubemap no map sample owns (a material's own "$envmap"
  // texture) carries nothing, and the shader then reads the material's parallax keys, as Source's
  // VDC and Mapbase shaders do. Implementations that always carry data keep this default.
  virtual bool HasParallaxParams() const { return true; }
  virtual glm::vec3 GetSampleOrigin() const = 0;
  virtual ParallaxMode GetParallaxMode() const = 0;
  virtual bool AppliesTo(std::uint32_t geometry) const = 0;
  // Inside the sphere (distance to origin <= radius) or the OBB (0 <= unit <= 1 on every axis);
  // always false for PriorityVolume::kNone.
  virtual bool IsPointInPriorityVolume(const glm::vec3& point) const = 0;
  bool IsInPriorityVolume(const glm::vec3& point) const { return IsPointInPriorityVolume(point); }
  // Whether the cubemap may be used at `point`: false only with require_inside outside the volume.
  virtual bool MayApplyAt(const glm::vec3& point) const = 0;
  virtual ITexture* GetTexture() = 0;
  // The geometry texture holding this sample's convex planes or concave triangles (row
  // GetParallaxParams().geometry_row); null when the mode needs none. Set by map load.
  virtual ITexture* GetGeometryTexture() const { return nullptr; }
  virtual void SetGeometryTexture(ITexture* /*texture*/) {}

 protected:
  virtual ~ICubemapTexture() = default;
};

// The cubemap interface of a texture FindTexture made with TEXTUREFLAGS_PARALLAX_CUBEMAP, or null.
ICubemapTexture* GetCubemapInterface(ITexture* texture);

// Transforms a world point into an OBB's unit space.
glm::vec3 ToUnitBox(const ObbMatrix& matrix, const glm::vec3& point);

}  // namespace p9
