// Pixel constants of the blended shaders (stdshaders_blend_ps20b / _ps30): c0..c19 as the
// single-sample shaders (common/ps_constants.inc), c4 the blending order, then BLEND slots of six registers from c20
// (stdshaders/envmapblend.h has the layout; docs/stdshaders.md, "Blended draws"). ps_2_b's two
// slots end at c31, the last of its 32 registers.
layout(std140, binding = 1) uniform PSConstants {
  vec4 g_EnvmapTint;             // c0: $envmaptint, w unused
  vec4 g_EyePos;                 // c1: camera position
  vec4 g_LightingControl;        // c2: x = 1 fullbright (no light entities), else 0
  vec4 g_OutputMode;             // c3: x = MaterialViewState::output_mode
  vec4 g_BlendOrder;             // c4: each slot's place in the blending order (0 = first)
  layout(offset = 80) vec4 g_AmbientCube[6];  // c5..c10
  vec4 g_Lights[8];              // c11..c18: lights 0 and 1 (common/lighting.inc)
  layout(offset = 320) vec4 g_Blend[6 * BLEND];  // c20 + 6k .. c25 + 6k: slot k
#if BLEND > 2
  vec4 g_BlendPlaces[4];         // c44..c47 (ps_3_0): row i is 1 on the slot whose place is i (c4 as one-hot rows)
#endif
#if P9_LIGHTS > 2
  layout(offset = 768) vec4 g_Lights30[16];  // c48..c63: ps_3_0's four lights (common/lighting.inc)
#endif
};
