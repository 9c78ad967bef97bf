// The corrected cubemap lookup of the standard shaders: the MODE combo's correction
// (common/parallax_correct.inc) fed from the parallax registers c21..c30 (common/ps_constants.inc;
// EnvmapParallaxData fills them on the CPU). Its own file so a test can run exactly this on the
// device against an independent truth (tests/parallax/truth_test.cpp).
// Needs: ps_constants.inc and parallax_correct.inc included first, and, for MODE >= 4, a
// `GeometrySampler` sampler2D bound to the sample's geometry texture.
#ifndef P9_ENVMAP_LOOKUP_INC
#define P9_ENVMAP_LOOKUP_INC

// (lookup direction, edge fade) for the shaded point `worldPos` and world reflection vector.
vec4 p9EnvmapLookup(vec3 worldPos, vec3 reflectWorld) {
  vec3 origin = g_EnvmapOrigin.xyz;
#if MODE == 1
  return p9ParallaxSphere(worldPos, reflectWorld, origin, g_EnvmapParallaxExtra.x, P9_PARALLAX_FADE_DISTANCE);
#elif MODE == 2
  return p9ParallaxAabb(worldPos, reflectWorld, origin, g_EnvmapAabbMin.xyz, g_EnvmapAabbMax.xyz, P9_PARALLAX_FADE_DISTANCE);
#elif MODE == 3
  return p9ParallaxObbPrepared(worldPos, reflectWorld, origin, g_EnvmapParallaxObb[0].xyz, g_EnvmapParallaxObb[1].xyz,
                               g_EnvmapParallaxObb[2].xyz, g_EnvmapObbOrigin.xyz, g_EnvmapObbInvRowLength2.xyz, P9_PARALLAX_FADE_DISTANCE);
#elif MODE == 4
  return p9ParallaxConvex(worldPos, reflectWorld, origin, GeometrySampler, g_EnvmapParallaxExtra.zw, int(g_EnvmapParallaxExtra.y),
                          P9_PARALLAX_FADE_DISTANCE);
#elif MODE == 5
  // c27.w: the row of the volume's convex hull (clamp and fade), -1 when it has none.
  return p9ParallaxConcave(worldPos, reflectWorld, origin, GeometrySampler, g_EnvmapParallaxExtra.zw, int(g_EnvmapParallaxExtra.y),
                           int(g_EnvmapAabbMin.w), P9_PARALLAX_FADE_DISTANCE);
#else
  return p9ParallaxNone(reflectWorld);
#endif
}

#endif  // P9_ENVMAP_LOOKUP_INC
