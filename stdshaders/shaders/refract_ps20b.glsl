// Refract, ps_2_b, without the refraction: $basetexture (BASETEXTURE 1, else white) x $refracttint
// (c0), the tint Source's refract_ps2x.fxc multiplies the refracted frame by.
// STATIC: "BASETEXTURE" "0..1"
#version 450
#if BASETEXTURE
layout(binding = 0) uniform sampler2D BaseTexture;
#endif
layout(std140, binding = 1) uniform PSConstants { vec4 g_RefractTint; vec4 g_OutputMode; };
layout(location = 0) in vec3 v_worldPos;
layout(location = 1) in vec3 v_worldNormal;
layout(location = 2) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
void main() {
#if BASETEXTURE
  vec4 base = texture(BaseTexture, v_texcoord);
#else
  vec4 base = vec4(1.0);
#endif
  out_color = g_OutputMode.x > 0.5 ? vec4(0.0) : vec4(base.rgb * g_RefractTint.rgb, 1.0);  // analysis outputs: nothing reflects
}
