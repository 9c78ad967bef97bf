// Included by included_ps20b.glsl (tests/shadercompile): a helper from an include directory,
// itself including a file next to it.
#ifndef P9TEST_TINT_INC
#define P9TEST_TINT_INC
#include "scale.inc"
vec4 p9TestTint(vec4 color, vec4 tint) { return color * tint * P9TEST_SCALE; }
#endif
