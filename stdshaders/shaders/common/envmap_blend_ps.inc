// The blended pixel shader of LightmappedGeneric and VertexLitGeneric (--blend K >= 2): base
// texture x lighting, plus up to BLEND cubemap samples, each corrected in its own mode and weighted
// per pixel by its influence (docs/blending.md):
//   f_k = clamp(inside distance of the influence / blenddistance, 0, 1)
//   x_k = the slot's exactness, its edge fade: 1 inside its projection volume (where its
//         correction is unclamped), 0 at 8 units outside; 0 for mode none (no volume)
//   e_k = f_k * x_k
//   exact pass:     a_k = e_k * (1 - e_0) * ... * (1 - e_{k-1}),     R = (1 - e_0) * ... * (1 - e_{K-1})
//   influence pass: w_k = a_k + R * f_k * (1 - f_0) * ... * (1 - f_{k-1})   slots in blending order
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
  vec3 centred = unit - 0.5;
  vec3 inside = 0.5 - abs(centred);
  float box = min(min(inside.x * b.x, inside.y * b.y), inside.z * b.z);
  float sphere = (0.5 - length(centred)) * b.x;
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
    fade[K] = MODE_K == 0 ? 0.0 : lookup.w;                                                                          \
    edge[K] = lookup.w;                                                                                              \
  }

// Front to back over coverages `g` already in blending order: each place's share of what the
// places before it left (`left` is what reaches each place, `rest` what passes the last).
vec4 p9FrontToBack(vec4 g, out float rest) {
  vec4 h = 1.0 - g;
  float xy = h.x * h.y;
  vec4 left = vec4(1.0, h.x, xy, xy * h.z);
  rest = left.w * h.w;
  return g * left;
}

// The weights of the slots (in mode order) from their coverages and exact coverages: `order` (c4)
// holds each slot's place in the blending order (priority first); the place-i coverage is the sum
// of the coverages of the slots whose place is i (a permutation as arithmetic: DX9 cannot index
// temporaries). The exact pass runs front to back first, the influence pass shares what it left,
// and the weights go back to the slots the same way. w = weights, rest = 1 - their sum.
vec4 p9BlendWeights(vec4 coverage, vec4 exact, vec4 order, out float rest) {
#if BLEND > 2
  // ps_3_0 has the one-hot rows in c44..c47 (its instruction slots are the tighter limit).
  vec4 at0 = g_BlendPlaces[0], at1 = g_BlendPlaces[1], at2 = g_BlendPlaces[2], at3 = g_BlendPlaces[3];
#else
  vec4 at0 = vec4(equal(order, vec4(0.0))), at1 = vec4(equal(order, vec4(1.0)));
  vec4 at2 = vec4(equal(order, vec4(2.0))), at3 = vec4(equal(order, vec4(3.0)));
#endif
  vec4 g = vec4(dot(at0, coverage), dot(at1, coverage), dot(at2, coverage), dot(at3, coverage));
  vec4 e = vec4(dot(at0, exact), dot(at1, exact), dot(at2, exact), dot(at3, exact));
  float left, rest_g;
  vec4 placed = p9FrontToBack(e, left);
  placed += left * p9FrontToBack(g, rest_g);
  rest = left * rest_g;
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
  // Per slot: its influence coverage f, its edge fade, and the fade as x (0 for mode none).
  vec4 coverage = vec4(0.0), edge = vec4(0.0), fade = vec4(0.0);
  P9_BLEND_SLOT(0, P9_BLEND_MODE0, EnvmapSampler0, v_influence0, cube0)
  P9_BLEND_SLOT(1, P9_BLEND_MODE1, EnvmapSampler1, v_influence1, cube1)
#if BLEND > 2
  P9_BLEND_SLOT(2, P9_BLEND_MODE2, EnvmapSampler2, v_influence2, cube2)
  P9_BLEND_SLOT(3, P9_BLEND_MODE3, EnvmapSampler3, v_influence3, cube3)
#endif
  float rest;
  vec4 w = p9BlendWeights(coverage, coverage * fade, g_BlendOrder, rest);
  // The rest goes to the draw's own sample (c25+6k.w = 1 on it, 0 on the others), faded.
#if BLEND > 2
  vec4 own = vec4(g_Blend[5].w, g_Blend[11].w, g_Blend[17].w, g_Blend[23].w);
#else
  vec4 own = vec4(g_Blend[5].w, g_Blend[11].w, 0.0, 0.0);
#endif
  vec4 share = w + rest * (own * edge);
  vec3 reflection = share.x * cube0 + share.y * cube1;
  // The strongest slot's origin (analysis output 4); selects, as ps_2_b has no branches.
  vec3 origin = g_Blend[0].xyz;
  origin = w.y > w.x ? g_Blend[6].xyz : origin;
#if BLEND > 2
  reflection += share.z * cube2 + share.w * cube3;
  float strongest = max(w.x, w.y);
  origin = w.z > strongest ? g_Blend[12].xyz : origin;
  origin = w.w > max(strongest, w.z) ? g_Blend[18].xyz : origin;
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
