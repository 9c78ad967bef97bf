// The standard vertex shader for ps_3_0 pixel shaders (D3D9 requires vs_3_0 with them).
#version 450
#include "common/vs_body.inc"
