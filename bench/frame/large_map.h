// frame_bench's `large_map`: a generated map of 2,000 pillars (10,000 visible faces) on 64 floor
// tiles in an open 4000 x 4000 field, 200 materials, and 64 cubemap samples (one per tile, each
// with a box volume over its tile: aabb). Written once into a folder (the VMF and a game folder of
// VMTs whose textures come from the bundled scenes' game folder, which is searched too).
#pragma once

#include <filesystem>
#include <string>

namespace p9 {

inline constexpr int kLargeMapPillars = 2000;
inline constexpr int kLargeMapMaterials = 200;  // 199 pillar materials and the floor's
inline constexpr int kLargeMapSamples = 64;

// Writes DIR/large_map.vmf and DIR/game/materials/large/*.vmt (skipped when they exist with the
// same contents). Returns an empty string or the error.
[[nodiscard]] std::string WriteLargeMap(const std::filesystem::path& dir);

}  // namespace p9
