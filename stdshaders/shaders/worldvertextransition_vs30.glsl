// WorldVertexTransition's vertex shader for its ps_3_0 pixel shaders: LightmappedGeneric's
// (lightmap coordinate, tangent frame, mask transform) plus the vertex blend.
#version 450
#define LIGHTMAP
#define P9_TANGENT_FRAME  // $bumpmap's frame (location 2 in, 5 out)
#define P9_ENVMAPMASK_TRANSFORM  // the $envmapmask uv: c52-c53 applied to texcoord 0
#define P9_VERTEX_BLEND  // the displacement blend: the vertex colour's alpha (location 3 in, 6 out)
#include "common/vs_body.inc"
