// CMaterialVar: IMaterialVar with Source's typing of VMT text (see imaterialvar.h).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>

#include "materialsystem/imaterialvar.h"

namespace p9 {

class CMaterialVar final : public IMaterialVar {
 public:
  // `changed` runs after every setter (the material's re-snapshot trigger).
  CMaterialVar(IMaterial* owner, std::string name, std::function<void()> changed);
  ~CMaterialVar() override;
  CMaterialVar(const CMaterialVar&) = delete;
  CMaterialVar& operator=(const CMaterialVar&) = delete;

  // Types the text as Source does: vector, 0-255 colour, int, float, matrix or string.
  void SetFromVmtText(std::string_view text);

  const char* GetName() const override { return name_.c_str(); }
  MaterialVarType_t GetType() const override { return type_; }
  bool IsDefined() const override { return type_ != MATERIAL_VAR_TYPE_UNDEFINED; }
  void SetUndefined() override;
  float GetFloatValue() const override { return vec_[0]; }
  int GetIntValue() const override { return int_; }
  const char* GetStringValue() const override { return string_.c_str(); }
  const float* GetVecValue() const override { return vec_.data(); }
  void GetVecValue(float* out, int count) const override;
  int GetVecSize() const override { return vec_size_; }
  ITexture* GetTextureValue() override { return texture_; }
  bool IsTexture() const override { return type_ == MATERIAL_VAR_TYPE_TEXTURE && texture_ != nullptr; }
  const VarMatrix& GetMatrixValue() const override { return matrix_; }
  void SetFloatValue(float value) override;
  void SetIntValue(int value) override;
  void SetStringValue(const char* value) override;
  void SetVecValue(const float* values, int count) override;
  void SetTextureValue(ITexture* texture) override;
  void SetMatrixValue(const VarMatrix& matrix) override;
  IMaterial* GetOwningMaterial() override { return owner_; }

 private:
  void SetScalars(float value, int int_value);
  void ReleaseTexture();

  IMaterial* owner_;
  std::string name_;
  std::function<void()> changed_;
  MaterialVarType_t type_ = MATERIAL_VAR_TYPE_UNDEFINED;
  std::string string_;
  std::array<float, 4> vec_{0, 0, 0, 0};
  int vec_size_ = 0;
  int int_ = 0;
  ITexture* texture_ = nullptr;  // referenced while held
  VarMatrix matrix_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// Source's texture-transform text: "center cx cy scale sx sy rotate degrees translate tx ty"
// (any subset, in that order of application: -center, scale, rotate, +center, translate).
// False when the text is not one.
[[nodiscard]] bool ParseTextureTransform(std::string_view text, VarMatrix& out);

}  // namespace p9
