// UnlitGeneric, ps_2_b: base texture x $color (c0). Also the error material's shader.
#version 450
layout(binding = 0) uniform sampler2D BaseTexture;
layout(std140, binding = 1) uniform PSConstants { vec4 g_Color; vec4 g_OutputMode; };
layout(location = 0) in vec3 v_worldPos;
layout(location = 1) in vec3 v_worldNormal;
layout(location = 2) in vec2 v_texcoord;
layout(location = 0) out vec4 out_color;
// Analysis outputs (g_OutputMode.x > 0): nothing here reflects, so zero with alpha 0.
void main() { out_color = g_OutputMode.x > 0.5 ? vec4(0.0) : texture(BaseTexture, v_texcoord) * g_Color; }
