// The shader API's built-in test scene (test support: linked by the shaderapi tests and benchmarks,
// never by the tool): a handful of draws that exercise each convention a reflection shader depends
// on, rendered headlessly and compared with golden images (tests/golden/testscene/).
//
//   solid     constant colour from pixel register c0
//   textured  a 4x4 quadrant texture (top-left red, top-right green, bottom-left blue,
//             bottom-right white): proves the D3D9 texture origin (uv 0,0 = top-left)
//   cube      a lat-long view of a cubemap whose faces have distinct colours, brighter in the
//             upper half of each face image: proves face selection and orientation
//   winding   a clockwise and a counter-clockwise triangle with D3DCULL_CCW: only the clockwise
//             (D3D9 front-facing) one is drawn
//   float     an RGBA32F target holding values outside 0..1, read back exactly
#pragma once

#include <array>
#include <string>
#include <vector>

#include "shaderapi/ishaderapi.h"

namespace p9::testscene {

struct RenderedImage {
  std::string name;  // "solid", "textured", ...
  Image image;
  bool hdr = false;  // values outside 0..1; write as EXR, show normalised as PNG
};

// Face colours of the test cubemap, indexed by CubeFace (+X red, -X cyan, +Y green, -Y magenta,
// +Z blue, -Z yellow). The top half of every face image has these; the bottom half half of them.
std::array<std::array<float, 3>, 6> CubeFaceColors();

// The value the float target holds at pixel (x, y) of a size x size target (shader formula).
std::array<float, 4> FloatTargetValue(int x, int y, int size);

// GLSL of the scene's vertex shader: position through the row matrix in c0..c3, texcoord0 out.
const char* TransformVertexShaderGlsl();

// Renders every part of the scene into size x size targets.
std::vector<RenderedImage> RenderTestScene(IShaderAPI& api, int size = 128);

}  // namespace p9::testscene
