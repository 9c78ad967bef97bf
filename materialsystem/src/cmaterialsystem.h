// CMaterialSystem: IMaterialSystem over one IShaderAPI — the texture cache (Source's
// CTextureManager, materialsystem.cpp), the material cache and shader system (materials.cpp).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "material.h"
#include "materialsystem/imaterialsystem.h"
#include "shadersystem.h"
#include "texture.h"
#include "texturesearch.h"

namespace p9 {

class CMaterialSystem final : public IMaterialSystem, public IShaderInit {
 public:
  explicit CMaterialSystem(IShaderAPI& api) : api_(api) {}

  void AddSearchPath(const std::string& game_directory) override;
  FileSystem& GetFileSystem() override { return filesystem_; }

  ITexture* FindTexture(std::string_view name, std::string_view group, bool complain, int additional_creation_flags) override;
  bool IsTextureLoaded(std::string_view name) const override {
    const std::string key = ToLower(NormalizeTextureName(name));
    return textures_.contains(key) || textures_.contains(key + kParallaxSuffix);
  }
  [[nodiscard]] bool ReloadTexture(ITexture* texture) override;
  ITexture* CreateProceduralTexture(std::string_view name, std::string_view group, int width, int height, ImageFormat format,
                                    int flags) override;
  ITexture* CreateNamedRenderTargetTextureEx(std::string_view name, int width, int height, RenderTargetSizeMode_t size_mode,
                                             ImageFormat format, MaterialRenderTargetDepth_t depth, std::uint32_t texture_flags,
                                             std::uint32_t render_target_flags) override;
  ITexture* GetErrorTexture() override;
  int UncacheUnusedTextures() override;
  int TextureCount() const override { return static_cast<int>(textures_.size()); }
  void SetWarningHandler(WarningHandler handler) override { warning_handler_ = std::move(handler); }
  int WarningCount() const override { return warnings_; }

  // Materials and shaders (materials.cpp).
  IMaterial* FindMaterial(std::string_view name, std::string_view texture_group, bool complain) override;
  bool IsMaterialLoaded(std::string_view name) const override;
  IMaterial* GetErrorMaterial() override;
  int UncacheUnusedMaterials() override;
  int MaterialCount() const override { return static_cast<int>(materials_.size()); }
  [[nodiscard]] bool LoadShaderLibrary(const std::string& name_or_path, std::string* error) override;
  IShader* FindShader(std::string_view name) const override { return shaders_.Find(name); }
  std::vector<std::string> ShaderNames() const override { return shaders_.ShaderNames(); }
  void Bind(IMaterial* material) override { bound_ = material; }
  [[nodiscard]] int DrawMesh(MeshHandle mesh, VertexFormat_t format, const InstanceContext* instance) override;
  void SetViewState(const MaterialViewState& view) override { view_ = view; }
  int SnapshotCount(IMaterial* material) const override;

  // IShaderInit
  void LoadTexture(IMaterialVar* var, const char* texture_group, int additional_creation_flags) override;
  void LoadBumpMap(IMaterialVar* var, const char* texture_group) override;
  void LoadCubeMap(IMaterialVar* var, int additional_creation_flags) override;
  void Warning(const std::string& message) override;

 private:
  static constexpr const char* kParallaxSuffix = "#parallax";
  // The texture already named `key`, or null. A texture of another kind under the name is kept
  // (pointers to it stay valid) and returned with a warning.
  ITexture* Existing(const std::string& key, std::string_view name, bool (ITexture::*same_kind)() const);

  std::unique_ptr<CMaterial> CreateMaterial(const std::string& name, std::string_view group, const VmtMaterial& vmt, bool is_error);
  [[nodiscard]] ShaderHandle ResolveProgram(IShader& shader, const ProgramRef& ref, ShaderStage stage, std::string& error);

  IShaderAPI& api_;
  FileSystem filesystem_;
  std::map<std::string, std::unique_ptr<CTexture>> textures_;  // by lowercase normalised name
  std::unique_ptr<CTexture> error_texture_;
  std::set<std::string> warned_;  // names already reported missing or malformed
  ShaderSystem shaders_;
  std::map<std::string, std::unique_ptr<CMaterial>> materials_;  // by lowercase normalised name
  std::unique_ptr<CMaterial> error_material_;
  std::map<std::string, ShaderHandle> programs_;  // "<library>|<stage>|<name>|<static>" -> device shader
  IMaterial* bound_ = nullptr;
  MaterialViewState view_;
  void SetStandardVertexConstants(const InstanceContext* instance);
  WarningHandler warning_handler_;
  int warnings_ = 0;
};

}  // namespace p9
