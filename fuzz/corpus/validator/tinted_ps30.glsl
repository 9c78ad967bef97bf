// A small ps_3_0 shader with one static and one dynamic combo (archive round trip, draws).
// STATIC: "TINT" "0..1"
// DYNAMIC: "LAYERS" "0..3" [=1]
// SKIP: $TINT == 0 && $LAYERS == 3
#version 450

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
layout(std140, binding = 1) uniform PixelConstants { vec4 c[8]; };
layout(binding = 0) uniform sampler2D base_texture;

void main() {
  vec4 acc = texture(base_texture, uv);
  for (int i = 0; i < LAYERS; i++) acc = mix(acc, c[i], 0.5);
#if TINT
  acc *= c[7];
#endif
  color = acc;
}
