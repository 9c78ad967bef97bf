// The blended pixel shader of LightmappedGeneric and VertexLitGeneric (--blend K >= 2): base
// texture x lighting, plus up to BLEND cubemap samples, each corrected in its own mode and weighted
// per pixel by its influence (docs/blending.md):
//   f_k = clamp(inside distance of the influence / blenddistance, 0, 1)
//   w_k = f_k * (1 - f_0) * ... * (1 - f_{k-1})      slots in blending order
//   reflection = sum_k w_k * cube_k + rest * fade_base * cube_base,  rest = 1 - sum_k w_k
// where "base" is the draw's own (K = 1) sample and fade_base its edge fade. The slot count and
// modes are dynamic combos, with the slots sorted by mode so that a combo is a set of modes rather
// than a sequence (ps_2_b: 14 combos, ps_3_0: see the file); the slots are unrolled (each has its
// own sampler), and each used slot's code is only its own mode's.
layout(binding = 0) uniform sampler2D BaseTexture;
layout(binding = 2) uniform samplerCube EnvmapSampler0;
layout(binding = 6) uniform samplerCube EnvmapSampler1;
#if BLEND > 2
layout(binding = 7) uniform samplerCube EnvmapSampler2;
layout(binding = 8) uniform samplerCube EnvmapSampler3;
#endif
#ifdef P9_PARALLAX_GEOMETRY
layout(binding = 5) uniform sampler2D GeometrySampler;
#endif
layout(location = 0) in vec3 v_worldPos;
layout(location = 1) in vec3 v_worldNormal;
layout(location = 2) in vec4 v_texcoord;  // the base uv, then the lightmap's
layout(location = 3) in vec3 v_influence0;
layout(location = 4) in vec3 v_influence1;
#if BLEND > 2
layout(location = 5) in vec3 v_influence2;
layout(location = 6) in vec3 v_influence3;
#endif
#ifdef LIGHTMAP
#if LIGHTMAP
// The world's lightmap page, as LightmappedGeneric reads it (s1, bilinear, clamped, no mips).
layout(binding = 1) uniform sampler2D LightmapSampler;
#define P9_BAKED_LIGHTING 1
#endif
#endif
layout(location = 0) out vec4 out_color;

// The lookup of one slot in `mode`, from its registers a (origin), c..f (the correction).
vec4 p9BlendLookup(int mode, vec3 worldPos, vec3 reflectWorld, vec4 a, vec4 c, vec4 d, vec4 e, vec4 f) {
  vec3 origin = a.xyz;
  if (mode == 1) return p9ParallaxSphere(worldPos, reflectWorld, origin, c.x, P9_PARALLAX_FADE_DISTANCE);
  if (mode == 2) return p9ParallaxAabb(worldPos, reflectWorld, origin, c.xyz, d.xyz, P9_PARALLAX_FADE_DISTANCE);
  if (mode == 3)
    return p9ParallaxObbPrepared(worldPos, reflectWorld, origin, c.xyz, d.xyz, e.xyz, vec3(c.w, d.w, e.w), f.xyz, P9_PARALLAX_FADE_DISTANCE);
#ifdef P9_PARALLAX_GEOMETRY
  if (mode == 4) return p9ParallaxConvex(worldPos, reflectWorld, origin, GeometrySampler, c.zw, int(c.x), P9_PARALLAX_FADE_DISTANCE);
  if (mode == 5)
    return p9ParallaxConcave(worldPos, reflectWorld, origin, GeometrySampler, c.zw, int(c.x), int(c.y), P9_PARALLAX_FADE_DISTANCE);
#endif
  return p9ParallaxNone(reflectWorld);
}

// The slot's influence weight at influence unit position `unit`: a = (origin, shape),
// b = (world units per unit, 1 / blenddistance).
float p9BlendCoverage(vec3 unit, vec4 a, vec4 b) {
  vec3 inside = 0.5 - abs(unit - 0.5);
  float box = min(min(inside.x * b.x, inside.y * b.y), inside.z * b.z);
  float sphere = (0.5 - length(unit - 0.5)) * b.x;
  return clamp((a.w > 0.5 ? sphere : box) * b.w, 0.0, 1.0);
}

// One slot: K its index (a literal), MODE_K its mode (a combo, so a used slot's code is only its
// own mode's), SAMPLER its cube, UNIT its influence input. Slots are in mode order (the combo);
// their blending order is c4 (below).
#define P9_BLEND_SLOT(K, MODE_K, SAMPLER, UNIT, CUBE)                                                                  \
  vec3 CUBE = vec3(0.0);                                                                                             \
  if (MODE_K < P9_BLEND_UNUSED) {                                                                                    \
    vec4 lookup = p9BlendLookup(MODE_K, v_worldPos, reflectWorld, g_Blend[6 * K], g_Blend[6 * K + 2], g_Blend[6 * K + 3], \
                                g_Blend[6 * K + 4], g_Blend[6 * K + 5]);                                             \
    CUBE = texture(SAMPLER, lookup.xyz).rgb;                                                                         \
    coverage[K] = p9BlendCoverage(UNIT, g_Blend[6 * K], g_Blend[6 * K + 1]);                                          \
    base += g_Blend[6 * K + 5].w * lookup.w * CUBE;                                                                  \
  }

// The weights of the slots (in mode order) from their coverages: `order` (c4) holds each slot's
// place in the blending order (priority first); the place-i coverage is the sum of the coverages
// of the slots whose place is i (a permutation as arithmetic: DX9 cannot index temporaries), the
// weights accumulate front to back, and go back to the slots the same way. w = weights, and
// rest = 1 - their sum.
vec4 p9BlendWeights(vec4 coverage, vec4 order, out float rest) {
  vec4 at0 = vec4(equal(order, vec4(0.0))), at1 = vec4(equal(order, vec4(1.0)));
  vec4 at2 = vec4(equal(order, vec4(2.0))), at3 = vec4(equal(order, vec4(3.0)));
  vec4 g = vec4(dot(at0, coverage), dot(at1, coverage), dot(at2, coverage), dot(at3, coverage));
  vec4 left = vec4(1.0, 1.0 - g.x, (1.0 - g.x) * (1.0 - g.y), (1.0 - g.x) * (1.0 - g.y) * (1.0 - g.z));
  vec4 placed = g * left;
  rest = left.w * (1.0 - g.w);
  return at0 * placed.x + at1 * placed.y + at2 * placed.z + at3 * placed.w;
}

void main() {
  vec3 n = normalize(v_worldNormal);
  vec4 texel = texture(BaseTexture, v_texcoord.xy);
#ifdef P9_BAKED_LIGHTING
  vec3 colour = texel.rgb * texture(LightmapSampler, v_texcoord.zw).rgb;
#else
  vec3 colour = texel.rgb * p9DiffuseLight(v_worldPos, n);
#endif
  vec3 reflectWorld = reflect(v_worldPos - g_EyePos.xyz, n);
  vec3 base = vec3(0.0);  // fade_base * cube_base: what no influence covers
  vec4 coverage = vec4(0.0);
  P9_BLEND_SLOT(0, P9_BLEND_MODE0, EnvmapSampler0, v_influence0, cube0)
  P9_BLEND_SLOT(1, P9_BLEND_MODE1, EnvmapSampler1, v_influence1, cube1)
#if BLEND > 2
  P9_BLEND_SLOT(2, P9_BLEND_MODE2, EnvmapSampler2, v_influence2, cube2)
  P9_BLEND_SLOT(3, P9_BLEND_MODE3, EnvmapSampler3, v_influence3, cube3)
#endif
  float rest;
  vec4 w = p9BlendWeights(coverage, g_BlendOrder, rest);
  vec3 reflection = w.x * cube0 + w.y * cube1 + rest * base;
  // The strongest slot's origin (analysis output 4); selects, as ps_2_b has no branches.
  vec3 origin = g_Blend[0].xyz;
  origin = w.y > w.x ? g_Blend[6].xyz : origin;
#if BLEND > 2
  reflection += w.z * cube2 + w.w * cube3;
  origin = w.z > max(w.x, w.y) ? g_Blend[12].xyz : origin;
  origin = w.w > max(max(w.x, w.y), w.z) ? g_Blend[18].xyz : origin;
#endif
  // The analysis outputs, as common/envmap_ps.inc.
  float mode = g_OutputMode.x;
  vec4 result = vec4(colour + reflection * g_EnvmapTint.rgb, texel.a);
  result = mode > 0.5 ? vec4(reflection, 1.0) : result;
  result = mode > 1.5 ? vec4(v_worldPos, 1.0) : result;
  result = mode > 2.5 ? vec4(n, 1.0) : result;
  result = mode > 3.5 ? vec4(origin, 1.0) : result;
  out_color = result;
}
