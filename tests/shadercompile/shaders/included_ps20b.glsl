#version 450
// A shader that includes a helper from an include directory (p9_compile_shaders INCLUDE_DIRS).
// STATIC: "DOUBLE" "0..1"
// DYNAMIC: "BRIGHT" "0..1"
#include "p9test/tint.inc"
layout(std140, binding = 1) uniform PSConstants { layout(offset = 0) vec4 g_Tint; };
layout(location = 0) out vec4 o;
void main() {
  vec4 c = p9TestTint(vec4(1.0), g_Tint);
#if DOUBLE
  c *= 2.0;
#endif
#if BRIGHT
  c += 0.25;
#endif
  o = c;
}
