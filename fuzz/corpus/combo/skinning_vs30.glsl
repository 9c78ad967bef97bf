// STATIC: "SKINNING" "0..1" [vs30]
// DYNAMIC: "COMPRESSED_VERTS" "0..1"
// SKIP: $SKINNING && $COMPRESSED_VERTS
#version 450
layout(location = 0) in vec4 position;
layout(location = 1) in vec2 texcoord;
layout(location = 0) out vec2 uv;
layout(std140, binding = 0) uniform VSConstants { vec4 c[96]; };
void main() {
  vec4 p = position;
#if SKINNING
  p.xyz += c[58].xyz;
#endif
  gl_Position = vec4(dot(c[0], p), dot(c[1], p), dot(c[2], p), dot(c[3], p));
  uv = texcoord;
}
