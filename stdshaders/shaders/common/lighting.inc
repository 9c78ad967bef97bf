// Lighting the scenes need, and nothing more: ambient from the ambient cube by the normal, plus
// diffuse from up to 4 lights (light / light_environment entities; no shadows), or fullbright.
// Source's ambient cube: each axis' face colour weighted by the squared normal component (selects,
// not indexing: ps_2_b registers cannot be indexed).
vec3 p9AmbientLight(vec3 n) {
  vec3 n2 = n * n;
  vec3 x = n.x >= 0.0 ? g_AmbientCube[0].rgb : g_AmbientCube[1].rgb;
  vec3 y = n.y >= 0.0 ? g_AmbientCube[2].rgb : g_AmbientCube[3].rgb;
  vec3 z = n.z >= 0.0 ? g_AmbientCube[4].rgb : g_AmbientCube[5].rgb;
  return n2.x * x + n2.y * y + n2.z * z;
}

vec3 p9DiffuseLight(vec3 worldPos, vec3 n) {
  if (g_LightingControl.x > 0.5) return vec3(1.0);
  vec3 light = p9AmbientLight(n);
  for (int i = 0; i < 4; i++) {
    vec4 position = g_Lights[2 * i];
    vec3 colour = g_Lights[2 * i + 1].rgb;
    vec3 l = position.xyz - worldPos;
    float d = length(l);
    float falloff = position.w > 0.0 ? clamp(1.0 - d / position.w, 0.0, 1.0) : 1.0;
    light += colour * (max(dot(n, l / max(d, 1.0e-4)), 0.0) * falloff * falloff);
  }
  return light;
}
