// VertexLitGeneric, ps_3_0: models. The cubemap and its parallax data are per instance
// (CBICMD_BIND_ENV_CUBEMAP_TEXTURE and stdshaders' SET_ENV_CUBEMAP_PARALLAX), so MODE is a dynamic
// combo the per-instance command selects.
// STATIC: "ENVMAP" "0..1"
// $bumpmap bends the reflection through the model's tangent frame (the SDK's
// vertexlit_and_unlit_generic_bump shader); the helper has already dropped the texture and
// base-alpha masks of a bumped material.
// STATIC: "BUMPMAP" "0..1"
// SKIP: $BUMPMAP && !$ENVMAP
// SKIP: $ENVMAPMASK && $BUMPMAP
// SKIP: $BASEALPHAENVMAPMASK && $BUMPMAP
// DYNAMIC: "MODE" "0..5"
// SKIP: $ENVMAP == 0 && $MODE != 0
// The envmap masks (Source SDK 2013 lightmappedgeneric_ps2_3_x.h / vertexlit_and_unlit_generic_ps2x.fxc,
// their SKIPs): at most one, and none without a cubemap.
// STATIC: "ENVMAPMASK" "0..1"
// STATIC: "BASEALPHAENVMAPMASK" "0..1"
// STATIC: "NORMALMAPALPHAENVMAPMASK" "0..1"
// SKIP: $NORMALMAPALPHAENVMAPMASK && $BASEALPHAENVMAPMASK
// SKIP: $NORMALMAPALPHAENVMAPMASK && $ENVMAPMASK
// SKIP: $BASEALPHAENVMAPMASK && $ENVMAPMASK
// SKIP: $ENVMAP == 0 && ($ENVMAPMASK || $BASEALPHAENVMAPMASK || $NORMALMAPALPHAENVMAPMASK)
#version 450
// Loop bounds, specialised at run time to the scene's widest geometry row; the defaults are the
// largest values allowed (validated at build time: 255 planes is one ps_3_0 loop, 768 triangles
// stay under ps_3_0's 65,535 executed instructions).
P9_SPEC_CONSTANT(1) const int kMaxPlanes = 255;
P9_SPEC_CONSTANT(2) const int kMaxTriangles = 768;
#define P9_MAX_PLANES kMaxPlanes
#define P9_MAX_TRIANGLES kMaxTriangles
#define P9_PARALLAX_GEOMETRY 1
#define P9_LIGHTS 4  // ps_3_0: four lights (ps_2_b: two, common/lighting.inc)
#define P9_VERTEX_LIGHT 1  // a static prop's baked light
#include "common/ps_constants.inc"
#include "common/lighting.inc"
#include "common/parallax_correct.inc"
#include "common/envmap_ps.inc"
