// The combo header of Source SDK 2013's example_model_ps2x.fxc as its ps20b build sees it
// (CONVERT_TO_SRGB and WRITE_DEPTH_TO_DESTALPHA have [PC]/[XBOX] variants; the Xbox ones drop).
// Source's generated example_model_ps20b.inc multiplies dynamic combos by 1, 2, 4, 20, 40 and
// static ones by 80, 80, 160.
// STATIC: "CONVERT_TO_SRGB" "0..0" [ps20b] [= 0]
// STATIC: "FLASHLIGHT" "0..1"
// STATIC: "FLASHLIGHTDEPTHFILTERMODE" "0..2" [ps20b] [PC]
// STATIC: "FLASHLIGHTDEPTHFILTERMODE" "0..0" [ps20b] [XBOX]
// DYNAMIC: "WRITEWATERFOGTODESTALPHA" "0..1"
// DYNAMIC: "PIXELFOGTYPE" "0..1"
// DYNAMIC: "NUM_LIGHTS" "0..4"
// DYNAMIC: "WRITE_DEPTH_TO_DESTALPHA" "0..1" [ps20b] [PC]
// DYNAMIC: "FLASHLIGHTSHADOWS" "0..1" [ps20b]
// SKIP: ($PIXELFOGTYPE == 0) && ($WRITEWATERFOGTODESTALPHA != 0)
// SKIP: $FLASHLIGHT && ($WRITEWATERFOGTODESTALPHA || $NUM_LIGHTS > 0)
// SKIP: !$FLASHLIGHT && ($FLASHLIGHTSHADOWS || $FLASHLIGHTDEPTHFILTERMODE != 0)
#version 450

layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 world_normal;
layout(location = 0) out vec4 color;
layout(std140, binding = 1) uniform PixelConstants { vec4 c[32]; };
layout(binding = 0) uniform sampler2D base_texture;
layout(binding = 1) uniform sampler2D flashlight_depth;

void main() {
  vec4 albedo = texture(base_texture, uv);
  vec3 n = normalize(world_normal);
  vec3 light = c[0].rgb;
  for (int i = 0; i < NUM_LIGHTS; i++) light += c[1 + i].rgb * max(dot(n, c[5 + i].xyz), 0.0);
#if FLASHLIGHT
  float shadow = 1.0;
#if FLASHLIGHTSHADOWS
  for (int tap = 0; tap < 1 + FLASHLIGHTDEPTHFILTERMODE * 2; tap++)
    shadow -= 0.1 * step(texture(flashlight_depth, uv + c[10].xy * float(tap)).r, c[11].x);
#endif
  light *= shadow;
#endif
  color = vec4(albedo.rgb * light, albedo.a);
#if PIXELFOGTYPE
  color.rgb = mix(color.rgb, c[12].rgb, clamp(c[12].w * uv.y, 0.0, 1.0));
#endif
#if WRITEWATERFOGTODESTALPHA || WRITE_DEPTH_TO_DESTALPHA
  color.a = c[13].x;
#endif
}
