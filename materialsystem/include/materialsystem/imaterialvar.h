// IMaterialVar: one material parameter (Source 2013: public/materialsystem/imaterialvar.h).
//
// A VMT value is typed by its form, as Source's CreateMaterialVarFromKeyValue does: "[r g b]" is a
// vector, "{r g b}" a vector of 0-255 values scaled to 0..1, a whole number an int, other numbers
// (".8", "1e-3") a float, "center .5 .5 scale 1 1 rotate 0 translate 0 0" a matrix, anything else a
// string. Shaders turn string vars naming textures into texture vars at InitShaderInstance
// (IShaderInit::LoadTexture). Every getter converts from whatever the var holds, as Source's do.
#pragma once

#include <array>
#include <string>

namespace p9 {

class ITexture;
class IMaterial;

// Source's MaterialVarType_t (same order and values).
enum MaterialVarType_t {
  MATERIAL_VAR_TYPE_FLOAT = 0,
  MATERIAL_VAR_TYPE_STRING,
  MATERIAL_VAR_TYPE_VECTOR,
  MATERIAL_VAR_TYPE_TEXTURE,
  MATERIAL_VAR_TYPE_INT,
  MATERIAL_VAR_TYPE_FOURCC,
  MATERIAL_VAR_TYPE_UNDEFINED,
  MATERIAL_VAR_TYPE_MATRIX,
  MATERIAL_VAR_TYPE_MATERIAL,
};

// Row-major 4x4 (Source's VMatrix): texture transforms apply as uv' = M * (u, v, 0, 1).
using VarMatrix = std::array<float, 16>;

class IMaterialVar {
 public:
  virtual const char* GetName() const = 0;
  virtual MaterialVarType_t GetType() const = 0;
  // False for vars the VMT did not set and no shader default filled (Source: IsDefined()).
  virtual bool IsDefined() const = 0;
  virtual void SetUndefined() = 0;

  virtual float GetFloatValue() const = 0;
  virtual int GetIntValue() const = 0;
  virtual const char* GetStringValue() const = 0;
  // Up to 4 components; GetVecSize says how many the value has (1 for a number).
  virtual const float* GetVecValue() const = 0;
  virtual void GetVecValue(float* out, int count) const = 0;
  virtual int GetVecSize() const = 0;
  virtual ITexture* GetTextureValue() = 0;
  virtual bool IsTexture() const = 0;
  virtual const VarMatrix& GetMatrixValue() const = 0;

  // Setters change the type and mark the owning material for a new shadow snapshot (Source
  // re-snapshots when a var changes state the shader set at shadow time).
  virtual void SetFloatValue(float value) = 0;
  virtual void SetIntValue(int value) = 0;
  virtual void SetStringValue(const char* value) = 0;
  virtual void SetVecValue(const float* values, int count) = 0;
  virtual void SetTextureValue(ITexture* texture) = 0;
  virtual void SetMatrixValue(const VarMatrix& matrix) = 0;

  virtual IMaterial* GetOwningMaterial() = 0;

 protected:
  virtual ~IMaterialVar() = default;
};

}  // namespace p9
