// The vertex shader for stdshaders_blend_ps20b: the standard one plus each slot's influence unit
// position (vertex c16 + 3k; affine in the world position, so interpolation keeps it exact).
// BLEND: two slots
#version 450
#define BLEND 2
#define LIGHTMAP  // and the lightmap coordinate, for the world's blended draws
#include "common/vs_body.inc"
