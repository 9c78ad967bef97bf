// Lighting the scenes need, and nothing more: ambient from the ambient cube by the normal, plus
// diffuse from the instance's strongest lights (light / light_spot / light_environment entities;
// no shadows), or fullbright. ps_2_b's 32 registers hold two lights (c11..c18), ps_3_0 four
// (c48..c63), as Source's ps_2_0 shaders took fewer lights than ps_3_0's.
// Source's ambient cube: each axis' face colour weighted by the squared normal component (selects,
// not indexing: ps_2_b registers cannot be indexed).
#ifndef P9_LIGHTS
#define P9_LIGHTS 2
#endif
#if P9_LIGHTS > 2
#extension GL_EXT_control_flow_attributes : enable
#endif
vec3 p9AmbientLight(vec3 n) {
  vec3 n2 = n * n;
  vec3 x = n.x >= 0.0 ? g_AmbientCube[0].rgb : g_AmbientCube[1].rgb;
  vec3 y = n.y >= 0.0 ? g_AmbientCube[2].rgb : g_AmbientCube[3].rgb;
  vec3 z = n.z >= 0.0 ? g_AmbientCube[4].rgb : g_AmbientCube[5].rgb;
  return n2.x * x + n2.y * y + n2.z * z;
}

// One light, VRAD's direct formula (shaderapi/instancecontext.h; engine/lightmap.h's
// LightContribution is the double-precision twin), from the registers
// CBICMD_SETPIXELSHADERLOCALLIGHTING writes: a (position, 1 / (inner cos - outer cos)), b (colour,
// fringe exponent), c (axis, outer cos), d (constant, linear, quadratic, 1 for a spot). Point lights
// and the sun come with an outer cos of -2, so the fringe is 1, and the sun as a point 10^8 units
// back along its direction with no falloff. Selects and arithmetic only: ps_2_b has no branches.
vec3 p9LightContribution(vec4 a, vec4 b, vec4 c, vec4 d, vec3 worldPos, vec3 n) {
  vec3 l = a.xyz - worldPos;
  float len2 = max(dot(l, l), 1.0e-8);
  float rcpLen = inversesqrt(len2);
  float dist = max(len2 * rcpLen, 1.0);  // VRAD: distances under 1 count as 1
  l *= rcpLen;
  float cosAxis = -dot(l, c.xyz);
  float fringe = pow(clamp((cosAxis - c.w) * a.w, 0.0, 1.0), max(b.w, 1.0e-4));
  float spot = (1.0 + d.w * (cosAxis - 1.0)) * fringe;  // a spot's falloff also takes the axis cosine
  float falloff = spot / max(d.x + dist * (d.y + dist * d.z), 1.0e-30);
  return b.rgb * (max(dot(n, l), 0.0) * falloff);
}

#ifdef P9_VERTEX_LIGHT
// Models: a static prop's baked light per vertex (common/vs_body.inc), zero for other meshes; the
// engine gives such props no lights and a black ambient cube, as VRAD baked them in.
layout(location = 7) in vec3 v_vertexLight;
#endif

vec3 p9DiffuseLight(vec3 worldPos, vec3 n) {
  if (g_LightingControl.x > 0.5) return vec3(1.0);
  vec3 light = p9AmbientLight(n);
#ifdef P9_VERTEX_LIGHT
  light += v_vertexLight;
#endif
#if P9_LIGHTS > 2
  // ps_3_0: a loop over indexed registers (aL), not unrolled, to stay within 512 slots.
  [[dont_unroll]] for (int i = 0; i < 16; i += 4)
    light += p9LightContribution(g_Lights30[i], g_Lights30[i + 1], g_Lights30[i + 2], g_Lights30[i + 3], worldPos, n);
#else
  light += p9LightContribution(g_Lights[0], g_Lights[1], g_Lights[2], g_Lights[3], worldPos, n);
  light += p9LightContribution(g_Lights[4], g_Lights[5], g_Lights[6], g_Lights[7], worldPos, n);
#endif
  return light;
}
