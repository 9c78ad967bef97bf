// Blended cubemaps, ps_3_0 (--blend 2..4; docs/blending.md): up to four samples per pixel in any
// mode (with the limits below). The slots are sorted by mode and each slot's mode is a dynamic combo (6 = unused) that
// SET_ENV_CUBEMAP_BLEND selects per draw. The convex/concave loop bounds are specialisation
// constants set per material to what its samples need; the validator checks them at their
// defaults (kMaxBlendPlanes, kMaxBlendTriangles).
// DYNAMIC: "MODE0" "0..5"
// DYNAMIC: "MODE1" "0..6"
// DYNAMIC: "MODE2" "0..6"
// DYNAMIC: "MODE3" "0..6"
// SKIP: $MODE1 < $MODE0 || $MODE2 < $MODE1 || $MODE3 < $MODE2
// Over ps_3_0's 512 instruction slots (the validator's estimate): two convex/concave slots, a convex
// one with three others, a concave one with two (the engine's sample choice, BlendComboFits in
// stdshaders/envmapblend.h, never asks for these).
// SKIP: ($MODE0 >= 4 && $MODE0 <= 5) + ($MODE1 >= 4 && $MODE1 <= 5) + ($MODE2 >= 4 && $MODE2 <= 5) + ($MODE3 >= 4 && $MODE3 <= 5) >= 2
// SKIP: ($MODE1 >= 4 && $MODE1 <= 5 || $MODE2 >= 4 && $MODE2 <= 5 || $MODE3 >= 4 && $MODE3 <= 5) && $MODE3 != 6
// SKIP: $MODE2 == 5
// LIGHTMAP 1: the world's baked lighting at s1 (engine/lightmap.h), 0: per pixel from the lights.
// DYNAMIC: "LIGHTMAP" "0..1"
#version 450
P9_SPEC_CONSTANT(1) const int kMaxPlanes = 64;
P9_SPEC_CONSTANT(2) const int kMaxTriangles = 192;
#define P9_MAX_PLANES kMaxPlanes
#define P9_MAX_TRIANGLES kMaxTriangles
#define P9_PARALLAX_GEOMETRY 1
#define P9_LIGHTS 4  // ps_3_0: four lights (ps_2_b: two, common/lighting.inc)
#define BLEND 4
#define P9_BLEND_UNUSED 6
#define P9_BLEND_MODE0 MODE0
#define P9_BLEND_MODE1 MODE1
#define P9_BLEND_MODE2 MODE2
#define P9_BLEND_MODE3 MODE3
#include "common/ps_constants_blend.inc"
#include "common/lighting.inc"
#include "common/parallax_correct.inc"
#include "common/envmap_blend_ps.inc"
