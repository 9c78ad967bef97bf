// LightmappedGeneric's vertex shader for its ps_3_0 pixel shaders: the standard body plus the
// lightmap coordinate (Source: lightmappedgeneric_vs20 passes the lightmap texcoord).
#version 450
#define LIGHTMAP
#define P9_TANGENT_FRAME  // $bumpmap's frame (location 2 in, 5 out)
#define P9_ENVMAPMASK_TRANSFORM  // the $envmapmask uv: c52-c53 applied to texcoord 0
#include "common/vs_body.inc"
