// IMaterial: a VMT bound to a shader (Source 2013: public/materialsystem/imaterial.h, the parts a
// headless renderer uses). Materials are owned by the material system and reference counted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "materialsystem/imaterialvar.h"

namespace p9 {

class IShader;

class IMaterial {
 public:
  virtual const char* GetName() const = 0;
  virtual const char* GetTextureGroupName() const = 0;
  // The shader the VMT asks for, normalised (SDK_ dropped, Source's spelling) — also when no
  // loaded shader library implements it.
  virtual const char* GetShaderName() const = 0;
  // The shader that draws it: null when none implements GetShaderName() (the material then draws
  // as the error material).
  virtual IShader* GetShader() const = 0;
  virtual bool IsErrorMaterial() const = 0;

  // Source: FindVar(name, &found, complain). Unknown names return an undefined var that is kept
  // for later lookups (Source creates it too), and `found` says whether it existed.
  virtual IMaterialVar* FindVar(const char* name, bool* found = nullptr, bool complain = true) = 0;
  virtual int ShaderParamCount() const = 0;
  virtual IMaterialVar** GetShaderParams() = 0;

  // Files read to build it (the VMT, then every patch include).
  virtual const std::vector<std::filesystem::path>& GetFiles() const = 0;

  virtual void IncrementReferenceCount() = 0;
  virtual void DecrementReferenceCount() = 0;
  virtual int GetReferenceCount() const = 0;

 protected:
  virtual ~IMaterial() = default;
};

}  // namespace p9
