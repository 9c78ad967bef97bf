#include "shadersystem.h"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include "materialsystem/vmt.h"
#include "texturesearch.h"

namespace p9 {
namespace {

// The directory this library was loaded from (dladdr on one of its own functions).
std::filesystem::path OwnDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ShaderLibraryCandidates), &info) == 0 || info.dli_fname == nullptr) return {};
  return std::filesystem::path(info.dli_fname).parent_path();
}

bool LooksLikePath(const std::string& text) {
  return text.find('/') != std::string::npos || text.ends_with(".so");
}

}  // namespace

std::vector<std::filesystem::path> ShaderLibraryCandidates(const std::string& name_or_path) {
  if (LooksLikePath(name_or_path)) return {name_or_path};
  const std::string file = "libp9_" + name_or_path + ".so";
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("P9_SHADER_PATH"); env != nullptr) {
    std::string_view list(env);
    while (!list.empty()) {
      const std::size_t colon = std::min(list.find(':'), list.size());
      if (colon > 0) out.push_back(std::filesystem::path(std::string(list.substr(0, colon))) / file);
      list.remove_prefix(std::min(colon + 1, list.size()));
    }
  }
  if (const std::filesystem::path own = OwnDirectory(); !own.empty()) out.push_back(own / file);
  return out;
}

ShaderSystem::~ShaderSystem() {
  shaders_.clear();
  // Libraries stay mapped: per-instance command handlers they registered with shaderapi may still
  // be called by command buffers recorded earlier (instancecommands.h requires it).
}

bool ShaderSystem::Load(const std::string& name_or_path, std::string& error) {
  std::string tried;
  for (const std::filesystem::path& candidate : ShaderLibraryCandidates(name_or_path)) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(candidate, ec);
    for (const Library& loaded : libraries_)
      if (loaded.path == canonical) return true;
    if (!std::filesystem::is_regular_file(canonical, ec)) {
      tried += (tried.empty() ? "" : ", ") + candidate.string();
      continue;
    }
    void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      error = "shader library " + canonical.string() + ": " + dlerror();
      return false;
    }
    auto entry = reinterpret_cast<GetShaderDLLFn>(dlsym(handle, kShaderDLLEntryPoint));
    IShaderDLL* dll = entry != nullptr ? entry(kShaderDLLInterfaceVersion) : nullptr;
    if (dll == nullptr) {
      error = "shader library " + canonical.string() + (entry == nullptr ? ": exports no " + std::string(kShaderDLLEntryPoint)
                                                                         : ": built for another shader interface version (expected " +
                                                                               std::to_string(kShaderDLLInterfaceVersion) + ")");
      return false;  // left mapped: unloading a library whose static constructors ran is not worth the risk
    }
    if (!dll->Connect({canonical}, error)) {
      error = "shader library " + canonical.string() + " refused to connect: " + error;
      return false;
    }
    libraries_.push_back({canonical, handle, dll});
    for (int i = 0; i < dll->GetShaderCount(); ++i)
      if (IShader* shader = dll->GetShader(i); shader != nullptr)
        shaders_.emplace(ToLower(NormalizeShaderName(shader->GetName())), std::make_pair(shader, dll));  // first library wins
    return true;
  }
  error = "shader library " + QuoteForMessage(name_or_path) + " not found (tried " + (tried.empty() ? "nothing" : tried) +
          "; set P9_SHADER_PATH to add directories)";
  return false;
}

IShader* ShaderSystem::Find(std::string_view name) const {
  const auto it = shaders_.find(ToLower(NormalizeShaderName(name)));
  return it == shaders_.end() ? nullptr : it->second.first;
}

IShaderDLL* ShaderSystem::OwnerOf(const IShader* shader) const {
  for (const auto& [key, entry] : shaders_)
    if (entry.first == shader) return entry.second;
  return nullptr;
}

std::vector<std::string> ShaderSystem::ShaderNames() const {
  std::vector<std::string> out;
  for (const auto& [key, entry] : shaders_) out.emplace_back(entry.first->GetName());
  return out;
}

}  // namespace p9
