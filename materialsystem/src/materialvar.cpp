#include "materialvar.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "materialsystem/itexture.h"
#include "texturesearch.h"

namespace p9 {
namespace {

constexpr float kPi = 3.14159265358979f;

std::vector<std::string> Tokens(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream stream{std::string(text)};
  for (std::string token; stream >> token;) out.push_back(token);
  return out;
}

// A whole token as a finite float (".8", "1e-3", "-2"); nullopt otherwise.
std::optional<float> ParseFloat(const std::string& token) {
  if (token.empty()) return std::nullopt;
  char* end = nullptr;
  const float value = std::strtof(token.c_str(), &end);
  if (end != token.c_str() + token.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

VarMatrix Multiply(const VarMatrix& a, const VarMatrix& b) {
  VarMatrix out{};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c)
      for (std::size_t k = 0; k < 4; ++k) out[r * 4 + c] += a[r * 4 + k] * b[k * 4 + c];
  return out;
}

VarMatrix Translation(float x, float y) { return {1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, 0, 0, 0, 0, 1}; }

// "[1 2 3]" or "{255 128 0}" (divided by 255) with 1..4 components.
bool ParseVector(std::string_view text, std::array<float, 4>& out, int& size) {
  if (text.size() < 2) return false;
  const char open = text.front();
  const char close = open == '[' ? ']' : (open == '{' ? '}' : '\0');
  if (close == '\0' || text.back() != close) return false;
  const std::vector<std::string> tokens = Tokens(text.substr(1, text.size() - 2));
  if (tokens.empty() || tokens.size() > 4) return false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::optional<float> value = ParseFloat(tokens[i]);
    if (!value) return false;
    out[i] = open == '{' ? *value / 255.0f : *value;
  }
  size = static_cast<int>(tokens.size());
  return true;
}

}  // namespace

bool ParseTextureTransform(std::string_view text, VarMatrix& out) {
  const std::vector<std::string> tokens = Tokens(text);
  float cx = 0.5f, cy = 0.5f, sx = 1, sy = 1, degrees = 0, tx = 0, ty = 0;
  std::size_t i = 0;
  bool any = false;
  auto read = [&](float& value) {
    if (i >= tokens.size()) return false;
    const std::optional<float> v = ParseFloat(tokens[i++]);
    if (v) value = *v;
    return v.has_value();
  };
  while (i < tokens.size()) {
    const std::string word = ToLower(tokens[i++]);
    bool ok = false;
    if (word == "center") ok = read(cx) && read(cy);
    else if (word == "scale") ok = read(sx) && read(sy);
    else if (word == "rotate") ok = read(degrees);
    else if (word == "translate") ok = read(tx) && read(ty);
    if (!ok) return false;
    any = true;
  }
  if (!any) return false;
  const float radians = degrees * kPi / 180.0f;
  const float c = std::cos(radians), s = std::sin(radians);
  const VarMatrix scale{sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const VarMatrix rotate{c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  out = Multiply(Translation(cx + tx, cy + ty), Multiply(rotate, Multiply(scale, Translation(-cx, -cy))));
  return true;
}

CMaterialVar::CMaterialVar(IMaterial* owner, std::string name, std::function<void()> changed)
    : owner_(owner), name_(std::move(name)), changed_(std::move(changed)) {}

CMaterialVar::~CMaterialVar() { ReleaseTexture(); }

void CMaterialVar::ReleaseTexture() {
  if (texture_ != nullptr) texture_->DecrementReferenceCount();
  texture_ = nullptr;
}

void CMaterialVar::SetScalars(float value, int int_value) {
  vec_ = {value, value, value, value};
  vec_size_ = 1;
  int_ = int_value;
}

void CMaterialVar::SetFromVmtText(std::string_view text) {
  ReleaseTexture();
  string_ = std::string(text);
  std::array<float, 4> vec{0, 0, 0, 0};
  int size = 0;
  if (ParseVector(text, vec, size)) {
    type_ = MATERIAL_VAR_TYPE_VECTOR;
    vec_ = vec;
    vec_size_ = size;
    int_ = static_cast<int>(vec[0]);
  } else if (const std::optional<float> number = ParseFloat(string_)) {
    const bool integral = string_.find_first_of(".eE") == std::string::npos;
    type_ = integral ? MATERIAL_VAR_TYPE_INT : MATERIAL_VAR_TYPE_FLOAT;
    SetScalars(*number, static_cast<int>(*number));
  } else if (ParseTextureTransform(text, matrix_)) {
    type_ = MATERIAL_VAR_TYPE_MATRIX;
  } else {
    type_ = MATERIAL_VAR_TYPE_STRING;
    SetScalars(0, 0);  // Source's GetFloatValue of a string var is 0 (atof of a word)
  }
  if (changed_) changed_();
}

void CMaterialVar::SetUndefined() {
  ReleaseTexture();
  type_ = MATERIAL_VAR_TYPE_UNDEFINED;
  string_.clear();
  SetScalars(0, 0);
  vec_size_ = 0;
  if (changed_) changed_();
}

void CMaterialVar::GetVecValue(float* out, int count) const {
  for (int i = 0; i < count && i < 4; ++i) out[i] = vec_size_ == 1 ? vec_[0] : vec_[static_cast<std::size_t>(i)];
}

void CMaterialVar::SetFloatValue(float value) {
  ReleaseTexture();
  type_ = MATERIAL_VAR_TYPE_FLOAT;
  SetScalars(value, static_cast<int>(value));
  string_ = std::to_string(value);
  if (changed_) changed_();
}

void CMaterialVar::SetIntValue(int value) {
  ReleaseTexture();
  type_ = MATERIAL_VAR_TYPE_INT;
  SetScalars(static_cast<float>(value), value);
  string_ = std::to_string(value);
  if (changed_) changed_();
}

void CMaterialVar::SetStringValue(const char* value) { SetFromVmtText(value == nullptr ? "" : value); }

void CMaterialVar::SetVecValue(const float* values, int count) {
  ReleaseTexture();
  type_ = MATERIAL_VAR_TYPE_VECTOR;
  vec_size_ = std::clamp(count, 0, 4);
  vec_ = {0, 0, 0, 0};
  for (int i = 0; i < vec_size_; ++i) vec_[static_cast<std::size_t>(i)] = values[i];
  int_ = static_cast<int>(vec_[0]);
  if (changed_) changed_();
}

void CMaterialVar::SetTextureValue(ITexture* texture) {
  if (texture != nullptr) texture->IncrementReferenceCount();
  ReleaseTexture();
  texture_ = texture;
  type_ = MATERIAL_VAR_TYPE_TEXTURE;
  if (texture != nullptr) string_ = texture->GetName();
  if (changed_) changed_();
}

void CMaterialVar::SetMatrixValue(const VarMatrix& matrix) {
  ReleaseTexture();
  type_ = MATERIAL_VAR_TYPE_MATRIX;
  matrix_ = matrix;
  if (changed_) changed_();
}

}  // namespace p9
