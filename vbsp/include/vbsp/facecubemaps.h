// Which cubemap sample each brush face reflects, and the patched materials that carry the choice
// to the shader (vbsp: Cubemap_FixupBrushSidesMaterials / Cubemap_CreateTexInfo in cubemap.cpp,
// and Mapbase's parallax keys).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vbsp/brush.h"
#include "vbsp/cubemaps.h"
#include "vbsp/vpd.h"

namespace p9 {

struct FaceCubemap {
  int solid_id = 0;
  int side_id = 0;
  int sample = -1;  // index into the samples
};

// vbsp's assignment for every drawn face (drawn brush entities, no tool materials): a sample whose
// `sides` list names the face; otherwise the nearest sample in front of the face's plane
// (measured from the winding's centre); otherwise the nearest sample. No samples: empty.
std::vector<FaceCubemap> AssignFaceCubemaps(const std::vector<CompiledBrush>& brushes, const std::vector<CubemapSample>& samples);

// "maps/<map>/<material>_<x>_<y>_<z>": the material lowercased with forward slashes, x y z the
// sample origin truncated to integers (vbsp's GeneratePatchedName).
std::string PatchedMaterialName(std::string_view map, std::string_view material, const glm::dvec3& origin);

// The patch VMT for `original` reflecting the sample `vpd` describes:
//   "patch" { "include" "materials/<original>.vmt"
//             "insert" { "$envmap" "maps/<map>/c<x>_<y>_<z>" [parallax keys] } }
// Parallax keys (Mapbase's), for every mode but none: "$envmapparallax" "1", "$envmaporigin"
// "[x y z]" and, for aabb and obb, "$envmapparallaxobb1..3" "[a b c d]" (the unit-box rows).
std::string PatchedMaterialText(std::string_view original, std::string_view map, const VpdData& vpd);

}  // namespace p9
