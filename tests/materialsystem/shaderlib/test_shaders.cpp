// A third-party shader library, built only for tests: it adds the shader "TestTint" and the
// per-instance command TEST_SET_INSTANCE_TINT through public interfaces alone (IShaderDLL,
// RegisterInstanceCommand), proving neither shaderapi, materialsystem nor stdshaders need editing.
#include <array>
#include <cstring>

#include "materialsystem/ishader.h"
#include "materialsystem/itexture.h"
#include "shaderapi/commandbuffer.h"
#include "shaderapi/instancecommands.h"
#include "shadercompile/archive.h"
#include "shadercompile/shaderloader.h"

namespace {

using namespace p9;

enum Param { kBaseTexture, kTint, kParamCount };

const ShaderParamInfo kParams[kParamCount] = {
    {"$basetexture", "base texture", SHADER_PARAM_TYPE_TEXTURE, ""},
    {"$tint", "colour multiplied in (c0)", SHADER_PARAM_TYPE_COLOR, "[1 1 1]"},
};

std::uint32_t g_instance_tint_opcode = 0;

// TEST_SET_INSTANCE_TINT(register): the instance's first 16 extension bytes as a float4.
void SetInstanceTint(IShaderDynamicAPI& api, const InstanceContext& instance, const InstanceCommandOperands& ops) {
  std::array<float, 4> tint{};
  if (instance.extension.size() < sizeof tint)
    return api.ReportError("TEST_SET_INSTANCE_TINT: the instance has " + std::to_string(instance.extension.size()) +
                           " extension bytes, needs 16");
  std::memcpy(tint.data(), instance.extension.data(), sizeof tint);
  api.SetPixelShaderConstant(ops.Int(0), tint.data(), 1);
}

class TestTintShader final : public IShader {
 public:
  const char* GetName() const override { return "TestTint"; }
  int GetNumParams() const override { return kParamCount; }
  const ShaderParamInfo& GetParamInfo(int index) const override { return kParams[index]; }
  void InitShaderParams(IMaterialVar** /*params*/, const char* /*material*/) override {}
  void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* /*material*/, const char* group) override {
    init->LoadTexture(params[kBaseTexture], group);
  }
  void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic, const ShaderDrawContext& context) override {
    const bool textured = params[kBaseTexture]->IsTexture();
    if (shadow != nullptr) {
      shadow->EnableTexture(SHADER_SAMPLER0, textured);
      shadow->VertexShaderVertexFormat(VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2));
      shadow->SetVertexShader("test_tint_vs30", 0);
      shadow->SetPixelShader("test_tint_ps30", textured ? 1 : 0);
    } else {
      if (textured) dynamic->BindTexture(SHADER_SAMPLER0, params[kBaseTexture]->GetTextureValue()->GetTextureHandle());
      std::array<float, 4> tint{1, 1, 1, 1};
      params[kTint]->GetVecValue(tint.data(), 3);
      dynamic->SetPixelShaderConstant(0, tint.data(), 1);
      if (context.instance != nullptr) {
        CInstanceCommandBufferBuilder builder;
        builder.Emit(g_instance_tint_opcode, {std::int32_t{1}});
        builder.End();
        // A failure is reported by the device, which skips this pass's draw (the next one).
        static_cast<void>(dynamic->ExecuteInstanceCommandBuffer(builder.Buffer(), *context.instance));
      } else {
        const float white[4] = {1, 1, 1, 1};
        dynamic->SetPixelShaderConstant(1, white, 1);
      }
    }
    context.draw();
  }
};

class TestShaderDLL final : public IShaderDLL {
 public:
  bool Connect(const ShaderDLLConnectInfo& info, std::string& error) override {
    shader_dir_ = info.library_path.parent_path() / "p9_test_shaders";
    const InstanceCommandRegistration r = RegisterInstanceCommand(
        "TEST_SET_INSTANCE_TINT", {OperandSpec{OperandType::kPixelRegister, "register", 1}}, SetInstanceTint);
    if (!r.ok()) error = r.error;
    g_instance_tint_opcode = r.opcode;
    return r.ok();
  }
  int GetShaderCount() const override { return 1; }
  IShader* GetShader(int index) override { return index == 0 ? &shader_ : nullptr; }
  bool GetShaderProgram(const std::string& name, ShaderStage stage, int static_index, ShaderDesc& out, std::string& error) override {
    const std::optional<ComboArchive> archive = ComboArchive::ReadFile((shader_dir_ / (name + ".p9ca")).string(), &error);
    if (!archive) return false;
    out = ShaderDescFromArchive(*archive, static_index);
    out.stage = stage;
    if (out.dynamic_combos.empty()) error = name + " has no static combo " + std::to_string(static_index);
    return !out.dynamic_combos.empty();
  }

 private:
  std::filesystem::path shader_dir_;
  TestTintShader shader_;
};

TestShaderDLL g_dll;

}  // namespace

P9_EXPOSE_SHADER_DLL(g_dll)
