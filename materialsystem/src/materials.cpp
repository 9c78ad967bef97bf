// CMaterialSystem's materials and shaders: FindMaterial, the error material, shader libraries,
// program creation and drawing (Source: CMaterialSystem / CShaderSystem).
#include <cstdio>

#include "cmaterialsystem.h"
#include "texturesearch.h"

namespace p9 {

std::optional<std::filesystem::path> CMaterialSystem::ResolveMaterialFile(std::string_view name) const {
  return GameDirectoryResolver(paths_)(name);
}

std::unique_ptr<CMaterial> CMaterialSystem::CreateMaterial(const std::string& name, std::string_view group, const VmtMaterial& vmt,
                                                           bool is_error) {
  auto material = std::make_unique<CMaterial>(name, std::string(group), vmt, shaders_.Find(vmt.shader), is_error);
  material->Initialize(*this);
  return material;
}

IMaterial* CMaterialSystem::FindMaterial(std::string_view name, std::string_view group, bool complain) {
  const std::string normalized = NormalizeMaterialName(name);
  const std::string key = Lowercase(normalized);
  if (const auto it = materials_.find(key); it != materials_.end()) return it->second.get();
  Diagnostics diagnostics;
  const std::optional<VmtMaterial> vmt =
      LoadVmt(normalized, [this](std::string_view n) { return ResolveMaterialFile(n); }, diagnostics);
  if (!vmt) {
    if (complain && warned_.insert("material:" + key).second)
      Warning("material '" + normalized + "' (" + std::string(group) + "): " + diagnostics.ToString() + "; using the error material");
    return GetErrorMaterial();
  }
  return materials_.emplace(key, CreateMaterial(normalized, group, *vmt, false)).first->second.get();
}

bool CMaterialSystem::IsMaterialLoaded(std::string_view name) const {
  return materials_.contains(Lowercase(NormalizeMaterialName(name)));
}

IMaterial* CMaterialSystem::GetErrorMaterial() {
  if (!error_material_) {
    VmtMaterial vmt;
    vmt.shader = "UnlitGeneric";
    vmt.params.push_back({"$basetexture", "error"});
    error_material_ = std::make_unique<CMaterial>("___error", TEXTURE_GROUP_OTHER, vmt, shaders_.Find(vmt.shader), true);
    error_material_->FindVar("$basetexture", nullptr, false)->SetTextureValue(GetErrorTexture());
    error_material_->Initialize(*this);
  }
  return error_material_.get();
}

int CMaterialSystem::UncacheUnusedMaterials() {
  const auto removed = std::erase_if(materials_, [](const auto& entry) { return entry.second->GetReferenceCount() <= 0; });
  UncacheUnusedTextures();
  return static_cast<int>(removed);
}

bool ListLibraryShaders(const std::string& name_or_path, std::vector<std::string>& names, std::string& error) {
  static ShaderSystem libraries;  // libraries stay loaded for the process, as the material system's do
  if (!libraries.Load(name_or_path, error)) return false;
  names = libraries.ShaderNames();
  return true;
}

bool CMaterialSystem::LoadShaderLibrary(const std::string& name_or_path, std::string* error) {
  std::string message;
  const bool ok = shaders_.Load(name_or_path, message);
  if (!ok && error != nullptr) *error = message;
  if (ok && error_material_ && error_material_->GetShader() == nullptr) error_material_.reset();  // rebind to the new UnlitGeneric
  return ok;
}

ShaderHandle CMaterialSystem::ResolveProgram(IShader& shader, const ProgramRef& ref, ShaderStage stage, std::string& error) {
  IShaderDLL* dll = shaders_.OwnerOf(&shader);
  if (dll == nullptr) {
    error = "its library is not loaded";
    return kInvalidHandle;
  }
  char library[32];
  std::snprintf(library, sizeof library, "%p", static_cast<void*>(dll));
  const std::string key = std::string(library) + "|" + (stage == ShaderStage::kVertex ? "vs" : "ps") + "|" + Lowercase(ref.name) + "|" +
                          std::to_string(ref.static_index);
  if (const auto it = programs_.find(key); it != programs_.end()) return it->second;
  ShaderDesc desc;
  if (!dll->GetShaderProgram(ref.name, stage, ref.static_index, desc, error)) return kInvalidHandle;
  desc.stage = stage;
  const ShaderHandle handle = api_.CreateShader(desc);
  if (handle == kInvalidHandle) error = "shaderapi refused program '" + ref.name + "' static combo " + std::to_string(ref.static_index);
  else programs_.emplace(key, handle);
  return handle;
}

bool CMaterialSystem::DrawMesh(MeshHandle mesh, VertexFormat_t format, const InstanceContext* instance) {
  auto* material = dynamic_cast<CMaterial*>(bound_ != nullptr ? bound_ : GetErrorMaterial());
  if (material == nullptr) return false;
  if (material->GetShader() == nullptr) {
    if (warned_.insert("shader:" + Lowercase(material->GetName())).second)
      Warning("material '" + std::string(material->GetName()) + "': no loaded shader library implements shader '" +
              material->GetShaderName() + "'; drawing the error material");
    material = static_cast<CMaterial*>(GetErrorMaterial());
    if (material->GetShader() == nullptr) return false;  // no UnlitGeneric loaded either
  }
  const auto resolve = [this](IShader& shader, const ProgramRef& ref, ShaderStage stage, std::string& error) {
    return ResolveProgram(shader, ref, stage, error);
  };
  const std::string key = "draw:" + Lowercase(material->GetName());
  const auto warn = [this, &key](const std::string& message) {
    if (warned_.insert(key + ":" + message).second) Warning(message);
  };
  return material->Draw(api_, mesh, format, instance, resolve, warn);
}

int CMaterialSystem::SnapshotCount(IMaterial* material) const {
  const auto* m = dynamic_cast<const CMaterial*>(material);
  return m == nullptr ? 0 : m->SnapshotCount();
}

void CMaterialSystem::LoadTexture(IMaterialVar* var, const char* texture_group, int additional_creation_flags) {
  if (var == nullptr || !var->IsDefined() || var->IsTexture()) return;
  var->SetTextureValue(FindTexture(var->GetStringValue(), texture_group, true, additional_creation_flags));
}

void CMaterialSystem::LoadBumpMap(IMaterialVar* var, const char* texture_group) {
  LoadTexture(var, texture_group, static_cast<int>(TEXTUREFLAGS_NORMAL));
}

void CMaterialSystem::LoadCubeMap(IMaterialVar* var, int additional_creation_flags) {
  // "env_cubemap" means the per-object cubemap the engine picks (Source binds it at draw time),
  // so it stays a string var for the shader to recognise.
  if (var == nullptr || !var->IsDefined() || var->IsTexture() || Lowercase(var->GetStringValue()) == "env_cubemap") return;
  var->SetTextureValue(FindTexture(var->GetStringValue(), TEXTURE_GROUP_CUBE_MAP, true,
                                   additional_creation_flags | static_cast<int>(TEXTUREFLAGS_ENVMAP)));
}

}  // namespace p9
