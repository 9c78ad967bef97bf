// CMaterial: a VMT's vars bound to a shader, with its shadow snapshot (Source: CMaterial in
// materialsystem/cmaterial.cpp; the snapshot is Source's per-pass StateSnapshot_t).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "materialsystem/imaterial.h"
#include "materialsystem/ishader.h"
#include "materialsystem/vmt.h"
#include "materialvar.h"
#include "shadowrecorder.h"

namespace p9 {

// Resolves a program a shadow step named (name, stage, static index) to a device shader; returns
// kInvalidHandle with `error` set when the library has no such program.
using ProgramResolver = std::function<ShaderHandle(IShader& shader, const ProgramRef& ref, ShaderStage stage, std::string& error)>;
using MaterialWarning = std::function<void(const std::string& message)>;

class CMaterial final : public IMaterial {
 public:
  // `shader` may be null (no loaded library implements vmt.shader).
  CMaterial(std::string name, std::string texture_group, const VmtMaterial& vmt, IShader* shader, bool is_error);

  const char* GetName() const override { return name_.c_str(); }
  const char* GetTextureGroupName() const override { return group_.c_str(); }
  const char* GetShaderName() const override { return shader_name_.c_str(); }
  IShader* GetShader() const override { return shader_; }
  bool IsErrorMaterial() const override { return is_error_; }
  IMaterialVar* FindVar(const char* name, bool* found, bool complain) override;
  int ShaderParamCount() const override { return static_cast<int>(params_.size()); }
  IMaterialVar** GetShaderParams() override { return params_.data(); }
  const std::vector<std::filesystem::path>& GetFiles() const override { return files_; }
  void IncrementReferenceCount() override { ++references_; }
  void DecrementReferenceCount() override { --references_; }
  int GetReferenceCount() const override { return references_; }

  // InitShaderParams + InitShaderInstance, once.
  void Initialize(IShaderInit& init);
  // Snapshots if needed, then runs the dynamic step, which draws `mesh` once per pass. Returns the
  // passes drawn: 0 (after warning) when the material cannot be drawn.
  [[nodiscard]] int Draw(IShaderAPI& api, MeshHandle mesh, VertexFormat_t mesh_format, const InstanceContext* instance,
                         const std::array<float, 3>& eye_position, int output_mode, const ProgramResolver& resolve, const MaterialWarning& warn);
  int SnapshotCount() const { return snapshots_; }

 private:
  CMaterialVar* AddVar(const std::string& name);
  CMaterialVar* Lookup(std::string_view name) const;
  void OnVarChanged();
  [[nodiscard]] bool Snapshot(const ProgramResolver& resolve, const MaterialWarning& warn);
  [[nodiscard]] bool DrawPass(IShaderAPI& api, const PassSnapshot& pass, MeshHandle mesh, VertexFormat_t mesh_format, const MaterialWarning& warn);

  std::string name_, group_, shader_name_;
  IShader* shader_;
  bool is_error_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::unique_ptr<CMaterialVar>> vars_;  // shader params first, in declaration order
  std::vector<IMaterialVar*> params_;                // what shaders index with their param enum
  int references_ = 0;
  bool initialized_ = false;
  bool needs_snapshot_ = true;
  bool drawable_ = true;
  int snapshots_ = 0;
  std::vector<PassSnapshot> passes_;
  std::unique_ptr<CBasePerMaterialContextData> context_data_;
};

}  // namespace p9
