#include "shadowrecorder.h"

#include <algorithm>
#include <cmath>

namespace p9 {

void CShaderShadow::AlphaFunc(CompareFunc func, float reference) {
  current_.state.alpha_func = func;
  const float clamped = std::isfinite(reference) ? std::clamp(reference, 0.0f, 1.0f) : 0.0f;
  current_.state.alpha_ref = static_cast<std::uint8_t>(std::lround(clamped * 255.0f));  // D3DRS_ALPHAREF is 0..255
}

bool CShaderShadow::CheckSampler(Sampler_t sampler) {
  if (sampler >= 0 && sampler < kPixelSamplers) return true;
  bad_samplers_.push_back(sampler);
  return false;
}

void CShaderShadow::EnableTexture(Sampler_t sampler, bool enable) {
  if (CheckSampler(sampler)) current_.textures[static_cast<std::size_t>(sampler)] = enable;
}

void CShaderShadow::EnableSRGBRead(Sampler_t sampler, bool enable) {
  if (CheckSampler(sampler)) current_.samplers[static_cast<std::size_t>(sampler)].srgb_read = enable;
}

void CShaderShadow::SetSamplerState(Sampler_t sampler, const SamplerState& state) {
  if (CheckSampler(sampler)) current_.samplers[static_cast<std::size_t>(sampler)] = state;
}

}  // namespace p9
