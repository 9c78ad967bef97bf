// The standard vertex shader for ps_3_0 pixel shaders (D3D9 requires vs_3_0 with them).
#version 450
#define P9_TANGENT_FRAME  // VertexLitGeneric's $bumpmap frame (location 2 in, 5 out)
#define P9_VERTEX_LIGHT  // a static prop's baked light (location 3 in, 7 out)
#include "common/vs_body.inc"
