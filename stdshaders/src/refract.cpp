// Refract (Source: refract_dx9.cpp) without the refraction: the frame behind the surface is not
// copied (no _rt_FullFrameFB), so the surface draws its $basetexture (or white) times $refracttint,
// opaque, and each material warns once, when it is initialised, that it is drawn in part.
#include "materialsystem/itexture.h"
#include "refract_ps20b.inc"
#include "stdshaders.h"

namespace p9::stdshaders {
namespace {

enum Param { kBaseTexture, kRefractTint, kParamCount };
const ShaderParamInfo kParams[kParamCount] = {
    {"$basetexture", "base texture (drawn instead of the refracted frame)", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$refracttint", "refraction tint", SHADER_PARAM_TYPE_COLOR, "[1 1 1]"},
};

class RefractShader final : public IShader {
 public:
  const char* GetName() const override { return "Refract"; }
  int GetNumParams() const override { return kParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return kParams[index]; }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* material, const char* group) override {
    if (params[kBaseTexture]->IsDefined()) init->LoadTexture(params[kBaseTexture], group);
    init->Warning("material '" + std::string(material) + "': Refract draws its $basetexture x $refracttint; the refraction of the frame behind it is not drawn");
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    const bool base = params[kBaseTexture]->IsTexture();
    if (shadow != nullptr) {
      shadow->EnableTexture(SHADER_SAMPLER0, base);
      shadow->SetSamplerState(SHADER_SAMPLER0, SamplerState{});
      shadow->EnableSRGBRead(SHADER_SAMPLER0, true);  // an sRGB base into the linear renderer, as UnlitGeneric
      shadow->VertexShaderVertexFormat(VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2));
      shadow->SetVertexShader("stdshaders_vs20", 0);
      refract_ps20b_Static_Index index;
      index.SetBASETEXTURE(base ? 1 : 0);
      shadow->SetPixelShader("refract_ps20b", index.GetIndex());
    } else {
      float tint[4] = {1, 1, 1, 1};
      params[kRefractTint]->GetVecValue(tint, 3);
      dynamic->SetPixelShaderConstant(0, tint, 1);
      const float output[4] = {static_cast<float>(context.output_mode), 0, 0, 0};
      dynamic->SetPixelShaderConstant(1, output, 1);
      if (base) dynamic->BindTexture(SHADER_SAMPLER0, params[kBaseTexture]->GetTextureValue()->GetTextureHandle());
      dynamic->SetVertexShaderIndex(0);
      dynamic->SetPixelShaderIndex(0);
    }
    context.draw();
  }
};

}  // namespace

IShader& Refract() {
  static RefractShader shader;
  return shader;
}

}  // namespace p9::stdshaders
