// CShaderShadow: records what a shader's shadow step sets, one PassSnapshot per Draw() (Source:
// CShaderShadowDX8 filling a ShadowState_t and ShadowShaderState_t per snapshot).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "materialsystem/ishader.h"

namespace p9 {

struct ProgramRef {
  std::string name;  // empty: the pass named none
  int static_index = 0;
  std::vector<SpecConstant> spec_constants;
  ShaderHandle handle = kInvalidHandle;  // resolved by the material system
};

struct PassSnapshot {
  ShadowState state;
  std::array<bool, kPixelSamplers> textures{};
  std::array<SamplerState, kPixelSamplers> samplers{};
  VertexFormat_t vertex_format = 0;
  ProgramRef vertex_shader, pixel_shader;
};

class CShaderShadow final : public IShaderShadow {
 public:
  CShaderShadow() { SetDefaultState(); }
  // Ends the current pass (ShaderDrawContext::draw in the shadow step).
  void EndPass() { passes_.push_back(current_); }
  std::vector<PassSnapshot> TakePasses() { return std::move(passes_); }

  void SetDefaultState() override { current_ = PassSnapshot{}; }
  void EnableDepthTest(bool enable) override { current_.state.depth_test = enable; }
  void EnableDepthWrites(bool enable) override { current_.state.depth_write = enable; }
  void DepthFunc(CompareFunc func) override { current_.state.depth_func = func; }
  void EnableCulling(bool enable) override { current_.state.cull = enable ? CullMode::kCCW : CullMode::kNone; }
  void EnableBlending(bool enable) override { current_.state.blend = enable; }
  void BlendFunc(BlendFactor src, BlendFactor dst) override {
    current_.state.src_blend = src;
    current_.state.dst_blend = dst;
  }
  void EnableAlphaTest(bool enable) override { current_.state.alpha_test = enable; }
  void AlphaFunc(CompareFunc func, float reference) override;
  void EnableColorWrites(bool enable) override { current_.state.color_write = enable; }
  void EnableAlphaWrites(bool enable) override { current_.state.alpha_write = enable; }
  void EnableSRGBWrite(bool enable) override { current_.state.srgb_write = enable; }
  void EnableTexture(Sampler_t sampler, bool enable) override;
  void EnableSRGBRead(Sampler_t sampler, bool enable) override;
  void SetSamplerState(Sampler_t sampler, const SamplerState& state) override;
  void VertexShaderVertexFormat(VertexFormat_t format) override { current_.vertex_format = format; }
  void SetVertexShader(const char* name, int static_index) override {
    current_.vertex_shader.name = name;
    current_.vertex_shader.static_index = static_index;
  }
  void SetPixelShader(const char* name, int static_index) override {
    current_.pixel_shader.name = name;
    current_.pixel_shader.static_index = static_index;
  }
  void SetPixelShaderSpecialization(std::vector<SpecConstant> constants) override {
    current_.pixel_shader.spec_constants = std::move(constants);
  }

  // Out-of-range sampler stages named in the shadow step (reported by the material system).
  const std::vector<int>& BadSamplers() const { return bad_samplers_; }

 private:
  [[nodiscard]] bool CheckSampler(Sampler_t sampler);
  PassSnapshot current_;
  std::vector<PassSnapshot> passes_;
  std::vector<int> bad_samplers_;
};

}  // namespace p9
