// The standard vertex shader body: world position, world normal and texture coordinates for the
// pixel shaders. Registers as Source's common_vs_fxc.h: c4..c7 cModelViewProj, c58..c60 cModel
// (the material system writes them before every draw, materialsystem/imaterialsystem.h).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 4) in vec2 in_texcoord0;
layout(std140, binding = 0) uniform VSConstants {
  layout(offset = 64) vec4 cModelViewProj[4];
  layout(offset = 928) vec4 cModel[3];
};
layout(location = 0) out vec3 v_worldPos;
layout(location = 1) out vec3 v_worldNormal;
layout(location = 2) out vec2 v_texcoord;

void main() {
  vec4 p = vec4(in_position, 1.0);
  gl_Position = vec4(dot(cModelViewProj[0], p), dot(cModelViewProj[1], p), dot(cModelViewProj[2], p), dot(cModelViewProj[3], p));
  v_worldPos = vec3(dot(cModel[0], p), dot(cModel[1], p), dot(cModel[2], p));
  // Normals by the model matrix's 3x3: props are rotated and uniformly scaled, never sheared.
  v_worldNormal = vec3(dot(cModel[0].xyz, in_normal), dot(cModel[1].xyz, in_normal), dot(cModel[2].xyz, in_normal));
  v_texcoord = in_texcoord0;
}
