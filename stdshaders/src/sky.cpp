// Sky: one face of the 2D skybox (Source's Sky shader: sky_hdr_dx9.cpp on HDR hardware, which this
// renderer is, falling back to sky_dx9.cpp when the material has no HDR texture). The texture times
// $color, unlit, with depth test and writes off ($ignorez, which both set in SHADER_INIT_PARAMS).
// The texture, in sky_hdr_dx9's order: $hdrcompressedtexture (RGBA8 "RGBS", rgb * a * 8, no sRGB
// decode: sky_hdr_compressed_ps20b), else $hdrbasetexture, else $basetexture (both decoded from
// sRGB unless float, as sky_dx9 and sky_hdr_dx9 read them, with UnlitGeneric's programs).
#include <algorithm>

#include "materialsystem/itexture.h"
#include "stdshaders.h"
#include "sky_hdr_compressed_ps20b.inc"
#include "unlitgeneric_ps20b.inc"

namespace p9::stdshaders {
namespace {

enum Param { kBaseTexture, kHdrBaseTexture, kHdrCompressedTexture, kColor, kParamCount };
const ShaderParamInfo kParams[kParamCount] = {
    {"$basetexture", "the face's LDR (sRGB) texture", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$hdrbasetexture", "the face's float texture, used when set", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$hdrcompressedtexture", "RGBA8 HDR texture, rgb * alpha * 8 (used first when set)", SHADER_PARAM_TYPE_TEXTURE, ""},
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
    const bool compressed = texture == kHdrCompressedTexture;
    if (shadow != nullptr) {
      shadow->EnableDepthTest(false);  // $ignorez
      shadow->EnableDepthWrites(false);
      shadow->EnableCulling(false);
      shadow->EnableTexture(SHADER_SAMPLER0, true);
      SamplerState sampler;  // the faces meet at their edges: no wrap-around filtering
      sampler.address_u = sampler.address_v = TextureAddress::kClamp;
      if (compressed) sampler.min_filter = sampler.mag_filter = TextureFilter::kPoint, sampler.mip_filter = TextureFilter::kNone;
      shadow->SetSamplerState(SHADER_SAMPLER0, sampler);
      shadow->EnableSRGBRead(SHADER_SAMPLER0, !compressed);  // float textures are not decoded either way
      shadow->VertexShaderVertexFormat(VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2));
      shadow->SetVertexShader("stdshaders_vs20", 0);
      if (compressed)
        shadow->SetPixelShader("sky_hdr_compressed_ps20b", sky_hdr_compressed_ps20b_Static_Index().GetIndex());
      else
        shadow->SetPixelShader("unlitgeneric_ps20b", unlitgeneric_ps20b_Static_Index().GetIndex());
    } else {
      float color[4] = {1, 1, 1, 1};
      params[kColor]->GetVecValue(color, 3);
      ITexture* bound = params[texture]->IsTexture() ? params[texture]->GetTextureValue() : nullptr;
      if (compressed) {
        for (int i = 0; i < 3; ++i) color[i] *= 8.0f;  // sky_hdr_dx9: c0 *= 8
        const float w = bound != nullptr ? static_cast<float>(std::max(1, bound->GetActualWidth())) : 1.0f;
        const float h = bound != nullptr ? static_cast<float>(std::max(1, bound->GetActualHeight())) : 1.0f;
        const float size[4] = {w, h, 1.0f / w, 1.0f / h};
        dynamic->SetPixelShaderConstant(2, size, 1);
      }
      dynamic->SetPixelShaderConstant(0, color, 1);
      const float output[4] = {static_cast<float>(context.output_mode), 0, 0, 0};
      dynamic->SetPixelShaderConstant(1, output, 1);
      if (bound != nullptr) dynamic->BindTexture(SHADER_SAMPLER0, bound->GetTextureHandle());
      dynamic->SetVertexShaderIndex(0);
      dynamic->SetPixelShaderIndex(0);
    }
    context.draw();
  }

 private:
  static Param Texture(IMaterialVar** params) {
    if (params[kHdrCompressedTexture]->IsDefined()) return kHdrCompressedTexture;
    return params[kHdrBaseTexture]->IsDefined() ? kHdrBaseTexture : kBaseTexture;
  }
};

}  // namespace

IShader& Sky() {
  static SkyShader shader;
  return shader;
}

}  // namespace p9::stdshaders
