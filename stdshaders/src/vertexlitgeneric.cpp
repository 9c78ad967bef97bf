// VertexLitGeneric: models. Each instance brings its own cubemap (CBICMD_BIND_ENV_CUBEMAP_TEXTURE)
// and parallax data (SET_ENV_CUBEMAP_PARALLAX, registered by this library), so the correction mode
// is a dynamic combo and the loop bounds come from the scene's geometry width ($p9_geometrywidth).
#include "envmap.h"
#include "materialsystem/itexture.h"
#include "shaderapi/commandbuffer.h"
#include "stdshaders.h"
#include "vertexlitgeneric_ps30.inc"

namespace p9::stdshaders {
namespace {

class VertexLitGenericShader final : public IShader {
 public:
  const char* GetName() const override { return "VertexLitGeneric"; }
  int GetNumParams() const override { return kEnvmapParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return EnvmapParamInfo(index); }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[kBaseTexture], group);
    init->LoadCubeMap(params[kEnvmap]);  // "env_cubemap" stays a name: the instance's cubemap is used
    LoadEnvmapMaskTextures(params, *init, group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    const bool named = params[kEnvmap]->IsDefined() && *params[kEnvmap]->GetStringValue() != '\0';
    const EnvmapMaskCombos masks = ResolveEnvmapMask(params, named, MaskRules::kVertexLitGeneric);
    const bool envmap = masks.envmap;  // the helper drops $envmap for a mask a normal map excludes
    if (IsBlended(params, envmap)) {  // models are ps_3_0 already
      if (shadow != nullptr) BlendShadow(params, *shadow, true);
      else BlendDynamic(params, *dynamic, context, true);
    } else if (shadow != nullptr) {
      EnableSamplers(*shadow, envmap, envmap);
      EnableMaskSamplers(*shadow, masks);
      shadow->VertexShaderVertexFormat(kStdVertexFormat);
      shadow->SetVertexShader("stdshaders_vs30", 0);
      vertexlitgeneric_ps30_Static_Index index;
      index.SetENVMAP(envmap ? 1 : 0);
      index.SetENVMAPMASK(masks.envmap_mask ? 1 : 0);
      index.SetBASEALPHAENVMAPMASK(masks.base_alpha ? 1 : 0);
      index.SetNORMALMAPALPHAENVMAPMASK(masks.normal_alpha ? 1 : 0);
      index.SetBUMPMAP(masks.bump ? 1 : 0);
      shadow->SetPixelShader("vertexlitgeneric_ps30", index.GetIndex());
      shadow->SetPixelShaderSpecialization(LoopBoundConstants(params[kGeometryWidth]->GetIntValue()));
    } else {
      Dynamic(params, *dynamic, context, masks);
    }
    context.draw();
  }

 private:
  static void Dynamic(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context, const EnvmapMaskCombos& masks) {
    const bool envmap = masks.envmap;
    SetCommonPixelConstants(params, api, context);
    static_cast<void>(SetEnvmapTermConstants(params, api, masks, MaskRules::kVertexLitGeneric));  // VertexLitGeneric has no fast path
    api.SetVertexShaderIndex(0);
    api.SetPixelShaderIndex(0);
    if (context.instance == nullptr) {  // drawn without an instance: a fixed cubemap at most, uncorrected
      if (envmap && params[kEnvmap]->IsTexture()) api.BindTexture(kEnvmapSampler, params[kEnvmap]->GetTextureValue()->GetTextureHandle());
      return;
    }
    // A malformed buffer is reported by the device, which then skips the next draw: this pass's,
    // which the shader still issues so the skip lands on it. Nothing is left for the shader to do.
    static_cast<void>(api.ExecuteInstanceCommandBuffer(InstanceCommandBuffer(envmap ? InstanceCommands::kModelEnvmap : InstanceCommands::kModel),
                                                       *context.instance));
  }
};

}  // namespace

IShader& VertexLitGeneric() {
  static VertexLitGenericShader shader;
  return shader;
}

}  // namespace p9::stdshaders
