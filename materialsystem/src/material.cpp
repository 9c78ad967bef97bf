#include "material.h"

#include <cstdio>

#include "texturesearch.h"

namespace p9 {
namespace {

std::string Hex(std::uint64_t value) {
  char text[24];
  std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace

CMaterial::CMaterial(std::string name, std::string texture_group, const VmtMaterial& vmt, IShader* shader, bool is_error)
    : name_(std::move(name)),
      group_(std::move(texture_group)),
      shader_name_(NormalizeShaderName(vmt.shader)),
      shader_(shader),
      is_error_(is_error),
      files_(vmt.files) {
  const int declared = shader_ != nullptr ? shader_->GetNumParams() : 0;
  for (int i = 0; i < declared; ++i) {
    const ShaderParamInfo& info = shader_->GetParamInfo(i);
    CMaterialVar* var = AddVar(info.name);
    if (const std::optional<std::string_view> value = vmt.Find(info.name))
      var->SetFromVmtText(*value);
    else if (*info.default_value != '\0')
      var->SetFromVmtText(info.default_value);
  }
  for (const VmtParam& param : vmt.params)
    if (Lookup(param.key) == nullptr) AddVar(param.key)->SetFromVmtText(param.value);
  // Shaders index params_ by declaration; without a shader every VMT var is a param.
  for (std::size_t i = 0; i < (shader_ != nullptr ? static_cast<std::size_t>(declared) : vars_.size()); ++i)
    params_.push_back(vars_[i].get());
}

CMaterialVar* CMaterial::AddVar(const std::string& name) {
  vars_.push_back(std::make_unique<CMaterialVar>(this, name, [this] { OnVarChanged(); }));
  return vars_.back().get();
}

void CMaterial::OnVarChanged() {
  needs_snapshot_ = true;
  drawable_ = true;  // a var change may fix what made the last snapshot fail
  if (context_data_) context_data_->m_bMaterialVarsChanged = true;
}

CMaterialVar* CMaterial::Lookup(std::string_view name) const {
  const std::string wanted = ToLower(name);
  for (const auto& var : vars_)
    if (ToLower(var->GetName()) == wanted) return var.get();
  return nullptr;
}

IMaterialVar* CMaterial::FindVar(const char* name, bool* found, bool /*complain*/) {
  CMaterialVar* var = Lookup(name == nullptr ? "" : name);
  if (found != nullptr) *found = var != nullptr;
  return var != nullptr ? var : AddVar(name == nullptr ? "" : name);  // Source creates the undefined var and keeps it
}

void CMaterial::Initialize(IShaderInit& init) {
  if (initialized_ || shader_ == nullptr) return;
  initialized_ = true;
  shader_->InitShaderParams(params_.data(), name_.c_str());
  shader_->InitShaderInstance(params_.data(), &init, name_.c_str(), group_.c_str());
}

bool CMaterial::Snapshot(const ProgramResolver& resolve, const MaterialWarning& warn) {
  CShaderShadow shadow;
  ShaderDrawContext context{[&shadow] { shadow.EndPass(); }, nullptr, &context_data_};
  shader_->DrawElements(params_.data(), &shadow, nullptr, context);
  passes_ = shadow.TakePasses();
  ++snapshots_;
  needs_snapshot_ = false;
  for (int stage : shadow.BadSamplers())
    warn("material '" + name_ + "': shader " + shader_name_ + " enabled sampler " + std::to_string(stage) + ", outside s0..s15");
  if (passes_.empty()) {
    warn("material '" + name_ + "': shader " + shader_name_ + " snapshotted no pass (it never called Draw)");
    return false;
  }
  for (PassSnapshot& pass : passes_)
    for (auto [ref, stage] : {std::pair{&pass.vertex_shader, ShaderStage::kVertex}, std::pair{&pass.pixel_shader, ShaderStage::kPixel}}) {
      std::string error = ref->name.empty() ? "no " + std::string(stage == ShaderStage::kVertex ? "vertex" : "pixel") + " shader was set" : "";
      if (error.empty()) ref->handle = resolve(*shader_, *ref, stage, error);
      if (ref->handle == kInvalidHandle) {
        warn("material '" + name_ + "': shader " + shader_name_ + ": " + error);
        return false;
      }
    }
  return true;
}

bool CMaterial::DrawPass(IShaderAPI& api, const PassSnapshot& pass, MeshHandle mesh, VertexFormat_t mesh_format,
                         const MaterialWarning& warn) {
  if ((pass.vertex_format & ~mesh_format) != 0) {
    warn("material '" + name_ + "': shader " + shader_name_ + " needs vertex format " + Hex(pass.vertex_format) + ", the mesh has " +
         Hex(mesh_format) + "; not drawn");
    return false;
  }
  api.SetShadowState(pass.state);
  for (int stage = 0; stage < kPixelSamplers; ++stage)
    if (pass.textures[static_cast<std::size_t>(stage)]) api.SetSamplerState(static_cast<Sampler_t>(stage), pass.samplers[static_cast<std::size_t>(stage)]);
  api.SetVertexShader(pass.vertex_shader.handle);
  api.SetPixelShader(pass.pixel_shader.handle);
  api.Draw(mesh);
  return true;
}

int CMaterial::Draw(IShaderAPI& api, MeshHandle mesh, VertexFormat_t mesh_format, const InstanceContext* instance,
                    const std::array<float, 3>& eye_position, int output_mode, const ProgramResolver& resolve, const MaterialWarning& warn) {
  if (shader_ == nullptr) return 0;
  if (needs_snapshot_) drawable_ = Snapshot(resolve, warn);
  if (!drawable_) return 0;
  std::size_t pass = 0;
  int drawn = 0;
  ShaderDrawContext context{[&] {
                              if (pass < passes_.size())
                                drawn += DrawPass(api, passes_[pass], mesh, mesh_format, warn) ? 1 : 0;
                              else
                                warn("material '" + name_ + "': shader " + shader_name_ + " drew more passes than it snapshotted");
                              ++pass;
                            },
                            instance, &context_data_, eye_position, output_mode};
  shader_->DrawElements(params_.data(), nullptr, &api, context);
  return drawn;
}

}  // namespace p9
