// The reflection's shaping terms of LightmappedGeneric and VertexLitGeneric: which envmap mask a
// material uses and the constants of contrast, saturation and fresnel, each by the rule of Source
// SDK 2013's helpers (lightmappedgeneric_dx9_helper.cpp, vertexlitgeneric_dx9_helper.cpp),
// quirks included (docs/stdshaders.md "Envmap masks").
#include <array>

#include "envmap.h"
#include "materialsystem/itexture.h"

namespace p9::stdshaders {
namespace {

bool Flag(IMaterialVar* var) { return var->IsDefined() && var->GetIntValue() != 0; }

// The base alpha can only mask when there is a base texture with an alpha channel: both helpers
// clear MATERIAL_VAR_BASEALPHAENVMAPMASK otherwise ("No texture means no ... env mask in base
// alpha"; !IsTranslucent()).
bool BaseHasAlpha(IMaterialVar** params) {
  return params[kBaseTexture]->IsTexture() && params[kBaseTexture]->GetTextureValue()->IsTranslucent();
}

}  // namespace

EnvmapMaskCombos ResolveEnvmapMask(IMaterialVar** params, bool envmap, MaskRules rules) {
  EnvmapMaskCombos c;
  c.envmap = envmap;
  if (!envmap) return c;  // InitParams: no $envmap, no $envmapmask
  const bool bump = params[kBumpmap]->IsTexture();
  const bool mask = params[kEnvmapMask]->IsTexture();
  bool base_alpha = Flag(params[kBaseAlphaEnvmapMask]) && BaseHasAlpha(params);
  bool normal_alpha = Flag(params[kNormalMapAlphaEnvmapMask]) && bump;
  if (rules == MaskRules::kLightmappedGeneric) {
    // "if $bumpmap is defined, $envmapmask is undefined"; SKIP $BASEALPHAENVMAPMASK && $BUMPMAP.
    c.envmap_mask = mask && !bump;
    c.base_alpha = base_alpha && !bump;
    c.normal_alpha = normal_alpha;
    c.bump = bump;
  } else {
    // A normal map's alpha replaces the other masks; a normal map with $basealphaenvmapmask or
    // $envmapmask and without $normalmapalphaenvmapmask loses its $envmap ("Must use
    // $normalmapalphaenvmapmask to get specular").
    if (bump && !normal_alpha && (base_alpha || mask)) c.envmap = false;
    c.normal_alpha = normal_alpha;
    c.envmap_mask = mask && !bump;
    c.base_alpha = base_alpha && !normal_alpha && !bump;
    c.bump = bump;  // vertexlit_and_unlit_generic_bump: the reflection along the normal map's normal
  }
  // SKIP: $BASEALPHAENVMAPMASK && $ENVMAPMASK, the others as the SDK's combos: the SDK has no
  // precedence for a material with both (no such combo exists); here the texture mask wins.
  if (c.envmap_mask || c.normal_alpha) c.base_alpha = false;
  if (c.normal_alpha) c.envmap_mask = false;
  if (!c.envmap) c.envmap_mask = c.base_alpha = c.normal_alpha = c.bump = false;
  return c;
}

void LoadEnvmapMaskTextures(IMaterialVar** params, IShaderInit& init, const char* group) {
  if (params[kEnvmap]->IsDefined() && params[kEnvmapMask]->IsDefined()) init.LoadTexture(params[kEnvmapMask], group);
  if (params[kBumpmap]->IsDefined()) init.LoadBumpMap(params[kBumpmap], group);
}

void EnableMaskSamplers(IShaderShadow& shadow, const EnvmapMaskCombos& combos) {
  SamplerState linear;  // trilinear, wrap, read as stored (the mask and normal map are data, not colour)
  if (combos.envmap_mask) {
    shadow.EnableTexture(kEnvmapMaskSampler, true);
    shadow.SetSamplerState(kEnvmapMaskSampler, linear);
  }
  if (combos.normal_alpha || combos.bump) {
    shadow.EnableTexture(kBumpmapSampler, true);
    shadow.SetSamplerState(kBumpmapSampler, linear);
  }
}

bool SetEnvmapTermConstants(IMaterialVar** params, IShaderDynamicAPI& api, const EnvmapMaskCombos& combos, MaskRules rules) {
  std::array<float, 4> contrast{0, 0, 0, 0}, saturation{1, 1, 1, 1};
  params[kEnvmapContrast]->GetVecValue(contrast.data(), 3);
  params[kEnvmapSaturation]->GetVecValue(saturation.data(), 3);
  float fresnel = 1.0f;
  if (rules == MaskRules::kLightmappedGeneric) {
    // LightmappedGeneric's fast path: contrast and saturation reach the shader only when the
    // contrast is neither 0 nor 1 *and* the saturation is not 1, or when $fresnelreflection is
    // not 1; otherwise FASTPATHENVMAPCONTRAST makes the contrast 0 or (exactly 1) 1 and the
    // saturation 1 (lightmappedgeneric_dx9_helper.cpp, bUsingContrast / bUsingFresnel).
    fresnel = params[kFresnelReflection]->GetFloatValue();
    const float c = params[kEnvmapContrast]->GetFloatValue(), s = params[kEnvmapSaturation]->GetFloatValue();
    const bool slow = (c != 0.0f && c != 1.0f && s != 1.0f) || fresnel != 1.0f;
    if (!slow) {
      contrast.fill(c == 1.0f ? 1.0f : 0.0f);
      saturation.fill(1.0f);
      fresnel = 1.0f;
    }
  }
  const float fresnel_reg[4] = {0, 0, 1.0f - fresnel, fresnel};
  api.SetPixelShaderConstant(kFresnelPixelRegister, fresnel_reg, 1);
  api.SetPixelShaderConstant(kEnvmapContrastPixelRegister, contrast.data(), 1);
  api.SetPixelShaderConstant(kEnvmapSaturationPixelRegister, saturation.data(), 1);
  // Rows u' and v' of the mask transform (SetVertexShaderTextureTransform's two registers).
  const VarMatrix& m = params[kEnvmapMaskTransform]->GetMatrixValue();
  const float rows[8] = {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7]};
  api.SetVertexShaderConstant(kEnvmapMaskTransformVertexRegister, rows, 2);
  if (combos.envmap_mask) api.BindTexture(kEnvmapMaskSampler, params[kEnvmapMask]->GetTextureValue()->GetTextureHandle());
  if (combos.normal_alpha || combos.bump) api.BindTexture(kBumpmapSampler, params[kBumpmap]->GetTextureValue()->GetTextureHandle());
  bool identity = fresnel == 1.0f;
  for (int i = 0; i < 3; ++i) identity = identity && contrast[static_cast<std::size_t>(i)] == 0.0f && saturation[static_cast<std::size_t>(i)] == 1.0f;
  return identity;
}

}  // namespace p9::stdshaders
