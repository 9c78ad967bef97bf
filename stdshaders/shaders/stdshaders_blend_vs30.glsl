// The vertex shader for stdshaders_blend_ps30 (D3D9 pairs ps_3_0 with vs_3_0): the standard one
// plus each slot's influence unit position (vertex c16 + 3k).
// BLEND: four slots
#version 450
#define BLEND 4
#define LIGHTMAP  // and the lightmap coordinate, for the world's blended draws
#include "common/vs_body.inc"
