// buildcubemaps: every cubemap sample's six faces rendered from its origin with the scene itself,
// twice as Source does (the second pass sees the first pass's reflections), saved as half-float
// OpenEXR cube environments and loaded back as the sample's texture maps/<map>/c<x>_<y>_<z>.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/scene.h"

namespace p9 {

struct BuildCubemapsOptions {
  int passes = 2;
  int size_override = 0;  // > 0: every face this size instead of the sample's cubemapsize
  std::function<void(const std::string&)> progress;
};

// The world -> clip rows rendering cube face `face` (D3DCUBEMAP_FACES order) from `origin`: 90
// degrees, the face's direction forward and the face table's "up" (docs/architecture.md); the
// image comes out mirrored left-right relative to the face's texel layout (the cube convention is
// left-handed), which BuildCubemaps undoes.
std::array<glm::vec4, 4> CubeFaceViewProjection(const glm::dvec3& origin, int face, double z_near = 1, double z_far = 32768);

// Writes OUTDIR/cubemaps/c<x>_<y>_<z>.exr (a vertical strip +X -X +Y -Y +Z -Z, OpenEXR envmap
// "cube", half float), links OUTDIR/materials/maps/<map>/c<x>_<y>_<z>.exr to it, and reloads the
// scene's cubemaps. Each file is written atomically. Returns an empty string or the error.
[[nodiscard]] std::string BuildCubemaps(Scene& scene, IShaderAPI& api, const std::filesystem::path& out_dir, const BuildCubemapsOptions& options = {});

}  // namespace p9
