// The standard vertex shader for ps_2_b pixel shaders (D3D9 pairs ps_2_x with vs_2_0).
#version 450
#include "common/vs_body.inc"
