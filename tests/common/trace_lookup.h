// Looking up a traced draw's registers and samplers (shaderapi/trace.h), for suites that check
// what a draw carried.
#pragma once

#include "shaderapi/trace.h"

namespace p9::test {

// Pixel shader float constant c<reg> as the draw traced it, or null.
inline const TracedConstant* PixelConstant(const DrawRecord& r, int reg) {
  for (const TracedConstant& c : r.constants)
    if (c.stage == "ps" && c.kind == "float" && c.reg == reg) return &c;
  return nullptr;
}

// The draw's cube texture, or null.
inline const TracedTexture* CubeTexture(const DrawRecord& r) {
  for (const TracedTexture& t : r.textures)
    if (t.type == "cube") return &t;
  return nullptr;
}

}  // namespace p9::test
