// What LightmappedGeneric and VertexLitGeneric share: their parameters, the cubemap's parallax
// data for brushes, sampler states, the pixel constants and the loop bounds.
#pragma once

#include <vector>

#include "materialsystem/ishader.h"
#include "stdshaders/envmapparallax.h"

namespace p9::stdshaders {

enum EnvmapParam {
  kBaseTexture,
  kEnvmap,
  kEnvmapTint,
  kEnvmapParallax,
  kEnvmapParallaxObb1,
  kEnvmapParallaxObb2,
  kEnvmapParallaxObb3,
  kEnvmapOrigin,
  kGeometryWidth,  // parallax9: the scene's geometry texture width, for model shaders' loop bounds
  kBlend,          // parallax9: samples per pixel (--blend K); 0 or 1 draws one sample, as Source
  kBlendPs30,      // parallax9: 1 when a blended draw of the material needs ps_3_0
  kBlendPlanes,    // parallax9: blended ps_3_0 loop bounds (the material's draws' largest counts)
  kBlendTriangles,
  // The reflection's shaping terms (docs/stdshaders.md "Envmap masks"; Source SDK 2013's
  // lightmappedgeneric_dx9_helper.cpp and vertexlitgeneric_dx9_helper.cpp).
  kEnvmapMask,
  kEnvmapMaskTransform,  // LightmappedGeneric only: VertexLitGeneric reads the mask at the base uv
  kBaseAlphaEnvmapMask,
  kNormalMapAlphaEnvmapMask,
  kBumpmap,
  kEnvmapContrast,
  kEnvmapSaturation,
  kFresnelReflection,  // LightmappedGeneric only
  kEnvmapParamCount
};
const ShaderParamInfo& EnvmapParamInfo(int index);

inline constexpr VertexFormat_t kStdVertexFormat = VERTEX_POSITION | VERTEX_NORMAL | VERTEX_TEXCOORD_SIZE(0, 2);
inline constexpr Sampler_t kEnvmapSampler = SHADER_SAMPLER2;
inline constexpr Sampler_t kGeometrySampler = SHADER_SAMPLER5;
// Source binds $bumpmap at s4 (both shaders) and $envmapmask at s5 (LightmappedGeneric) or s4
// (VertexLitGeneric); s5 is the geometry texture here, so the mask has s9 in both.
inline constexpr Sampler_t kBumpmapSampler = SHADER_SAMPLER4;
inline constexpr Sampler_t kEnvmapMaskSampler = SHADER_SAMPLER9;
// Pixel registers of the reflection terms (shaders/common/ps_constants.inc): c4 fresnel as the
// SDK's (0, 0, 1 - F, F), c19 $envmapcontrast, c20 $envmapsaturation; vertex c52-c53 the
// $envmapmasktransform rows (Source's VERTEX_SHADER_SHADER_SPECIFIC_CONST_4).
inline constexpr int kFresnelPixelRegister = 4;
inline constexpr int kEnvmapContrastPixelRegister = 19;
inline constexpr int kEnvmapSaturationPixelRegister = 20;
inline constexpr int kEnvmapMaskTransformVertexRegister = 52;

// A brush material's cubemap data: from the cubemap texture's ICubemapTexture when map load gave
// it data (the compile step's VPD, a BSP's patched keys), else the material's VDC or Mapbase keys as ReadEnvmapParallaxKeys
// reads them ($envmapparallaxobb1..3 and $envmaporigin defined and valid, $envmapparallax not 0:
// the OBB mode), else none.
EnvmapParallaxData BrushEnvmapParallax(IMaterialVar** params);

// Loop bounds (SPIR-V constant ids 1 and 2) for a geometry texture `width` texels wide.
// The ps_3_0 loop bounds (spec constants 1 = planes, 2 = triangles): the sample's own count when
// known (`count` > 0, for `mode`), else what a row of `geometry_width` texels can hold; always
// within the validated maxima.
std::vector<SpecConstant> LoopBoundConstants(int geometry_width, int mode = 0, int count = 0, int hull_count = 0);

// Samplers: base (trilinear, wrap), cube (trilinear, clamp), geometry (point, clamp, no mips).
void EnableSamplers(IShaderShadow& shadow, bool envmap, bool geometry);
// Source: SHADER_SAMPLER1, TEXTURE_LIGHTMAP; a page of charts, so bilinear, clamped and no mips.
inline constexpr Sampler_t kLightmapSampler = SHADER_SAMPLER1;
void EnableLightmapSampler(IShaderShadow& shadow);

// Blending (docs/blending.md): whether the material draws blended (kBlend >= 2 and a cubemap),
// its shadow state (the blend programs, a cube sampler per slot), and its dynamic step (the
// instance's SET_ENV_CUBEMAP_BLEND, which needs an instance carrying EnvmapBlendData).
bool IsBlended(IMaterialVar** params, bool envmap);
void BlendShadow(IMaterialVar** params, IShaderShadow& shadow, bool ps30);
void BlendDynamic(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context, bool ps30);

// The per-instance buffers the shaders run, built once (their contents never change; the data
// comes from the instance when they run): the lighting commands, then the cubemap's for a model
// (`envmap`), or the blend command for a blended draw (`blend`, with ps30).
// kLighting: ps_2_b's two lights; kLighting30: ps_3_0's four (shaders/common/ps_constants.inc).
// ps_2_b's lights 0 and 1 at c11..c18; ps_3_0's four at c48..c63 (shaders/common/ps_constants.inc).
inline constexpr int kLights20bPixelRegister = 11;
inline constexpr int kLights30PixelRegister = 48;
enum class InstanceCommands { kLighting, kLighting30, kModel, kModelEnvmap, kBlend20b, kBlend30 };
const CommandBuffer& InstanceCommandBuffer(InstanceCommands which);

// Which envmap mask a material draws with, by the SDK helpers' rules (envmapmask.cpp): the three
// static combos (at most one set: the SDK's SKIPs make them exclusive) and whether the reflection
// survives them (VertexLitGeneric drops $envmap for a mask it cannot use with a normal map).
struct EnvmapMaskCombos {
  bool envmap = false;
  bool envmap_mask = false;
  bool base_alpha = false;
  bool normal_alpha = false;
  bool bump = false;  // LightmappedGeneric: $bumpmap bends the reflection (BUMPMAP combo)
};
enum class MaskRules { kLightmappedGeneric, kVertexLitGeneric };
EnvmapMaskCombos ResolveEnvmapMask(IMaterialVar** params, bool envmap, MaskRules rules);
// Loads $envmapmask and $bumpmap when the material defines them.
void LoadEnvmapMaskTextures(IMaterialVar** params, IShaderInit& init, const char* group);
// Shadow: the mask and bumpmap samplers the combos read.
void EnableMaskSamplers(IShaderShadow& shadow, const EnvmapMaskCombos& combos);
// Dynamic: c4, c19, c20 (LightmappedGeneric's fast-path rule for contrast, saturation and
// fresnel when `rules` says so), the mask transform at vertex c52-c53, the mask textures.
// Returns whether the terms are the identity (contrast 0, saturation 1, fresnel 1): Lightmapped-
// Generic's FASTPATH dynamic combo then leaves them out.
bool SetEnvmapTermConstants(IMaterialVar** params, IShaderDynamicAPI& api, const EnvmapMaskCombos& combos, MaskRules rules);

// c0 tint, c1 eye, c2 lighting control; lighting from the instance (the world passes one too).
void SetCommonPixelConstants(IMaterialVar** params, IShaderDynamicAPI& api, const ShaderDrawContext& context);

}  // namespace p9::stdshaders
