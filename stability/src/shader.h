// The pixel shader every stability case runs: one input per pixel (position.xyz + geometry row in
// w, reflection, sample origin, each an RGBA32F texture read at the pixel's texel), the mode's
// function selected by MODE, (direction, fade) written to an RGBA32F target.
#pragma once

namespace p9::stability {

// MODE: 0 none, 1 sphere, 2 aabb, 3 obb, 4 convex, 5 concave (the shipped functions), and the
// contrast variants, which are NOT shipped and exist only here:
//   6 convex with ABSOLUTE plane distances (dot(n, p) = d in world space; clamp and intersect in
//     world space, the sample origin subtracted at the end),
//   7 convex with the dissertation's texel-EDGE addressing (u = i / width, v = row / rows),
//   8 the dissertation's convex prototype, line for line (mathlib's CorrectConvexPrototype).
// The vertex shader is shaderapi's kFullscreenQuadVs.
inline constexpr const char* kStabilityPs = R"(#version 450
#define P9_PARALLAX_GEOMETRY
#include "common/parallax_correct.inc"
layout(binding = 0) uniform sampler2D Positions;
layout(binding = 1) uniform sampler2D Reflections;
layout(binding = 2) uniform sampler2D Origins;
layout(binding = 3) uniform sampler2D Geometry;
layout(binding = 4) uniform sampler2D ObbOrigins;  // u(origin) per input, as the CPU computes it per draw (c29)
layout(std140, binding = 1) uniform PSConstants {
  layout(offset = 0) vec4 g_Obb1;
  layout(offset = 16) vec4 g_Obb2;
  layout(offset = 32) vec4 g_Obb3;
  layout(offset = 48) vec4 g_BoxMin;
  layout(offset = 64) vec4 g_BoxMax;
  layout(offset = 80) vec4 g_Params;  // radius, fade distance, concave hull row (-1: none), 0
  layout(offset = 96) vec4 g_Sizes;   // geometry width, rows, input width, height
  layout(offset = 112) vec4 g_ObbInvRowLength2;  // 1 / |row i|^2 (c30)
};
layout(location = 0) out vec4 o;

// ---- contrast variants (not shipped) ----
vec4 p9StabilityTexelEdge(sampler2D geometry, vec2 size, int row, int index) {
  return textureLod(geometry, vec2(float(index) / size.x, float(row) / size.y), 0.0);
}
vec4 p9StabilityConvexAbsolute(vec3 worldPos, vec3 reflectWorld, vec3 origin, sampler2D geometry, vec2 size, int row,
                               float fadeDistance) {
  vec3 r = p9ParallaxDirection(reflectWorld);
  int count = p9GeometryHeader(geometry, size, row).x;
  vec3 pc = worldPos;
  for (int i = 0; i < P9_MAX_PLANES; i++) {
    if (i >= count) break;
    vec4 plane = p9GeometryPlane(geometry, size, row, i);
    pc -= plane.xyz * max(dot(plane.xyz, pc) - plane.w, 0.0);
  }
  float t = P9_PARALLAX_FAR;
  for (int i = 0; i < P9_MAX_PLANES; i++) {
    if (i >= count) break;
    vec4 plane = p9GeometryPlane(geometry, size, row, i);
    float along = dot(plane.xyz, r);
    float s = max(plane.w - dot(plane.xyz, pc), 0.0) / max(along, P9_PARALLAX_EPSILON);
    t = along > P9_PARALLAX_EPSILON ? min(t, s) : t;
  }
  return vec4(pc + r * t - origin, p9ParallaxFade(length(worldPos - pc), fadeDistance));
}
vec4 p9StabilityConvexEdge(vec3 worldPos, vec3 reflectWorld, vec3 origin, sampler2D geometry, vec2 size, int row,
                           float fadeDistance) {
  vec3 r = p9ParallaxDirection(reflectWorld);
  vec3 q = worldPos - origin;
  int count = int(p9StabilityTexelEdge(geometry, size, row, P9_GEOMETRY_HEADER_TEXEL).x);
  vec3 qc = q;
  for (int i = 0; i < P9_MAX_PLANES; i++) {
    if (i >= count) break;
    vec4 plane = p9StabilityTexelEdge(geometry, size, row, P9_GEOMETRY_PLANE_TEXEL(i));
    qc -= plane.xyz * max(dot(plane.xyz, qc) - plane.w, 0.0);
  }
  float t = P9_PARALLAX_FAR;
  for (int i = 0; i < P9_MAX_PLANES; i++) {
    if (i >= count) break;
    vec4 plane = p9StabilityTexelEdge(geometry, size, row, P9_GEOMETRY_PLANE_TEXEL(i));
    float along = dot(plane.xyz, r);
    float s = max(plane.w - dot(plane.xyz, qc), 0.0) / max(along, P9_PARALLAX_EPSILON);
    t = along > P9_PARALLAX_EPSILON ? min(t, s) : t;
  }
  return vec4(qc + r * t, p9ParallaxFade(length(q - qc), fadeDistance));
}
vec4 p9StabilityConvexPrototype(vec3 worldPos, vec3 reflectWorld, vec3 origin, sampler2D geometry, vec2 size, int row) {
  vec3 position = worldPos - origin;  // planes are relative to the origin
  int count = p9GeometryHeader(geometry, size, row).x;
  float closestDist = 9999999999.0;
  vec3 closest = vec3(0.0);
  for (int i = 0; i < P9_MAX_PLANES; i++) {
    if (i >= count) break;
    vec4 plane = p9GeometryPlane(geometry, size, row, i);
    float rDotN = dot(reflectWorld, plane.xyz);
    if (rDotN < 0.0000001) continue;
    float s = dot(plane.xyz, plane.xyz * plane.w - position) / rDotN;
    vec3 intersect = position + s * reflectWorld;
    float dist = length(intersect - position);
    if (dist < closestDist) {
      closest = intersect;
      closestDist = dist;
    }
  }
  return vec4(closest, 1.0);
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 pw = texelFetch(Positions, texel, 0);
  vec3 p = pw.xyz;
  int row = int(pw.w);
  vec3 r = texelFetch(Reflections, texel, 0).xyz;
  vec3 origin = texelFetch(Origins, texel, 0).xyz;
#if MODE == 0
  o = p9ParallaxNone(r);
#elif MODE == 1
  o = p9ParallaxSphere(p, r, origin, g_Params.x, g_Params.y);
#elif MODE == 2
  o = p9ParallaxAabb(p, r, origin, g_BoxMin.xyz, g_BoxMax.xyz, g_Params.y);
#elif MODE == 3
  // The shipped path: the standard shaders' per-draw terms from the CPU (MakeObbShaderTerms).
  o = p9ParallaxObbPrepared(p, r, origin, g_Obb1.xyz, g_Obb2.xyz, g_Obb3.xyz, texelFetch(ObbOrigins, texel, 0).xyz,
                            g_ObbInvRowLength2.xyz, g_Params.y);
#elif MODE == 4
  o = p9ParallaxConvex(p, r, origin, Geometry, g_Sizes.xy, row, g_Params.y);
#elif MODE == 5
  o = p9ParallaxConcave(p, r, origin, Geometry, g_Sizes.xy, row, int(g_Params.z), g_Params.y);
#elif MODE == 6
  o = p9StabilityConvexAbsolute(p, r, origin, Geometry, g_Sizes.xy, row, g_Params.y);
#elif MODE == 7
  o = p9StabilityConvexEdge(p, r, origin, Geometry, g_Sizes.xy, row, g_Params.y);
#else
  o = p9StabilityConvexPrototype(p, r, origin, Geometry, g_Sizes.xy, row);
#endif
}
)";

}  // namespace p9::stability
