// How closely parallax9's rebuilt cubemaps reproduce the ones the engine baked into a BSP
// (`tradeoff MAP.bsp`'s "capture" list, docs/accuracy.md "Rebuilt against baked captures"): per
// sample, the rebuilt cube at the baked one's size against the pakfile's VTF (HDR where the map
// has it), face by face and overall, linear RGB, PSNR with peak 1 as every tradeoff figure.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "engine/bspmap.h"
#include "reference/reference.h"

namespace p9 {

struct CaptureComparison {
  std::string sample;  // the cubemap texture, "maps/<map>/c<x>_<y>_<z>"
  int size = 0;        // face pixels, the baked one's
  std::string baked;   // "hdr" or "ldr": which pakfile VTF was compared
  std::array<ReflectionError, 6> faces{};  // D3DCUBEMAP_FACES order (+X -X +Y -Y +Z -Z), as the VTF stores them
  ReflectionError overall;
  std::string problem;  // non-empty: not compared, and why (no baked VTF, sizes differ, unreadable file)
};

// Compares `sample`'s baked VTF in `map`'s pakfile with the rebuilt cube strip `rebuilt` (an EXR
// N wide and 6N high, buildcubemaps' output). Never throws; a problem is returned, not reported.
[[nodiscard]] CaptureComparison CompareCapture(const BspMap& map, const BspCubemapSample& sample, const std::filesystem::path& rebuilt);

}  // namespace p9
