// WorldVertexTransition, ps_3_0: blended displacements (Source SDK 2013 worldvertextransition.cpp,
// drawn by lightmappedgeneric_dx9_helper with $basetexture2). LightmappedGeneric's combos, then its own.
// As LightmappedGeneric's ps_3_0: MODE = the parallax correction (0 none, 1 sphere, 2 aabb,
// 3 obb, 4 convex, 5 concave), chosen at snapshot from the cubemap; the convex/concave loop bounds
// are specialisation constants set to the scene's widest geometry row.
// STATIC: "ENVMAP" "0..1"
// STATIC: "MODE" "0..5"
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
// $bumpmap bends the reflection (and the fresnel) through the face's tangent frame; the SDK's
// SKIPs keep the texture and base-alpha masks off a bumped material.
// STATIC: "BUMPMAP" "0..1"
// SKIP: $BUMPMAP && !$ENVMAP
// SKIP: $ENVMAPMASK && $BUMPMAP
// SKIP: $BASEALPHAENVMAPMASK && $BUMPMAP
// $bumpmap2 (the SDK's BUMPMAP2 and its SKIPs: only with $bumpmap, never with $envmapmask).
// STATIC: "BUMPMAP2" "0..1"
// SKIP: $BUMPMAP2 && !$BUMPMAP
// $blendmodulatetexture reshapes the blend (the SDK's FANCY_BLENDING).
// STATIC: "BLENDMODULATETEXTURE" "0..1"
// LIGHTMAP 1: the world's baked lighting at s1 (engine/lightmap.h), 0: per pixel from the lights.
// DYNAMIC: "LIGHTMAP" "0..1"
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
#define P9_ENVMAPMASK_TRANSFORM 1  // the mask's uv from the vertex shader ($envmapmasktransform)
#define P9_FRESNEL 1  // $fresnelreflection
#include "common/ps_constants.inc"
#include "common/lighting.inc"
#include "common/parallax_correct.inc"
#include "common/worldvertextransition_ps.inc"
