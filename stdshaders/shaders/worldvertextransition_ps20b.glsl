// WorldVertexTransition, ps_2_b: blended displacements (Source SDK 2013 worldvertextransition.cpp,
// drawn by lightmappedgeneric_dx9_helper with $basetexture2). LightmappedGeneric's combos, then its own.
// As LightmappedGeneric: no correction, sphere, aabb or obb here; convex and concave need ps_3_0.
// STATIC: "ENVMAP" "0..1"
// STATIC: "MODE" "0..3"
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
#define P9_ENVMAPMASK_TRANSFORM 1  // the mask's uv from the vertex shader ($envmapmasktransform)
#define P9_FRESNEL 1  // $fresnelreflection
#include "common/ps_constants.inc"
#include "common/lighting.inc"
#include "common/parallax_correct.inc"
#include "common/worldvertextransition_ps.inc"
