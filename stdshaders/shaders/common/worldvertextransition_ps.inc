// WorldVertexTransition's pixel shader: LightmappedGeneric's (common/envmap_ps.inc: lightmap or
// lights, the MODE-corrected reflection, masks, contrast, saturation, fresnel) with its base
// colour and normal map each the blend of two, by the displacement's vertex alpha, as Source SDK
// 2013's lightmappedgeneric_ps2_3_x.h does for WorldVertexTransition (BASETEXTURE2, BUMPMAP2,
// FANCY_BLENDING). Needs the combos BUMPMAP2 and BLENDMODULATETEXTURE defined.
layout(binding = 7) uniform sampler2D BaseTexture2Sampler;  // $basetexture2 (Source: s7)
#if BUMPMAP2
layout(binding = 10) uniform sampler2D Bumpmap2Sampler;  // $bumpmap2 (Source: s5, the geometry texture's here)
#endif
#if BLENDMODULATETEXTURE
layout(binding = 3) uniform sampler2D BlendModulationSampler;  // $blendmodulatetexture (Source: s3)
#endif
#define P9_VERTEX_BLEND 1  // the vertex colour's alpha arrives in the normal's w (common/vs_body.inc)

vec4 p9WvtBase(vec2 uv);
#define P9_SAMPLE_BASE(uv) p9WvtBase(uv)
#if BUMPMAP2
vec4 p9WvtBump(vec2 uv);
#define P9_SAMPLE_BUMP(uv) p9WvtBump(uv)
#endif
#include "common/envmap_ps.inc"

// The blend factor: the vertex alpha, reshaped by $blendmodulatetexture (the SDK's FANCY_BLENDING,
// read at the base uv): smoothstep(max(0, g - r), min(1, g + r), alpha). Written out rather than
// GLSL's smoothstep, which is undefined for equal edges: HLSL's divides by their zero difference,
// a step at the edge (alpha above it 1, at or below it 0), and so does this.
float p9WvtBlend(vec2 uv) {
  float blend = v_worldNormalBlend.w;
#if BLENDMODULATETEXTURE
  vec4 modulate = texture(BlendModulationSampler, uv);
  float minb = max(0.0, modulate.g - modulate.r);
  float maxb = min(1.0, modulate.g + modulate.r);
  float t = clamp((blend - minb) / max(maxb - minb, 1.0e-20), 0.0, 1.0);
  blend = t * t * (3.0 - 2.0 * t);
#endif
  return blend;
}

// baseColor.rgb = lerp(baseColor, baseColor2, f); blendedAlpha = lerp(a, a2, f): both at the base
// uv (GetBaseTextureAndNormal). $basealphaenvmapmask and the opacity then read the blended alpha.
vec4 p9WvtBase(vec2 uv) {
  vec4 first = texture(BaseTexture, uv);
  vec4 second = texture(BaseTexture2Sampler, uv);
  float f = p9WvtBlend(uv);
  return vec4(mix(first.rgb, second.rgb, f), mix(first.a, second.a, f));
}

#if BUMPMAP2
// The normals blend by the same factor; the alpha ($normalmapalphaenvmapmask) blends only under
// FANCY_BLENDING, else stays $bumpmap's (the SDK's quirk).
vec4 p9WvtBump(vec2 uv) {
  vec4 first = texture(BumpmapSampler, uv);
  vec4 second = texture(Bumpmap2Sampler, uv);
  float f = p9WvtBlend(uv);
#if BLENDMODULATETEXTURE && NORMALMAPALPHAENVMAPMASK
  return mix(first, second, f);
#else
  return vec4(mix(first.xyz, second.xyz, f), first.a);
#endif
}
#endif
