// Sky with $hdrcompressedtexture, ps_2_b (Source: sky_hdr_compressed_rgbs_ps2x.fxc, "HDR compression
// method A"): an RGBA8 texture holding rgb scaled by alpha ("RGBS"), read without sRGB decode. The
// encoding does not interpolate, so the four texels around the sample are fetched with point
// filtering, each decoded to rgb * a, and blended bilinearly here; sky_hdr_dx9.cpp multiplies
// $color by 8 (c0), which gives the range. c1 = (width, height, 1 / width, 1 / height).
#version 450
layout(binding = 0) uniform sampler2D CompressedTexture;
layout(std140, binding = 1) uniform PSConstants { vec4 g_Color; vec4 g_OutputMode; vec4 g_Size; };
layout(location = 0) in vec3 v_worldPos;
layout(location = 1) in vec3 v_worldNormal;
layout(location = 2) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;

vec3 Decode(vec2 uv) {
  vec4 t = texture(CompressedTexture, uv);
  return t.rgb * t.a;
}

void main() {
  vec2 texel = v_texcoord * g_Size.xy - 0.5;
  vec2 f = fract(texel);
  vec2 base = (floor(texel) + 0.5) * g_Size.zw;
  vec3 top = mix(Decode(base), Decode(base + vec2(g_Size.z, 0.0)), f.x);
  vec3 bottom = mix(Decode(base + vec2(0.0, g_Size.w)), Decode(base + g_Size.zw), f.x);
  vec3 rgb = mix(top, bottom, f.y) * g_Color.rgb;
  // Analysis outputs (g_OutputMode.x > 0): the sky reflects nothing, so zero with alpha 0.
  out_color = g_OutputMode.x > 0.5 ? vec4(0.0) : vec4(rgb, 1.0);
}
