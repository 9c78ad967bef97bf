// The test shader library's vertex shader: position already in clip space, uv passed through.
#version 450
layout(location = 0) in vec3 in_position;
layout(location = 4) in vec2 in_texcoord0;
layout(location = 0) out vec2 v_texcoord;
void main() {
  gl_Position = vec4(in_position, 1.0);
  v_texcoord = in_texcoord0;
}
