// The shader system: shader libraries loaded at run time and the shaders they expose (Source:
// CShaderSystem in materialsystem/shadersystem.cpp, which loads stdshader_dx9.dll and friends).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "materialsystem/ishader.h"

namespace p9 {

class ShaderSystem {
 public:
  ShaderSystem() = default;
  ~ShaderSystem();
  ShaderSystem(const ShaderSystem&) = delete;
  ShaderSystem& operator=(const ShaderSystem&) = delete;

  // `name_or_path` is a file path, or a library name ("stdshaders") looked up as
  // libp9_<name>.so in P9_SHADER_PATH, then beside libp9_materialsystem.so. Loading a library
  // again is a no-op. On failure returns false and sets `error` (never throws).
  [[nodiscard]] bool Load(const std::string& name_or_path, std::string& error);

  // By name, case-insensitively, with Mapbase/SDK "SDK_" prefixes dropped; null if none.
  IShader* Find(std::string_view name) const;
  IShaderDLL* OwnerOf(const IShader* shader) const;
  std::vector<std::string> ShaderNames() const;

 private:
  struct Library {
    std::filesystem::path path;
    void* handle = nullptr;
    IShaderDLL* dll = nullptr;
  };
  std::vector<Library> libraries_;
  std::map<std::string, std::pair<IShader*, IShaderDLL*>> shaders_;  // by lowercase name
};

// The candidate files for `name_or_path`, in search order.
std::vector<std::filesystem::path> ShaderLibraryCandidates(const std::string& name_or_path);

}  // namespace p9
