// The stdshaders library: its shaders, its per-instance command SET_ENV_CUBEMAP_PARALLAX and the
// combo archives beside it in p9_stdshaders/ (Source: stdshader_dx9.dll and shaders/fxc/*.vcs).
#include <algorithm>
#include <map>

#include "shadercompile/archive.h"
#include "shadercompile/shaderloader.h"
#include "shaderapi/instancecommands.h"
#include "stdshaders.h"
#include "stdshaders/envmapblend.h"
#include "stdshaders/envmapparallax.h"
#include "stdshaders_blend_ps20b.inc"
#include "stdshaders_blend_ps30.inc"

namespace p9::stdshaders {
namespace {

std::uint32_t g_parallax_opcode = 0;
std::uint32_t g_blend_opcode = 0;

// SET_ENV_CUBEMAP_PARALLAX(register): the instance's EnvmapParallaxData into c[register..+7], its
// mode as the pixel shader's dynamic combo, its geometry texture on s5. An instance without data
// gets no correction.
void SetEnvCubemapParallax(IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& ops) {
  EnvmapParallaxData data;
  if (!instance.extension.empty() && !UnpackEnvmapParallaxData(instance.extension, data))
    return api.ReportError("SET_ENV_CUBEMAP_PARALLAX: the instance's extension data is not stdshaders' parallax data (" +
                           std::to_string(instance.extension.size()) + " bytes)");
  api.SetPixelShaderConstant(ops.Int(0), data.registers.data(), kEnvmapParallaxRegisterCount);
  api.SetPixelShaderIndex(data.mode);
  if (data.geometry != INVALID_SHADERAPI_TEXTURE_HANDLE) api.BindTexture(SHADER_SAMPLER5, data.geometry);
}

// The dynamic combo of the blend pixel shader for slot modes in mode order (unused slots last).
// LIGHTMAP 1 when the instance carries the world's lightmap page.
int BlendComboIndex(const std::array<int, kMaxBlendSamples>& modes, int count, bool ps30, bool baked) {
  if (ps30) {
    stdshaders_blend_ps30_Dynamic_Index index;
    auto mode = [&](int k) { return k < count ? modes[static_cast<std::size_t>(k)] : 6; };
    index.SetMODE0(mode(0)), index.SetMODE1(mode(1)), index.SetMODE2(mode(2)), index.SetMODE3(mode(3));
    index.SetLIGHTMAP(baked ? 1 : 0);
    return index.GetIndex();
  }
  stdshaders_blend_ps20b_Dynamic_Index index;
  index.SetMODE0(modes[0]);
  index.SetMODE1(count > 1 ? modes[1] : 4);
  index.SetLIGHTMAP(baked ? 1 : 0);
  return index.GetIndex();
}

// SET_ENV_CUBEMAP_BLEND(ps30): the instance's EnvmapBlendData (slots in blending order) into the
// blend registers (stdshaders/envmapblend.h): the slots sorted by mode, as the combos expect, with
// each one's place in the blending order in c4 (ps_3_0: also as one-hot rows in c44..c47); their
// cubes on s2, s6..s8, the geometry texture on s5, the influence rows in vertex c16.., and the
// combo for their modes.
void SetEnvCubemapBlend(IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& ops) {
  EnvmapBlendData data;
  if (!UnpackEnvmapBlendData(instance.extension, data))
    return api.ReportError("SET_ENV_CUBEMAP_BLEND: the instance's extension data is not stdshaders' blend data (" +
                           std::to_string(instance.extension.size()) + " bytes)");
  const bool ps30 = ops.Int(0) != 0;
  std::vector<int> modes;
  for (int k = 0; k < data.count; ++k) modes.push_back(data.slots[static_cast<std::size_t>(k)].mode);
  if (!BlendComboFits(modes, ps30))
    return api.ReportError("SET_ENV_CUBEMAP_BLEND: " + std::to_string(data.count) + " samples in these modes have no " +
                           (ps30 ? "ps_3_0" : "ps_2_b") + " blend combo");
  const std::array<int, kMaxBlendSamples> by_mode = BlendSlotsByMode(data);
  const int capacity = ps30 ? kMaxBlendSamples : kMaxBlendSamplesPs20b;
  float order[4] = {0, 1, 2, 3};
  std::array<int, kMaxBlendSamples> sorted_modes{};
  for (int k = 0; k < capacity; ++k) {
    const EnvmapBlendSlot unused;
    const EnvmapBlendSlot& slot = k < data.count ? data.slots[static_cast<std::size_t>(by_mode[static_cast<std::size_t>(k)])] : unused;
    order[k] = static_cast<float>(by_mode[static_cast<std::size_t>(k)]);
    sorted_modes[static_cast<std::size_t>(k)] = slot.mode;
    api.SetPixelShaderConstant(kBlendFirstPixelRegister + kBlendSlotPixelRegisters * k, slot.pixel.data(), kBlendSlotPixelRegisters);
    api.SetVertexShaderConstant(kBlendFirstVertexRegister + kBlendSlotVertexRegisters * k, slot.vertex.data(), kBlendSlotVertexRegisters);
    if (k < data.count) api.BindTexture(BlendCubeSampler(k), slot.cubemap);
  }
  api.SetPixelShaderConstant(4, order, 1);
  if (ps30) {  // c4 as one-hot rows: row i is 1 on the slot whose place is i
    float places[4 * kMaxBlendSamples] = {};
    for (int k = 0; k < kMaxBlendSamples; ++k) places[4 * static_cast<int>(order[k]) + k] = 1.0f;
    api.SetPixelShaderConstant(kBlendPlacesPixelRegister, places, kMaxBlendSamples);
  }
  if (data.geometry != INVALID_SHADERAPI_TEXTURE_HANDLE) api.BindTexture(SHADER_SAMPLER5, data.geometry);
  const bool baked = instance.lightmap != INVALID_SHADERAPI_TEXTURE_HANDLE;
  if (baked) api.BindTexture(SHADER_SAMPLER1, instance.lightmap);  // the world's page, as LightmappedGeneric binds it
  api.SetPixelShaderIndex(BlendComboIndex(sorted_modes, data.count, ps30, baked));
}

class StdShadersDLL final : public IShaderDLL {
 public:
  bool Connect(const ShaderDLLConnectInfo& info, std::string& error) override {
    archive_dir_ = info.library_path.parent_path() / "p9_stdshaders";
    const InstanceCommandRegistration r =
        RegisterInstanceCommand("SET_ENV_CUBEMAP_PARALLAX", {OperandSpec{OperandType::kPixelRegister, "register", kEnvmapParallaxRegisterCount}},
                                SetEnvCubemapParallax);
    if (!r.ok()) {
      error = r.error;
      return false;
    }
    g_parallax_opcode = r.opcode;
    const InstanceCommandRegistration blend =
        RegisterInstanceCommand("SET_ENV_CUBEMAP_BLEND", {OperandSpec{OperandType::kInt32, "ps30", 1}}, SetEnvCubemapBlend);
    if (!blend.ok()) error = blend.error;
    g_blend_opcode = blend.opcode;
    return blend.ok();
  }
  int GetShaderCount() const override { return 6; }
  IShader* GetShader(int index) override {
    switch (index) {
      case 0: return &UnlitGeneric();
      case 1: return &LightmappedGeneric();
      case 2: return &VertexLitGeneric();
      case 3: return &Sky();
      case 4: return &Refract();
      case 5: return &WorldVertexTransition();
      default: return nullptr;
    }
  }
  bool GetShaderProgram(const std::string& name, ShaderStage stage, int static_index, ShaderDesc& out, std::string& error) override {
    auto it = archives_.find(name);
    if (it == archives_.end()) {
      std::optional<ComboArchive> archive = ComboArchive::ReadFile((archive_dir_ / (name + ".p9ca")).string(), &error);
      if (!archive) return false;
      it = archives_.emplace(name, std::move(*archive)).first;
    }
    out = ShaderDescFromArchive(it->second, static_index);
    out.stage = stage;
    if (out.dynamic_combos.empty()) error = name + " has no static combo " + std::to_string(static_index);
    return !out.dynamic_combos.empty();
  }

 private:
  std::filesystem::path archive_dir_;
  std::map<std::string, ComboArchive> archives_;
};

StdShadersDLL g_dll;

}  // namespace

std::uint32_t EnvCubemapParallaxOpcode() { return g_parallax_opcode; }
std::uint32_t EnvCubemapBlendOpcode() { return g_blend_opcode; }

}  // namespace p9::stdshaders

P9_EXPOSE_SHADER_DLL(p9::stdshaders::g_dll)
