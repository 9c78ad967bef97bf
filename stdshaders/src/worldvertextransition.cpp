// WorldVertexTransition: blended displacements (Source SDK 2013 worldvertextransition.cpp, which
// draws through lightmappedgeneric_dx9_helper with $basetexture2 set). LightmappedGeneric's
// parameters and terms (envmap.h: the corrected reflection, masks, fresnel, lightmap) plus
// $basetexture2, $bumpmap2, $envmapmask2 and $blendmodulatetexture, blended by the vertex colour's
// alpha (the world stream's displacement blend, WorldVertex::alpha). docs/stdshaders.md has the
// combos, slots and the SDK's formulas.
#include "envmap.h"
#include "materialsystem/itexture.h"
#include "materialsystem/textureflags.h"
#include "shaderapi/commandbuffer.h"
#include "stdshaders.h"
#include "worldvertextransition_ps20b.inc"
#include "worldvertextransition_ps30.inc"

namespace p9::stdshaders {
namespace {

// After LightmappedGeneric's parameters (envmap.h), so its helpers read the same indices.
constexpr int kBaseTexture2 = kEnvmapParamCount;
constexpr int kBumpmap2 = kEnvmapParamCount + 1;
constexpr int kEnvmapMask2 = kEnvmapParamCount + 2;  // the SDK's helper loads it and no combo reads it (BUMPMAP2 takes its sampler)
constexpr int kBlendModulateTexture = kEnvmapParamCount + 3;
constexpr int kWvtParamCount = kEnvmapParamCount + 4;

const ShaderParamInfo kWvtParams[kWvtParamCount - kEnvmapParamCount] = {
    {"$basetexture2", "the texture at vertex alpha 255", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$bumpmap2", "the normal map at vertex alpha 255 (with $bumpmap)", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$envmapmask2", "loaded and unused, as the SDK's DX9 shader", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$blendmodulatetexture", "reshapes the blend: smoothstep(g - r, g + r, alpha)", SHADER_PARAM_TYPE_TEXTURE, ""},
};

// $basetexture2 at s7 (sRGB like the base), $bumpmap2 at s10 (Source: s5, the geometry texture
// here), $blendmodulatetexture at s3 (Source's).
constexpr Sampler_t kBaseTexture2Sampler = SHADER_SAMPLER7;
constexpr Sampler_t kBumpmap2Sampler = SHADER_SAMPLER10;
constexpr Sampler_t kBlendModulateSampler = SHADER_SAMPLER3;

class ContextData final : public CBasePerMaterialContextData {
 public:
  CCommandBufferBuilder static_commands;
  bool ps30 = false;
};

struct WvtCombos {
  bool bump2 = false;
  bool modulate = false;
};

WvtCombos ResolveWvt(IMaterialVar** params, const EnvmapMaskCombos& masks) {
  // SKIP: !$BUMPMAP && $BUMPMAP2 (the SDK's); modulation only with $basetexture2, which
  // FANCY_BLENDING needs as well.
  return {masks.bump && params[kBumpmap2]->IsTexture(), params[kBlendModulateTexture]->IsTexture() && params[kBaseTexture2]->IsTexture()};
}

bool UsesPs30(int mode) { return mode >= static_cast<int>(ParallaxMode::kConvex); }

// The world's vertex stream, with its colour: the blend in the alpha.
constexpr VertexFormat_t kWvtVertexFormat = kStdVertexFormat | VERTEX_COLOR;

void EnableWvtSamplers(IShaderShadow& shadow, const WvtCombos& wvt) {
  SamplerState linear;
  shadow.EnableTexture(kBaseTexture2Sampler, true);
  shadow.SetSamplerState(kBaseTexture2Sampler, linear);
  shadow.EnableSRGBRead(kBaseTexture2Sampler, true);  // colour, as $basetexture (EnableSamplers)
  if (wvt.bump2) shadow.EnableTexture(kBumpmap2Sampler, true), shadow.SetSamplerState(kBumpmap2Sampler, linear);
  if (wvt.modulate) shadow.EnableTexture(kBlendModulateSampler, true), shadow.SetSamplerState(kBlendModulateSampler, linear);
}

template <typename Index>
void SetStaticCombos(Index& index, bool envmap, int mode, const EnvmapMaskCombos& masks, const WvtCombos& wvt) {
  index.SetENVMAP(envmap ? 1 : 0);
  index.SetMODE(mode);
  index.SetENVMAPMASK(masks.envmap_mask ? 1 : 0);
  index.SetBASEALPHAENVMAPMASK(masks.base_alpha ? 1 : 0);
  index.SetNORMALMAPALPHAENVMAPMASK(masks.normal_alpha ? 1 : 0);
  index.SetBUMPMAP(masks.bump ? 1 : 0);
  index.SetBUMPMAP2(wvt.bump2 ? 1 : 0);
  index.SetBLENDMODULATETEXTURE(wvt.modulate ? 1 : 0);
}

class WorldVertexTransitionShader final : public IShader {
 public:
  const char* GetName() const override { return "WorldVertexTransition"; }
  int GetNumParams() const override { return kWvtParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override {
    return index < kEnvmapParamCount ? EnvmapParamInfo(index) : kWvtParams[index - kEnvmapParamCount];
  }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[kBaseTexture], group);
    init->LoadTexture(params[kBaseTexture2], group);
    init->LoadCubeMap(params[kEnvmap], static_cast<int>(TEXTUREFLAGS_PARALLAX_CUBEMAP));
    LoadEnvmapMaskTextures(params, *init, group);
    if (params[kBumpmap2]->IsDefined()) init->LoadBumpMap(params[kBumpmap2], group);
    // lightmappedgeneric_dx9_helper: "if ( params[info.m_nBaseTexture2]->IsDefined() ) ... LoadTexture( info.m_nEnvmapMask2 )".
    if (params[kEnvmap]->IsDefined() && params[kEnvmapMask2]->IsDefined()) init->LoadTexture(params[kEnvmapMask2], group);
    if (params[kBlendModulateTexture]->IsDefined()) init->LoadTexture(params[kBlendModulateTexture], group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    if (shadow != nullptr)
      Shadow(params, *shadow);
    else
      Dynamic(params, *dynamic, context);
    context.draw();
  }

 private:
  // One sample per pixel even under --blend: the blended programs have no second base texture
  // (docs/stdshaders.md, "WorldVertexTransition").
  static void Shadow(IMaterialVar** params, IShaderShadow& shadow) {
    const bool envmap = params[kEnvmap]->IsTexture();
    const EnvmapParallaxData data = envmap ? BrushEnvmapParallax(params) : EnvmapParallaxData{};
    const bool ps30 = UsesPs30(data.mode);
    const EnvmapMaskCombos masks = ResolveEnvmapMask(params, envmap, MaskRules::kLightmappedGeneric);
    const WvtCombos wvt = ResolveWvt(params, masks);
    EnableSamplers(shadow, envmap, ps30);
    EnableLightmapSampler(shadow);
    EnableMaskSamplers(shadow, masks);
    EnableWvtSamplers(shadow, wvt);
    shadow.VertexShaderVertexFormat(kWvtVertexFormat);
    shadow.SetVertexShader(ps30 ? "worldvertextransition_vs30" : "worldvertextransition_vs20", 0);
    if (ps30) {
      worldvertextransition_ps30_Static_Index index;
      SetStaticCombos(index, envmap, data.mode, masks, wvt);
      shadow.SetPixelShader("worldvertextransition_ps30", index.GetIndex());
      const ICubemapTexture* cubemap = GetCubemapInterface(params[kEnvmap]->GetTextureValue());
      const ITexture* geometry = cubemap->GetGeometryTexture();
      const CubemapParallaxParams& sample = cubemap->GetParallaxParams();
      shadow.SetPixelShaderSpecialization(
          LoopBoundConstants(geometry != nullptr ? geometry->GetActualWidth() : 1, data.mode, sample.geometry_count, sample.hull_count));
    } else {
      worldvertextransition_ps20b_Static_Index index;
      SetStaticCombos(index, envmap, data.mode, masks, wvt);
      shadow.SetPixelShader("worldvertextransition_ps20b", index.GetIndex());
    }
  }

  static int PixelIndex(bool ps30, bool baked) {
    if (ps30) {
      worldvertextransition_ps30_Dynamic_Index index;
      index.SetLIGHTMAP(baked ? 1 : 0);
      return index.GetIndex();
    }
    worldvertextransition_ps20b_Dynamic_Index index;
    index.SetLIGHTMAP(baked ? 1 : 0);
    return index.GetIndex();
  }

  static void Dynamic(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context) {
    auto& slot = *context.context_data;
    if (slot == nullptr) slot = std::make_unique<ContextData>();
    auto& data = static_cast<ContextData&>(*slot);
    const EnvmapMaskCombos masks = ResolveEnvmapMask(params, params[kEnvmap]->IsTexture(), MaskRules::kLightmappedGeneric);
    if (data.m_bMaterialVarsChanged) {  // the cubemap, its parallax registers and the second textures
      data.static_commands.Reset();
      data.ps30 = false;
      if (params[kEnvmap]->IsTexture()) {
        const EnvmapParallaxData parallax = BrushEnvmapParallax(params);
        data.ps30 = UsesPs30(parallax.mode);
        data.static_commands.SetPixelShaderConstant(kEnvmapParallaxFirstRegister, parallax.registers.data(), kEnvmapParallaxRegisterCount);
        data.static_commands.BindTexture(kEnvmapSampler, params[kEnvmap]->GetTextureValue()->GetTextureHandle());
        if (parallax.geometry != INVALID_SHADERAPI_TEXTURE_HANDLE) data.static_commands.BindTexture(kGeometrySampler, parallax.geometry);
      }
      const WvtCombos wvt = ResolveWvt(params, masks);
      // Without $basetexture2 the SDK draws LightmappedGeneric's BASETEXTURE2 0 combo: the blend
      // of $basetexture with itself is that.
      const int second = params[kBaseTexture2]->IsTexture() ? kBaseTexture2 : kBaseTexture;
      if (params[second]->IsTexture())
        data.static_commands.BindTexture(kBaseTexture2Sampler, params[second]->GetTextureValue()->GetTextureHandle());
      if (wvt.bump2) data.static_commands.BindTexture(kBumpmap2Sampler, params[kBumpmap2]->GetTextureValue()->GetTextureHandle());
      if (wvt.modulate)
        data.static_commands.BindTexture(kBlendModulateSampler, params[kBlendModulateTexture]->GetTextureValue()->GetTextureHandle());
      data.static_commands.End();
      data.m_bMaterialVarsChanged = false;
    }
    // A malformed buffer is reported by the device, which then skips this pass's draw.
    static_cast<void>(api.ExecuteCommandBuffer(data.static_commands.Buffer()));
    SetCommonPixelConstants(params, api, context);
    SetEnvmapTermConstants(params, api, masks, MaskRules::kLightmappedGeneric);
    api.SetVertexShaderIndex(0);
    const bool baked = context.instance != nullptr && context.instance->lightmap != INVALID_SHADERAPI_TEXTURE_HANDLE;
    api.SetPixelShaderIndex(PixelIndex(data.ps30, baked));
    if (baked) {
      api.BindTexture(kLightmapSampler, context.instance->lightmap);
    } else if (context.instance != nullptr) {  // the world's lights, as LightmappedGeneric
      static_cast<void>(api.ExecuteInstanceCommandBuffer(InstanceCommandBuffer(data.ps30 ? InstanceCommands::kLighting30 : InstanceCommands::kLighting), *context.instance));  // as above
    }
  }
};

}  // namespace

IShader& WorldVertexTransition() {
  static WorldVertexTransitionShader shader;
  return shader;
}

}  // namespace p9::stdshaders
