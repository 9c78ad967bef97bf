// Blended cubemaps, ps_2_b (--blend 2; docs/blending.md): one or two samples per pixel, each in
// none, sphere, aabb or obb. The slots are sorted by mode and each slot's mode is a dynamic combo
// (4 = unused) that SET_ENV_CUBEMAP_BLEND selects per draw: ps_2_b has no flow control, so every
// combo is straight-line code for exactly its modes.
// DYNAMIC: "MODE0" "0..3"
// DYNAMIC: "MODE1" "0..4"
// SKIP: $MODE1 < $MODE0
// LIGHTMAP 1: the world's baked lighting at s1 (engine/lightmap.h), 0: per pixel from the lights.
// DYNAMIC: "LIGHTMAP" "0..1"
#version 450
#define BLEND 2
#define P9_BLEND_UNUSED 4
#define P9_BLEND_MODE0 MODE0
#define P9_BLEND_MODE1 MODE1
#include "common/ps_constants_blend.inc"
#include "common/lighting.inc"
#include "common/parallax_correct.inc"
#include "common/envmap_blend_ps.inc"
