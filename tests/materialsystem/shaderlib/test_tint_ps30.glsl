// The test shader library's pixel shader: base texture x c0 ($tint) x c1 (per-instance tint set by
// the library's own TEST_SET_INSTANCE_TINT command, or white for world draws).
// STATIC: "TEXTURED" "0..1"
#version 450
layout(binding = 0) uniform sampler2D BaseTexture;
layout(std140, binding = 1) uniform PSConstants { vec4 c[2]; };
layout(location = 0) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
void main() {
#if TEXTURED
  vec4 base = texture(BaseTexture, v_texcoord);
#else
  vec4 base = vec4(1.0);
#endif
  out_color = base * c[0] * c[1];
}
