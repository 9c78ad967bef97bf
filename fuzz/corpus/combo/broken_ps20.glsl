// One combo breaks ps_2_0: with LOOP=1 the loop bound comes from a uniform.
// STATIC: "LOOP" "0..1"
#version 450

layout(location = 0) out vec4 color;
layout(std140, binding = 1) uniform PixelConstants { vec4 c[8]; int n; };

void main() {
  vec4 acc = c[0];
#if LOOP
  for (int i = 0; i < n; i++) acc += c[1];
#endif
  color = acc;
}
