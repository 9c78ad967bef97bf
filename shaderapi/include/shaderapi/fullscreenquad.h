// A quad covering the whole render target, for passes that shade every pixel (the stability
// harness, tests, benchmarks).
#pragma once

#include "shaderapi/ishaderapi.h"

namespace p9 {

// Position (xyz, z = 0.5) + texcoord0 (uv), uv (0,0) at the top-left of the target, two triangles
// clockwise on screen (D3D9's front face).
[[nodiscard]] MeshHandle CreateFullscreenQuad(IShaderAPI& api);

}  // namespace p9
