// The stdshaders library: its shaders, its per-instance command SET_ENV_CUBEMAP_PARALLAX and the
// combo archives beside it in p9_stdshaders/ (Source: stdshader_dx9.dll and shaders/fxc/*.vcs).
#include <map>

#include "shadercompile/archive.h"
#include "shadercompile/shaderloader.h"
#include "shaderapi/instancecommands.h"
#include "stdshaders.h"
#include "stdshaders/envmapparallax.h"

namespace p9::stdshaders {
namespace {

std::uint32_t g_parallax_opcode = 0;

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

class StdShadersDLL final : public IShaderDLL {
 public:
  bool Connect(const ShaderDLLConnectInfo& info, std::string& error) override {
    archive_dir_ = info.library_path.parent_path() / "p9_stdshaders";
    const InstanceCommandRegistration r =
        RegisterInstanceCommand("SET_ENV_CUBEMAP_PARALLAX", {OperandSpec{OperandType::kPixelRegister, "register", kEnvmapParallaxRegisterCount}},
                                SetEnvCubemapParallax);
    if (!r.ok()) error = r.error;
    g_parallax_opcode = r.opcode;
    return r.ok();
  }
  int GetShaderCount() const override { return 3; }
  IShader* GetShader(int index) override {
    switch (index) {
      case 0: return &UnlitGeneric();
      case 1: return &LightmappedGeneric();
      case 2: return &VertexLitGeneric();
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

}  // namespace p9::stdshaders

P9_EXPOSE_SHADER_DLL(p9::stdshaders::g_dll)
