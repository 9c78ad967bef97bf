// CMaterialSystem's materials and shaders: FindMaterial, the error material, shader libraries,
// program creation and drawing (Source: CMaterialSystem / CShaderSystem).
#include <cstdio>

#include "cmaterialsystem.h"
#include "texturesearch.h"

namespace p9 {

void CMaterialSystem::AddSearchPath(const std::string& game_directory) {
  const std::string lower = ToLower(game_directory);
  const bool vpk = lower.size() > 4 && lower.ends_with(".vpk");
  if (std::string error = vpk ? filesystem_.AddVpk(game_directory) : filesystem_.AddDirectory(game_directory); !error.empty())
    Warning("search path '" + game_directory + "': " + error);
}

std::unique_ptr<CMaterial> CMaterialSystem::CreateMaterial(const std::string& name, std::string_view group, const VmtMaterial& vmt,
                                                           bool is_error) {
  auto material = std::make_unique<CMaterial>(name, std::string(group), vmt, shaders_.Find(vmt.shader), is_error);
  material->Initialize(*this);
  return material;
}

IMaterial* CMaterialSystem::FindMaterial(std::string_view name, std::string_view group, bool complain) {
  const std::string normalized = NormalizeMaterialName(name);
  const std::string key = ToLower(normalized);
  if (const auto it = materials_.find(key); it != materials_.end()) return it->second.get();
  Diagnostics diagnostics;
  const std::optional<VmtMaterial> vmt =
      LoadVmt(normalized, FileSystemVmtReader(filesystem_), diagnostics);
  if (!vmt) {
    if (complain && warned_.insert("material:" + key).second)
      Warning("material '" + normalized + "' (" + std::string(group) + "): " + diagnostics.ToString() + "; using the error material");
    return GetErrorMaterial();
  }
  return materials_.emplace(key, CreateMaterial(normalized, group, *vmt, false)).first->second.get();
}

bool CMaterialSystem::IsMaterialLoaded(std::string_view name) const {
  return materials_.contains(ToLower(NormalizeMaterialName(name)));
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
  std::string key = std::string(library) + "|" + (stage == ShaderStage::kVertex ? "vs" : "ps") + "|" + ToLower(ref.name) + "|" +
                    std::to_string(ref.static_index);
  for (const SpecConstant& c : ref.spec_constants) key += "|" + std::to_string(c.id) + "=" + std::to_string(c.value);
  if (const auto it = programs_.find(key); it != programs_.end()) return it->second;
  ShaderDesc desc;
  if (!dll->GetShaderProgram(ref.name, stage, ref.static_index, desc, error)) return kInvalidHandle;
  desc.stage = stage;
  for (const SpecConstant& c : ref.spec_constants) {  // the pass's values override the library's defaults
    std::erase_if(desc.spec_constants, [&](const SpecConstant& d) { return d.id == c.id; });
    desc.spec_constants.push_back(c);
  }
  const ShaderHandle handle = api_.CreateShader(desc);
  if (handle == kInvalidHandle) error = "shaderapi refused program '" + ref.name + "' static combo " + std::to_string(ref.static_index);
  else programs_.emplace(key, handle);
  return handle;
}

namespace {

// rows(a) · rows(b) for 4x4 row-major matrices.
std::array<float, 16> Multiply(const std::array<float, 16>& a, const std::array<float, 16>& b) {
  std::array<float, 16> out{};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c)
      for (std::size_t k = 0; k < 4; ++k) out[r * 4 + c] += a[r * 4 + k] * b[k * 4 + c];
  return out;
}

}  // namespace

void CMaterialSystem::SetStandardVertexConstants(const InstanceContext* instance) {
  const std::array<float, 12> identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  const std::array<float, 12>& model = instance != nullptr ? instance->model_to_world : identity;
  std::array<float, 16> model4{};
  std::copy(model.begin(), model.end(), model4.begin());
  model4[15] = 1;
  const std::array<float, 16> mvp = Multiply(view_.view_projection, model4);
  const float math[4] = {0, 1, 2, 0.5f};
  const float eye[4] = {view_.eye_position[0], view_.eye_position[1], view_.eye_position[2], 1};
  api_.SetVertexShaderConstant(VERTEX_SHADER_MATH_CONSTANTS0, math, 1);
  api_.SetVertexShaderConstant(VERTEX_SHADER_EYE_POSITION, eye, 1);
  api_.SetVertexShaderConstant(VERTEX_SHADER_MODELVIEWPROJ, mvp.data(), 4);
  api_.SetVertexShaderConstant(VERTEX_SHADER_VIEWPROJ, view_.view_projection.data(), 4);
  api_.SetVertexShaderConstant(VERTEX_SHADER_MODEL, model.data(), 3);
}

int CMaterialSystem::DrawMesh(MeshHandle mesh, VertexFormat_t format, const InstanceContext* instance) {
  auto* material = dynamic_cast<CMaterial*>(bound_ != nullptr ? bound_ : GetErrorMaterial());
  if (material == nullptr) return 0;
  if (material->GetShader() == nullptr) {
    if (warned_.insert("shader:" + ToLower(material->GetName())).second)
      Warning("material '" + std::string(material->GetName()) + "': no loaded shader library implements shader '" +
              material->GetShaderName() + "'; drawing the error material");
    material = static_cast<CMaterial*>(GetErrorMaterial());
    if (material->GetShader() == nullptr) return 0;  // no UnlitGeneric loaded either
  }
  SetStandardVertexConstants(instance);
  const auto resolve = [this](IShader& shader, const ProgramRef& ref, ShaderStage stage, std::string& error) {
    return ResolveProgram(shader, ref, stage, error);
  };
  // The once-per-material key is built only when there is something to warn about: this runs
  // for every draw.
  const auto warn = [this, material](const std::string& message) {
    if (warned_.insert("draw:" + ToLower(material->GetName()) + ":" + message).second) Warning(message);
  };
  return material->Draw(api_, mesh, format, instance, view_.eye_position, view_.output_mode, resolve, warn);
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
  if (var == nullptr || !var->IsDefined() || var->IsTexture() || ToLower(var->GetStringValue()) == "env_cubemap") return;
  var->SetTextureValue(FindTexture(var->GetStringValue(), TEXTURE_GROUP_CUBE_MAP, true,
                                   additional_creation_flags | static_cast<int>(TEXTUREFLAGS_ENVMAP)));
}

}  // namespace p9
