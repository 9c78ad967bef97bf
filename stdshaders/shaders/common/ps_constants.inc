// Pixel constants of LightmappedGeneric and VertexLitGeneric (registers c0..c30; fits ps_2_b's 32).
// c21..c25 are Mapbase's parallax-corrected cubemap registers; docs/stdshaders.md has the table.
layout(std140, binding = 1) uniform PSConstants {
  vec4 g_EnvmapTint;             // c0: $envmaptint, w unused
  vec4 g_EyePos;                 // c1: camera position
  vec4 g_LightingControl;        // c2: x = 1 fullbright (no light entities), else 0
  vec4 g_OutputMode;             // c3: x = MaterialViewState::output_mode (0 colour, 1 reflection, 2 position, 3 normal, 4 sample origin)
  vec4 g_FresnelReflection;      // c4: LightmappedGeneric (0, 0, 1 - $fresnelreflection, $fresnelreflection)
  vec4 g_AmbientCube[6];         // c5..c10: CBICMD_SETPIXELSHADERAMBIENTLIGHTCUBE
  vec4 g_Lights[8];              // c11..c18: CBICMD_SETPIXELSHADERLOCALLIGHTING, lights 0 and 1 (common/lighting.inc)
  vec4 g_EnvmapContrast;         // c19: $envmapcontrast (LightmappedGeneric: after its fast-path rule)
  vec4 g_EnvmapSaturation;       // c20: $envmapsaturation
  vec4 g_EnvmapOrigin;           // c21: (sample origin, 1 when correction is on)
  vec4 g_EnvmapParallaxObb[4];   // c22..c25: world -> unit box rows, then (0 0 0 1)
  vec4 g_EnvmapParallaxExtra;    // c26: (sphere radius, geometry row, geometry width, geometry rows)
  vec4 g_EnvmapAabbMin;          // c27
  vec4 g_EnvmapAabbMax;          // c28
  vec4 g_EnvmapObbOrigin;        // c29: obb: u(sample origin), the rows applied to the origin (per draw, in double)
  vec4 g_EnvmapObbInvRowLength2; // c30: obb: 1 / |row i|^2 (per draw)
#if P9_LIGHTS > 2
  layout(offset = 768) vec4 g_Lights30[16];  // c48..c63: ps_3_0's four lights (common/lighting.inc)
#endif
};
