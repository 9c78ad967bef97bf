// UnlitGeneric: base texture x $color, no lighting (also the error material's shader).
#include "materialsystem/itexture.h"
#include "stdshaders.h"
#include "unlitgeneric_ps20b.inc"

namespace p9::stdshaders {
namespace {

enum Param { kBaseTexture, kColor, kParamCount };
const ShaderParamInfo kParams[kParamCount] = {
    {"$basetexture", "base texture", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$color", "colour multiplied in", SHADER_PARAM_TYPE_COLOR, "[1 1 1]"},
};

class UnlitGenericShader final : public IShader {
 public:
  const char* GetName() const override { return "UnlitGeneric"; }
  int GetNumParams() const override { return kParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return kParams[index]; }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[kBaseTexture], group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    if (shadow != nullptr) {
      shadow->EnableTexture(SHADER_SAMPLER0, true);
      shadow->SetSamplerState(SHADER_SAMPLER0, SamplerState{});
      shadow->EnableSRGBRead(SHADER_SAMPLER0, true);  // sRGB base texture into the linear renderer (as envmap.cpp)
      shadow->VertexShaderVertexFormat(VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2));
      shadow->SetVertexShader("stdshaders_vs20", 0);
      shadow->SetPixelShader("unlitgeneric_ps20b", unlitgeneric_ps20b_Static_Index().GetIndex());
    } else {
      float color[4] = {1, 1, 1, 1};
      params[kColor]->GetVecValue(color, 3);
      dynamic->SetPixelShaderConstant(0, color, 1);
      const float output[4] = {static_cast<float>(context.output_mode), 0, 0, 0};
      dynamic->SetPixelShaderConstant(1, output, 1);
      if (params[kBaseTexture]->IsTexture()) dynamic->BindTexture(SHADER_SAMPLER0, params[kBaseTexture]->GetTextureValue()->GetTextureHandle());
      dynamic->SetVertexShaderIndex(0);
      dynamic->SetPixelShaderIndex(0);
    }
    context.draw();
  }
};

}  // namespace

IShader& UnlitGeneric() {
  static UnlitGenericShader shader;
  return shader;
}

}  // namespace p9::stdshaders
