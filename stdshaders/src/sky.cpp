// Sky: one face of the 2D skybox (Source's Sky shader, sky_dx9.cpp / sky_hdr_dx9.cpp). The texture
// times $color, unlit, with depth test and writes off ($ignorez, which Sky sets in
// SHADER_INIT_PARAMS). This renderer is HDR, so $hdrbasetexture (a float texture, read linear as
// sky_hdr_dx9 reads it) wins over $basetexture (sRGB, decoded on read as sky_dx9's
// EnableSRGBRead). $hdrcompressedtexture (RGBA8 with a shared exponent in alpha) is not decoded:
// such a face draws its $basetexture (docs/stdshaders.md). Same programs as UnlitGeneric.
#include "materialsystem/itexture.h"
#include "stdshaders.h"
#include "unlitgeneric_ps20b.inc"

namespace p9::stdshaders {
namespace {

enum Param { kBaseTexture, kHdrBaseTexture, kHdrCompressedTexture, kColor, kParamCount };
const ShaderParamInfo kParams[kParamCount] = {
    {"$basetexture", "the face's LDR (sRGB) texture", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$hdrbasetexture", "the face's float texture, used when set", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$hdrcompressedtexture", "RGBA8 HDR texture (not decoded here)", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$color", "colour multiplied in", SHADER_PARAM_TYPE_COLOR, "[1 1 1]"},
};

class SkyShader final : public IShader {
 public:
  const char* GetName() const override { return "Sky"; }
  int GetNumParams() const override { return kParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return kParams[index]; }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[Texture(params)], group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    const Param texture = Texture(params);
    if (shadow != nullptr) {
      shadow->EnableDepthTest(false);  // $ignorez
      shadow->EnableDepthWrites(false);
      shadow->EnableCulling(false);
      shadow->EnableTexture(SHADER_SAMPLER0, true);
      SamplerState clamp;  // the faces meet at their edges: no wrap-around filtering
      clamp.address_u = clamp.address_v = TextureAddress::kClamp;
      shadow->SetSamplerState(SHADER_SAMPLER0, clamp);
      shadow->EnableSRGBRead(SHADER_SAMPLER0, texture == kBaseTexture);
      shadow->VertexShaderVertexFormat(VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2));
      shadow->SetVertexShader("stdshaders_vs20", 0);
      shadow->SetPixelShader("unlitgeneric_ps20b", unlitgeneric_ps20b_Static_Index().GetIndex());
    } else {
      float color[4] = {1, 1, 1, 1};
      params[kColor]->GetVecValue(color, 3);
      dynamic->SetPixelShaderConstant(0, color, 1);
      const float output[4] = {static_cast<float>(context.output_mode), 0, 0, 0};
      dynamic->SetPixelShaderConstant(1, output, 1);
      if (params[texture]->IsTexture()) dynamic->BindTexture(SHADER_SAMPLER0, params[texture]->GetTextureValue()->GetTextureHandle());
      dynamic->SetVertexShaderIndex(0);
      dynamic->SetPixelShaderIndex(0);
    }
    context.draw();
  }

 private:
  static Param Texture(IMaterialVar** params) { return params[kHdrBaseTexture]->IsDefined() ? kHdrBaseTexture : kBaseTexture; }
};

}  // namespace

IShader& Sky() {
  static SkyShader shader;
  return shader;
}

}  // namespace p9::stdshaders
