// KeyValues2: the text encoding of Source's DMX files (keyvalues2 version 1), used for VPD
// files. A document is a set of elements; each has a type name, a unique id ("elementid") and
// typed attributes. Element attributes either nest an element inline or refer to one by id.
//
//   <!-- dmx encoding keyvalues2 1 format vpd 1 -->
//   "DmElement"
//   {
//       "id" "elementid" "8e2e7d3b-4c52-4d63-9c3b-0a2d5e4f6a71"
//       "origin" "vector3" "0 0 64"
//       "rows" "float_array" [ "1", "0", "0" ]
//   }
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include "tier1/diagnostic.h"

namespace p9 {

// Source's DmAttributeType_t order (datamodel/attributeflags.h), without the array variants:
// an attribute carries the base type plus an is_array flag.
enum class DmAttributeType {
  Element, Int, Float, Bool, String, Binary, Time, Color,
  Vector2, Vector3, Vector4, QAngle, Quaternion, Matrix,
};

// Floats per value for the tuple types (vector2/3/4, qangle, quaternion, matrix: 16); 1 for
// float and time, 0 for the rest.
int DmFloatCount(DmAttributeType type);
// "int", "vector3", ... and with is_array "int_array", ...
std::string DmAttributeTypeName(DmAttributeType type, bool is_array);
struct DmTypeName {
  DmAttributeType type;
  bool is_array;
};
// Parses a type name as written in a file; nullopt for anything else (an inline element type).
[[nodiscard]] std::optional<DmTypeName> ParseDmAttributeType(std::string_view name);

class DmElement;
struct DmColor {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const DmColor&) const = default;
};
using DmBinary = std::vector<std::uint8_t>;
using DmFloats = std::vector<float>;  // float, time and the tuple types; size is DmFloatCount
// One value of an attribute. Elements are non-owning (the document owns every element) and may
// be null ("element" "").
using DmValue = std::variant<DmElement*, std::int32_t, bool, std::string, DmBinary, DmColor, DmFloats>;

struct DmAttribute {
  std::string name;
  DmAttributeType type = DmAttributeType::String;
  bool is_array = false;
  std::vector<DmValue> values;  // exactly one unless is_array
};

class DmElement {
 public:
  DmElement(std::string type, std::string id) : type_(std::move(type)), id_(std::move(id)) {}

  const std::string& GetType() const { return type_; }
  const std::string& GetId() const { return id_; }
  std::string GetName() const { return GetString("name"); }

  const std::vector<DmAttribute>& Attributes() const { return attributes_; }
  std::vector<DmAttribute>& Attributes() { return attributes_; }
  // Attribute names are case-sensitive in DMX.
  const DmAttribute* Find(std::string_view name) const;
  DmAttribute* Find(std::string_view name);
  // Adds or replaces an attribute; values must match the type (a precondition, checked).
  DmAttribute& Set(std::string_view name, DmAttributeType type, bool is_array, std::vector<DmValue> values);

  void SetInt(std::string_view name, std::int32_t value);
  void SetFloat(std::string_view name, float value);
  void SetBool(std::string_view name, bool value);
  void SetString(std::string_view name, std::string_view value);
  void SetFloats(std::string_view name, DmAttributeType type, DmFloats value);  // vector3 etc.
  void SetElement(std::string_view name, DmElement* value);

  // Defaults when the attribute is missing or has another type.
  std::int32_t GetInt(std::string_view name, std::int32_t default_value = 0) const;
  float GetFloat(std::string_view name, float default_value = 0.0f) const;
  bool GetBool(std::string_view name, bool default_value = false) const;
  std::string GetString(std::string_view name, std::string_view default_value = {}) const;
  DmFloats GetFloats(std::string_view name) const;
  DmElement* GetElement(std::string_view name) const;

 private:
  friend class DmxDocument;
  std::string type_;
  std::string id_;
  std::vector<DmAttribute> attributes_;
};

class DmxDocument {
 public:
  DmxDocument() = default;
  DmxDocument(const DmxDocument&) = delete;
  DmxDocument& operator=(const DmxDocument&) = delete;

  // The header's format name and version ("format vpd 1"); the encoding is keyvalues2 1.
  std::string format = "dmx";
  int format_version = 1;

  // Creates an element owned by the document. An empty id gets a fresh deterministic one.
  // Returns null when the id is already taken.
  [[nodiscard]] DmElement* CreateElement(std::string_view type, std::string_view name = {}, std::string_view id = {});
  DmElement* FindElement(std::string_view id) const;
  // Gives an element of this document a new id (empty: a fresh one). False if the id is taken.
  [[nodiscard]] bool SetElementId(DmElement* element, std::string_view id);
  const std::vector<std::unique_ptr<DmElement>>& Elements() const { return elements_; }
  // Top-level elements in file order; the writer starts from these.
  const std::vector<DmElement*>& Roots() const { return roots_; }
  void AddRoot(DmElement* element) { roots_.push_back(element); }
  void Clear();

  [[nodiscard]] bool LoadFromBuffer(std::string_view resource_name, std::string_view text, Diagnostics* diagnostics = nullptr);
  [[nodiscard]] bool LoadFromFile(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
  std::string SaveToString() const;
  [[nodiscard]] bool SaveToFile(const std::filesystem::path& path) const;

  // Same header, roots, elements (matched by id) and attribute values, in order.
  bool Equals(const DmxDocument& other) const;

 private:
  std::string NextId();
  std::vector<std::unique_ptr<DmElement>> elements_;
  std::vector<DmElement*> roots_;
  std::unordered_map<std::string, DmElement*> by_id_;
  std::uint64_t next_id_ = 1;
};

}  // namespace p9
