// The pixel shader of LightmappedGeneric and VertexLitGeneric: base texture x lighting (per pixel,
// or LightmappedGeneric's LIGHTMAP combo: the baked page), plus the
// cubemap reflection corrected by MODE (common/parallax_correct.inc), masked (ENVMAPMASK,
// BASEALPHAENVMAPMASK, NORMALMAPALPHAENVMAPMASK), times $envmaptint, with $envmapcontrast,
// $envmapsaturation and (LightmappedGeneric, P9_FRESNEL) $fresnelreflection, in the order of
// Source SDK 2013's lightmappedgeneric_ps2_3_x.h and vertexlit_and_unlit_generic_ps2x.fxc.
layout(binding = 0) uniform sampler2D BaseTexture;
#if ENVMAPMASK
layout(binding = 9) uniform sampler2D EnvmapMaskSampler;  // Source: s5 (LightmappedGeneric), s4 (VertexLitGeneric)
#endif
#if NORMALMAPALPHAENVMAPMASK || BUMPMAP
layout(binding = 4) uniform sampler2D BumpmapSampler;
#endif
#if BUMPMAP
layout(location = 5) in vec4 v_tangent;  // world s axis, bitangent sign (vs_body.inc, P9_TANGENT_FRAME)
#endif
#if ENVMAP
layout(binding = 2) uniform samplerCube EnvmapSampler;
#endif
#if MODE >= 4
layout(binding = 5) uniform sampler2D GeometrySampler;
#endif
layout(location = 0) in vec3 v_worldPos;
#ifdef P9_VERTEX_BLEND
layout(location = 1) in vec4 v_worldNormalBlend;  // WorldVertexTransition: w = the vertex blend (common/vs_body.inc)
#define v_worldNormal v_worldNormalBlend.xyz
#else
layout(location = 1) in vec3 v_worldNormal;
#endif
layout(location = 2) in vec2 v_texcoord;
#ifdef LIGHTMAP
#if LIGHTMAP
// Source: LightmappedGeneric's lightmap at SHADER_SAMPLER1 (bilinear, clamped, no mips).
layout(binding = 1) uniform sampler2D LightmapSampler;
layout(location = 3) in vec2 v_lightmapCoord;
#define P9_BAKED_LIGHTING 1
#endif
#endif
#ifdef P9_ENVMAPMASK_TRANSFORM
layout(location = 4) in vec2 v_envmapMaskCoord;  // LightmappedGeneric: $envmapmasktransform applied
#define P9_ENVMAPMASK_COORD v_envmapMaskCoord
#else
#define P9_ENVMAPMASK_COORD v_texcoord  // VertexLitGeneric reads the mask at the base uv
#endif
layout(location = 0) out vec4 out_color;
// The texture reads a shader built on this one may replace (WorldVertexTransition's blended pair,
// worldvertextransition_ps.inc): the base colour and the normal map texel, both at the base uv.
#ifndef P9_SAMPLE_BASE
#define P9_SAMPLE_BASE(uv) texture(BaseTexture, uv)
#endif
#ifndef P9_SAMPLE_BUMP
#define P9_SAMPLE_BUMP(uv) texture(BumpmapSampler, uv)
#endif

#if ENVMAP
#include "common/envmap_lookup.inc"
#endif

void main() {
  vec3 n = normalize(v_worldNormal);
  vec4 base = P9_SAMPLE_BASE(v_texcoord);
  vec3 lightingNormal = n;  // the diffuse keeps the face's normal: no bump-basis lightmaps yet
#if BUMPMAP
  // The normal map in the surface's frame (Source: tangentSpaceTranspose; a brush face's is
  // mathlib/bumpvects.cpp's basis, a model's its vertices' tangents), read at the base uv as
  // LightmappedGeneric's GetBaseTextureAndNormal does.
  vec3 bump = P9_SAMPLE_BUMP(v_texcoord).xyz * 2.0 - 1.0;
  vec3 tangent = normalize(v_tangent.xyz);
  n = normalize(tangent * bump.x + cross(n, tangent) * v_tangent.w * bump.y + n * bump.z);
#endif
#ifdef P9_BAKED_LIGHTING
  vec3 colour = base.rgb * texture(LightmapSampler, v_lightmapCoord).rgb;
#else
  vec3 colour = base.rgb * p9DiffuseLight(v_worldPos, lightingNormal);
#endif
  vec3 reflection = vec3(0.0);  // the cubemap lookup x edge fade, before $envmaptint
  float reflective = 0.0;
#if ENVMAP
  vec3 reflectWorld = reflect(v_worldPos - g_EyePos.xyz, n);
  vec4 lookup = p9EnvmapLookup(v_worldPos, reflectWorld);
  reflection = texture(EnvmapSampler, lookup.xyz).rgb * lookup.w;
  reflective = 1.0;
#endif
  vec3 specularFactor = vec3(1.0);
  float alpha = base.a;
#if NORMALMAPALPHAENVMAPMASK
  // LightmappedGeneric samples the normal map at the base uv (GetBaseTextureAndNormal).
  specularFactor *= P9_SAMPLE_BUMP(v_texcoord).a;
#endif
#if ENVMAPMASK
  specularFactor *= texture(EnvmapMaskSampler, P9_ENVMAPMASK_COORD).rgb;
#endif
#if BASEALPHAENVMAPMASK
  specularFactor *= 1.0 - base.a;  // both SDK shaders invert the base alpha ("Reversing alpha blows!")
  alpha = 1.0;                     // and no longer draw it as opacity
#endif
  vec3 specular = reflection * specularFactor * g_EnvmapTint.rgb;
#if !defined(FASTPATH) || !FASTPATH
  specular = mix(specular, specular * specular, g_EnvmapContrast.xyz);
  specular = mix(vec3(dot(specular, vec3(0.299, 0.587, 0.114))), specular, g_EnvmapSaturation.xyz);
#endif
#if defined(P9_FRESNEL) && !FASTPATH
  // (1 - N.V)^5 x (1 - F) + F, c4 = (0, 0, 1 - F, F) (lightmappedgeneric_ps2_3_x.h).
  float fresnel = pow(1.0 - dot(n, normalize(g_EyePos.xyz - v_worldPos)), 5.0);
  specular *= fresnel * g_FresnelReflection.z + g_FresnelReflection.w;
#endif
  // The analysis outputs (uniform selects: ps_2_b has no dynamic branches).
  float mode = g_OutputMode.x;
  vec4 result = vec4(colour + specular, alpha);
  result = mode > 0.5 ? vec4(reflection, reflective) : result;
  result = mode > 1.5 ? vec4(v_worldPos, reflective) : result;
  result = mode > 2.5 ? vec4(n, reflective) : result;
  result = mode > 3.5 ? vec4(g_EnvmapOrigin.xyz, reflective) : result;
  out_color = result;
}
