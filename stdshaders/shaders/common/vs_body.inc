// The standard vertex shader body: world position, world normal and texture coordinates for the
// pixel shaders. Registers as Source's common_vs_fxc.h: c4..c7 cModelViewProj, c58..c60 cModel
// (the material system writes them before every draw, materialsystem/imaterialsystem.h).
// With BLEND defined (the blended shaders), also each slot's influence unit position from the
// world -> influence rows at c16 + 3k (stdshaders/envmapblend.h).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 4) in vec2 in_texcoord0;
#ifdef P9_TANGENT_FRAME
// LightmappedGeneric: the brush face's tangent frame (WorldVertex::tangent: s axis, bitangent sign).
layout(location = 2) in vec4 in_tangent;
layout(location = 5) out vec4 v_tangent;
#endif
#ifdef P9_VERTEX_LIGHT
// VertexLitGeneric: a static prop's baked light (VRAD's .vhv colours, linear; Source: the colour
// mesh stream that VertexLitGeneric's STATIC_LIGHT_VERTEX reads). Meshes without a colour read GL's
// default attribute (0, 0, 0, 1), so they add no light and need no combo. The blended shaders have
// no output left for it (vs_3_0's eleven with four slots): blended, such a prop takes the light cache.
layout(location = 3) in vec4 in_color;
layout(location = 7) out vec3 v_vertexLight;
#endif
#ifdef P9_VERTEX_BLEND
// WorldVertexTransition: the displacement blend in the vertex colour's alpha (Source's
// vertexBlendX_fogFactorW.r = vColor.a, lightmappedgeneric_vs20.fxc), passed on in the normal's w:
// LightmappedGeneric's outputs already fill vs_2_0's ten.
layout(location = 3) in vec4 in_color;
#endif
#ifdef LIGHTMAP
// LightmappedGeneric's and the blended vertex shaders: the lightmap coordinate (texcoord 1), after
// the influences in the blended ones. Meshes without one read GL's default attribute (0, 0), which
// only the LIGHTMAP 0 pixel combos get.
layout(location = 5) in vec2 in_texcoord1;
#ifndef BLEND
layout(location = 3) out vec2 v_lightmapCoord;
#endif
#endif
layout(std140, binding = 0) uniform VSConstants {
  layout(offset = 64) vec4 cModelViewProj[4];
#ifdef BLEND
  layout(offset = 256) vec4 cInfluence[3 * BLEND];
#endif
#ifdef P9_ENVMAPMASK_TRANSFORM
  layout(offset = 832) vec4 cEnvmapMaskTransform[2];  // c52-c53: $envmapmasktransform rows u', v' (VERTEX_SHADER_SHADER_SPECIFIC_CONST_4)
#endif
  layout(offset = 928) vec4 cModel[3];
};
#ifdef P9_ENVMAPMASK_TRANSFORM
layout(location = 4) out vec2 v_envmapMaskCoord;
#endif
layout(location = 0) out vec3 v_worldPos;
#ifdef P9_VERTEX_BLEND
layout(location = 1) out vec4 v_worldNormalBlend;  // xyz the normal, w the blend
#define v_worldNormal v_worldNormalBlend.xyz
#else
layout(location = 1) out vec3 v_worldNormal;
#endif
#if defined(BLEND) && defined(LIGHTMAP)
layout(location = 2) out vec4 v_texcoord;  // the base uv, then the lightmap's (vs_3_0 has no output left for it)
#else
layout(location = 2) out vec2 v_texcoord;
#endif
#ifdef BLEND
layout(location = 3) out vec3 v_influence0;
layout(location = 4) out vec3 v_influence1;
#if BLEND > 2
layout(location = 5) out vec3 v_influence2;
#endif
#if BLEND > 3
layout(location = 6) out vec3 v_influence3;
#endif
// Slot k's unit position: its three rows applied to the world position.
#define P9_INFLUENCE(K, P) vec3(dot(cInfluence[3 * K], P), dot(cInfluence[3 * K + 1], P), dot(cInfluence[3 * K + 2], P))
#endif

void main() {
  vec4 p = vec4(in_position, 1.0);
  gl_Position = vec4(dot(cModelViewProj[0], p), dot(cModelViewProj[1], p), dot(cModelViewProj[2], p), dot(cModelViewProj[3], p));
  v_worldPos = vec3(dot(cModel[0], p), dot(cModel[1], p), dot(cModel[2], p));
#ifdef P9_VERTEX_LIGHT
  v_vertexLight = in_color.rgb;
#endif
#ifdef P9_VERTEX_BLEND
  v_worldNormalBlend.w = in_color.a;
#endif
  // Normals by the model matrix's 3x3: props are rotated and uniformly scaled, never sheared.
  v_worldNormal = vec3(dot(cModel[0].xyz, in_normal), dot(cModel[1].xyz, in_normal), dot(cModel[2].xyz, in_normal));
#if defined(BLEND) && defined(LIGHTMAP)
  v_texcoord = vec4(in_texcoord0, in_texcoord1);
#else
  v_texcoord = in_texcoord0;
#ifdef LIGHTMAP
  v_lightmapCoord = in_texcoord1;
#endif
#endif
#ifdef P9_TANGENT_FRAME
  v_tangent = vec4(dot(cModel[0].xyz, in_tangent.xyz), dot(cModel[1].xyz, in_tangent.xyz), dot(cModel[2].xyz, in_tangent.xyz), in_tangent.w);
#endif
#ifdef P9_ENVMAPMASK_TRANSFORM
  vec4 uv = vec4(in_texcoord0, 0.0, 1.0);  // Source's texture transforms act on (u, v, 0, 1)
  v_envmapMaskCoord = vec2(dot(cEnvmapMaskTransform[0], uv), dot(cEnvmapMaskTransform[1], uv));
#endif
#ifdef BLEND
  vec4 w = vec4(v_worldPos, 1.0);
  v_influence0 = P9_INFLUENCE(0, w);
  v_influence1 = P9_INFLUENCE(1, w);
#if BLEND > 2
  v_influence2 = P9_INFLUENCE(2, w);
#endif
#if BLEND > 3
  v_influence3 = P9_INFLUENCE(3, w);
#endif
#endif
}
