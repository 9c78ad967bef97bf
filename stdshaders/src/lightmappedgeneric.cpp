// LightmappedGeneric: brushes. The cubemap and its parallax data come from the (patched) material:
// chosen at shadow time (MODE static combo, ps_2_b when the mode fits it, ps_3_0 otherwise, loop
// bounds specialised to the geometry texture) and written by a static command buffer rebuilt only
// when a material var changes, as Source's shaders keep theirs in CBasePerMaterialContextData.
#include "envmap.h"
#include "lightmappedgeneric_ps20b.inc"
#include "lightmappedgeneric_ps30.inc"
#include "materialsystem/itexture.h"
#include "materialsystem/textureflags.h"
#include "shaderapi/commandbuffer.h"
#include "stdshaders.h"

namespace p9::stdshaders {
namespace {

class ContextData final : public CBasePerMaterialContextData {
 public:
  CCommandBufferBuilder static_commands;
  bool ps30 = false;  // which program the snapshot chose, for the dynamic index
};

bool UsesPs30(int mode) { return mode >= static_cast<int>(ParallaxMode::kConvex); }

class LightmappedGenericShader final : public IShader {
 public:
  const char* GetName() const override { return "LightmappedGeneric"; }
  int GetNumParams() const override { return kEnvmapParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return EnvmapParamInfo(index); }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[kBaseTexture], group);
    init->LoadCubeMap(params[kEnvmap], static_cast<int>(TEXTUREFLAGS_PARALLAX_CUBEMAP));
    LoadEnvmapMaskTextures(params, *init, group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    if (shadow != nullptr)
      Shadow(params, *shadow);
    else
      Dynamic(params, *dynamic, context);
    context.draw();
  }

 private:
  static void Shadow(IMaterialVar** params, IShaderShadow& shadow) {
    const bool envmap = params[kEnvmap]->IsTexture();
    if (IsBlended(params, envmap)) return BlendShadow(params, shadow, params[kBlendPs30]->GetIntValue() != 0);
    const EnvmapParallaxData data = envmap ? BrushEnvmapParallax(params) : EnvmapParallaxData{};
    const bool ps30 = UsesPs30(data.mode);
    const EnvmapMaskCombos masks = ResolveEnvmapMask(params, envmap, MaskRules::kLightmappedGeneric);
    EnableSamplers(shadow, envmap, ps30);
    EnableLightmapSampler(shadow);
    EnableMaskSamplers(shadow, masks);
    // The lightmap coordinate (texcoord 1) is not required: a mesh without one is drawn lit per
    // pixel, since only the world's meshes, which carry it, come with a lightmap page. Nor is the
    // tangent: only a bumped material reads it, and every world mesh carries one.
    shadow.VertexShaderVertexFormat(kStdVertexFormat);
    shadow.SetVertexShader(ps30 ? "lightmappedgeneric_vs30" : "lightmappedgeneric_vs20", 0);
    if (ps30) {
      lightmappedgeneric_ps30_Static_Index index;
      index.SetENVMAP(envmap ? 1 : 0);
      index.SetMODE(data.mode);
      index.SetENVMAPMASK(masks.envmap_mask ? 1 : 0);
      index.SetBASEALPHAENVMAPMASK(masks.base_alpha ? 1 : 0);
      index.SetNORMALMAPALPHAENVMAPMASK(masks.normal_alpha ? 1 : 0);
      index.SetBUMPMAP(masks.bump ? 1 : 0);
      shadow.SetPixelShader("lightmappedgeneric_ps30", index.GetIndex());
      const ITexture* geometry = GetCubemapInterface(params[kEnvmap]->GetTextureValue())->GetGeometryTexture();
      const CubemapParallaxParams& sample = GetCubemapInterface(params[kEnvmap]->GetTextureValue())->GetParallaxParams();
      shadow.SetPixelShaderSpecialization(
          LoopBoundConstants(geometry != nullptr ? geometry->GetActualWidth() : 1, data.mode, sample.geometry_count, sample.hull_count));
    } else {
      lightmappedgeneric_ps20b_Static_Index index;
      index.SetENVMAP(envmap ? 1 : 0);
      index.SetMODE(data.mode);
      index.SetENVMAPMASK(masks.envmap_mask ? 1 : 0);
      index.SetBASEALPHAENVMAPMASK(masks.base_alpha ? 1 : 0);
      index.SetNORMALMAPALPHAENVMAPMASK(masks.normal_alpha ? 1 : 0);
      index.SetBUMPMAP(masks.bump ? 1 : 0);
      shadow.SetPixelShader("lightmappedgeneric_ps20b", index.GetIndex());
    }
  }

  // The dynamic combos: LIGHTMAP and FASTPATH, in the program the snapshot chose.
  static int PixelIndex(bool ps30, bool baked, bool fast) {
    if (ps30) {
      lightmappedgeneric_ps30_Dynamic_Index index;
      index.SetLIGHTMAP(baked ? 1 : 0);
      index.SetFASTPATH(fast ? 1 : 0);
      return index.GetIndex();
    }
    lightmappedgeneric_ps20b_Dynamic_Index index;
    index.SetLIGHTMAP(baked ? 1 : 0);
    index.SetFASTPATH(fast ? 1 : 0);
    return index.GetIndex();
  }

  static void Dynamic(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context) {
    if (IsBlended(params, params[kEnvmap]->IsTexture())) return BlendDynamic(params, api, context, params[kBlendPs30]->GetIntValue() != 0);
    auto& slot = *context.context_data;
    if (slot == nullptr) slot = std::make_unique<ContextData>();
    auto& data = static_cast<ContextData&>(*slot);
    if (data.m_bMaterialVarsChanged) {  // the static command buffer: the cubemap and its parallax registers
      data.static_commands.Reset();
      data.ps30 = false;
      if (params[kEnvmap]->IsTexture()) {
        const EnvmapParallaxData parallax = BrushEnvmapParallax(params);
        data.ps30 = UsesPs30(parallax.mode);
        data.static_commands.SetPixelShaderConstant(kEnvmapParallaxFirstRegister, parallax.registers.data(), kEnvmapParallaxRegisterCount);
        data.static_commands.BindTexture(kEnvmapSampler, params[kEnvmap]->GetTextureValue()->GetTextureHandle());
        if (parallax.geometry != INVALID_SHADERAPI_TEXTURE_HANDLE) data.static_commands.BindTexture(kGeometrySampler, parallax.geometry);
      }
      data.static_commands.End();
      data.m_bMaterialVarsChanged = false;
    }
    // A malformed buffer is reported by the device, which then skips the next draw: this pass's,
    // which the shader still issues so the skip lands on it. Nothing is left for the shader to do.
    static_cast<void>(api.ExecuteCommandBuffer(data.static_commands.Buffer()));
    SetCommonPixelConstants(params, api, context);
    const bool fast = SetEnvmapTermConstants(params, api, ResolveEnvmapMask(params, params[kEnvmap]->IsTexture(), MaskRules::kLightmappedGeneric),
                                             MaskRules::kLightmappedGeneric);
    api.SetVertexShaderIndex(0);
    const bool baked = context.instance != nullptr && context.instance->lightmap != INVALID_SHADERAPI_TEXTURE_HANDLE;
    api.SetPixelShaderIndex(PixelIndex(data.ps30, baked, fast));
    if (baked) {
      api.BindTexture(kLightmapSampler, context.instance->lightmap);
    } else if (context.instance != nullptr) {  // the world's lights, through the same commands models use
      static_cast<void>(api.ExecuteInstanceCommandBuffer(InstanceCommandBuffer(data.ps30 ? InstanceCommands::kLighting30 : InstanceCommands::kLighting), *context.instance));  // as above
    }
  }
};

}  // namespace

IShader& LightmappedGeneric() {
  static LightmappedGenericShader shader;
  return shader;
}

}  // namespace p9::stdshaders
