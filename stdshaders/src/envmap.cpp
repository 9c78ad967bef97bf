#include "envmap.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include "materialsystem/envmapparallaxkeys.h"
#include "materialsystem/itexture.h"
#include "shaderapi/commandbuffer.h"
#include "stdshaders.h"
#include "stdshaders/envmapblend.h"

namespace p9::stdshaders {
namespace {

const ShaderParamInfo kParams[kEnvmapParamCount] = {
    {"$basetexture", "base texture", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$envmap", "cubemap (env_cubemap: the engine's per-object cubemap)", SHADER_PARAM_TYPE_ENVMAP, ""},
    {"$envmaptint", "reflection colour", SHADER_PARAM_TYPE_COLOR, "[1 1 1]"},
    // No defaults: correction depends on which keys the VMT defines (ReadEnvmapParallaxKeys), as
    // the VDC shader's IsDefined() tests do; Source never fills a var from its SHADER_PARAM default.
    {"$envmapparallax", "Mapbase: 0 turns parallax correction off (VBSP writes 1)", SHADER_PARAM_TYPE_BOOL, ""},
    {"$envmapparallaxobb1", "VDC and Mapbase: world -> unit box row 1", SHADER_PARAM_TYPE_VEC4, ""},
    {"$envmapparallaxobb2", "VDC and Mapbase: world -> unit box row 2", SHADER_PARAM_TYPE_VEC4, ""},
    {"$envmapparallaxobb3", "VDC and Mapbase: world -> unit box row 3", SHADER_PARAM_TYPE_VEC4, ""},
    {"$envmaporigin", "VDC and Mapbase: the cubemap's sample origin", SHADER_PARAM_TYPE_VEC3, ""},
    {"$p9_geometrywidth", "parallax9: geometry texture width for model loop bounds", SHADER_PARAM_TYPE_INTEGER, "0"},
    {"$p9_blend", "parallax9: cubemap samples blended per pixel (set by the engine's --blend)", SHADER_PARAM_TYPE_INTEGER, "0"},
    {"$p9_blendps30", "parallax9: a blended draw of this material needs ps_3_0", SHADER_PARAM_TYPE_INTEGER, "0"},
    {"$p9_blendplanes", "parallax9: blended convex/concave hull loop bound", SHADER_PARAM_TYPE_INTEGER, "0"},
    {"$p9_blendtriangles", "parallax9: blended concave loop bound", SHADER_PARAM_TYPE_INTEGER, "0"},
    {"$envmapmask", "envmap mask: the reflection times its rgb", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$envmapmasktransform", "$envmapmask texcoord transform (LightmappedGeneric)", SHADER_PARAM_TYPE_MATRIX,
     "center .5 .5 scale 1 1 rotate 0 translate 0 0"},
    {"$basealphaenvmapmask", "the reflection times 1 - the base texture's alpha", SHADER_PARAM_TYPE_BOOL, "0"},
    {"$normalmapalphaenvmapmask", "the reflection times the $bumpmap's alpha", SHADER_PARAM_TYPE_BOOL, "0"},
    {"$bumpmap", "normal map (its alpha for $normalmapalphaenvmapmask)", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$envmapcontrast", "0 normal, 1 the reflection squared", SHADER_PARAM_TYPE_FLOAT, "0"},
    {"$envmapsaturation", "1 normal, 0 the reflection's luminance", SHADER_PARAM_TYPE_FLOAT, "1"},
    {"$fresnelreflection", "LightmappedGeneric: reflection at normal incidence (1: none)", SHADER_PARAM_TYPE_FLOAT, "1"},
};

// A var's VMT text when the material defines it (the shader's view of ReadEnvmapParallaxKeys' keys).
std::optional<std::string> DefinedText(IMaterialVar** params, std::string_view key) {
  for (int i : {kEnvmapParallax, kEnvmapParallaxObb1, kEnvmapParallaxObb2, kEnvmapParallaxObb3, kEnvmapOrigin})
    if (key == kParams[i].name) return params[i]->IsDefined() ? std::optional<std::string>(params[i]->GetStringValue()) : std::nullopt;
  return std::nullopt;
}

}  // namespace

const ShaderParamInfo& EnvmapParamInfo(int index) { return kParams[index]; }

EnvmapParallaxData BrushEnvmapParallax(IMaterialVar** params) {
  ITexture* envmap = params[kEnvmap]->IsTexture() ? params[kEnvmap]->GetTextureValue() : nullptr;
  if (const ICubemapTexture* cubemap = GetCubemapInterface(envmap); cubemap != nullptr && cubemap->HasParallaxParams())
    return MakeEnvmapParallaxData(cubemap->GetParallaxParams(), cubemap->GetGeometryTexture());
  // Problems are not reported here: map load and inspect, which read the same keys, name them.
  const EnvmapParallaxKeys keys = ReadEnvmapParallaxKeys([params](std::string_view key) { return DefinedText(params, key); });
  CubemapParallaxParams obb;
  if (keys.Corrected()) {
    obb.mode = ParallaxMode::kObb;
    for (std::size_t i = 0; i < 3; ++i) obb.obb[i] = glm::vec4(keys.rows[i]);
    obb.origin = glm::vec3(keys.origin);
  }
  return MakeEnvmapParallaxData(obb, nullptr);
}

std::vector<SpecConstant> LoopBoundConstants(int geometry_width, int mode, int count, int hull_count) {
  // A row holds width - 1 texels after its header: that many planes, a third as many triangles.
  const int texels = std::max(geometry_width - 1, 1);
  int planes = texels, triangles = texels / 3;
  if (count > 0 && mode == static_cast<int>(ParallaxMode::kConvex)) planes = count, triangles = 1;
  if (count > 0 && mode == static_cast<int>(ParallaxMode::kConcave))
    planes = hull_count <= kMaxConcaveHullPlanes ? std::max(hull_count, 1) : 1, triangles = count;
  return {{1, static_cast<std::uint32_t>(std::clamp(planes, 1, kMaxParallaxPlanes))},
          {2, static_cast<std::uint32_t>(std::clamp(triangles, 1, kMaxParallaxTriangles))}};
}

void EnableLightmapSampler(IShaderShadow& shadow) {
  SamplerState lightmap;
  lightmap.mip_filter = TextureFilter::kNone;
  lightmap.address_u = lightmap.address_v = TextureAddress::kClamp;
  shadow.EnableTexture(kLightmapSampler, true);
  shadow.SetSamplerState(kLightmapSampler, lightmap);
}

void EnableSamplers(IShaderShadow& shadow, bool envmap, bool geometry) {
  SamplerState base;
  shadow.EnableTexture(SHADER_SAMPLER0, true);
  shadow.SetSamplerState(SHADER_SAMPLER0, base);
  // The base texture is sRGB-encoded and the renderer is linear (HDR): decode on read, as the
  // SDK's HDR path does (lightmappedgeneric_dx9_helper.cpp, EnableSRGBRead(SHADER_SAMPLER0, true)).
  // Float textures are linear already; GL ignores the decode for them, as D3D9's float formats.
  shadow.EnableSRGBRead(SHADER_SAMPLER0, true);
  if (envmap) {
    SamplerState cube;
    cube.address_u = cube.address_v = cube.address_w = TextureAddress::kClamp;
    shadow.EnableTexture(kEnvmapSampler, true);
    shadow.SetSamplerState(kEnvmapSampler, cube);
  }
  if (geometry) {  // texel-exact reads: point filtering at texel centres (docs/texturepack.md)
    SamplerState point;
    point.min_filter = point.mag_filter = TextureFilter::kPoint;
    point.mip_filter = TextureFilter::kNone;
    point.address_u = point.address_v = TextureAddress::kClamp;
    shadow.EnableTexture(kGeometrySampler, true);
    shadow.SetSamplerState(kGeometrySampler, point);
  }
}

const CommandBuffer& InstanceCommandBuffer(InstanceCommands which) {
  // Built on first use, after Connect registered the library's opcodes.
  static const std::array<CInstanceCommandBufferBuilder, 6> buffers = [] {
    std::array<CInstanceCommandBufferBuilder, 6> b;
    for (std::size_t i = 0; i < b.size(); ++i) {
      b[i].SetPixelShaderAmbientLightCube(5);
      if (i == static_cast<std::size_t>(InstanceCommands::kLighting) || i == static_cast<std::size_t>(InstanceCommands::kBlend20b)) {
        b[i].SetPixelShaderLocalLighting(kLights20bPixelRegister, 0);
      } else {  // ps_3_0
        for (int first = 0; first < kMaxInstanceLights; first += kLightsPerCommand)
          b[i].SetPixelShaderLocalLighting(kLights30PixelRegister + kLightRegisters * first, first);
      }
    }
    b[static_cast<std::size_t>(InstanceCommands::kModelEnvmap)].BindEnvCubemapTexture(kEnvmapSampler);
    b[static_cast<std::size_t>(InstanceCommands::kModelEnvmap)].Emit(EnvCubemapParallaxOpcode(), {std::int32_t{kEnvmapParallaxFirstRegister}});
    b[static_cast<std::size_t>(InstanceCommands::kBlend20b)].Emit(EnvCubemapBlendOpcode(), {std::int32_t{0}});
    b[static_cast<std::size_t>(InstanceCommands::kBlend30)].Emit(EnvCubemapBlendOpcode(), {std::int32_t{1}});
    for (auto& builder : b) builder.End();
    return b;
  }();
  return buffers[static_cast<std::size_t>(which)].Buffer();
}

bool IsBlended(IMaterialVar** params, bool envmap) { return envmap && params[kBlend]->GetIntValue() >= 2; }

void BlendShadow(IMaterialVar** params, IShaderShadow& shadow, bool ps30) {
  EnableSamplers(shadow, true, ps30);
  EnableLightmapSampler(shadow);
  SamplerState cube;
  cube.address_u = cube.address_v = cube.address_w = TextureAddress::kClamp;
  for (int k = 1; k < (ps30 ? kMaxBlendSamples : kMaxBlendSamplesPs20b); ++k) {
    shadow.EnableTexture(BlendCubeSampler(k), true);
    shadow.SetSamplerState(BlendCubeSampler(k), cube);
  }
  shadow.VertexShaderVertexFormat(kStdVertexFormat);
  shadow.SetVertexShader(ps30 ? "stdshaders_blend_vs30" : "stdshaders_blend_vs20", 0);
  shadow.SetPixelShader(ps30 ? "stdshaders_blend_ps30" : "stdshaders_blend_ps20b", 0);
  if (!ps30) return;
  // Loop bounds: the material's draws' own counts, within what the blend combos were validated at.
  auto bound = [&](int param, int limit) {
    const int value = params[param]->GetIntValue();
    return static_cast<std::uint32_t>(std::clamp(value > 0 ? value : limit, 1, limit));
  };
  shadow.SetPixelShaderSpecialization({{1, bound(kBlendPlanes, kMaxBlendPlanes)}, {2, bound(kBlendTriangles, kMaxBlendTriangles)}});
}

void BlendDynamic(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context, bool ps30) {
  SetCommonPixelConstants(params, api, context);
  api.SetVertexShaderIndex(0);
  if (context.instance == nullptr)
    return api.ReportError("a blended material was drawn without an instance: its samples travel in the instance (SET_ENV_CUBEMAP_BLEND)");
  // A malformed buffer is reported by the device, which then skips this pass's draw.
  static_cast<void>(api.ExecuteInstanceCommandBuffer(InstanceCommandBuffer(ps30 ? InstanceCommands::kBlend30 : InstanceCommands::kBlend20b),
                                                     *context.instance));
}

void SetCommonPixelConstants(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context) {
  float tint[4] = {1, 1, 1, 1};
  params[kEnvmapTint]->GetVecValue(tint, 3);
  const float eye[4] = {context.eye_position[0], context.eye_position[1], context.eye_position[2], 1};
  const float fullbright[4] = {context.instance == nullptr ? 1.0f : 0.0f, 0, 0, 0};
  api.SetPixelShaderConstant(0, tint, 1);
  api.SetPixelShaderConstant(1, eye, 1);
  api.SetPixelShaderConstant(2, fullbright, 1);
  const float output[4] = {static_cast<float>(context.output_mode), 0, 0, 0};
  api.SetPixelShaderConstant(3, output, 1);
  if (params[kBaseTexture]->IsTexture()) api.BindTexture(SHADER_SAMPLER0, params[kBaseTexture]->GetTextureValue()->GetTextureHandle());
}

}  // namespace p9::stdshaders
