// VMT reading: patch expansion, fallback/conditional blocks, conditional keys (see vmt.h).
#include "materialsystem/vmt.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <iterator>

#include "filesystem/filesystem.h"

#include "texturesearch.h"
#include "tier1/keyvalues.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

constexpr std::array kSourceShaders = {
    "LightmappedGeneric", "VertexLitGeneric", "UnlitGeneric",   "UnlitTwoTexture", "WorldVertexTransition",
    "WorldTwoTextureBlend", "LightmappedTwoTexture", "Water",  "Refract",         "Sky",
    "Cable",              "Teeth",            "Eyes",           "EyeRefract",      "SpriteCard",
    "Sprite",             "DecalModulate",    "Modulate",       "Wireframe",       "WindowImposter",
    "MonitorScreen",      "ShatteredGlass",   "Core",           "Bik",             "SplineRope",
    "Shadow",             "DepthWrite",       "Engine_Post",    "Character",       "ParticleSphere",
    "AfterShock",         "Decal",            "LightmappedReflective", "VortWarp",  "WorldGGX",
    "PBR",                "Cloud",            "SkyFog"};

KeyValues* DirectChild(const KeyValues& block, std::string_view name) {
  const std::string wanted = ToLower(name);
  for (std::size_t i = 0; i < block.GetSubKeyCount(); ++i)
    if (ToLower(block.GetSubKey(i)->GetName()) == wanted) return block.GetSubKey(i);
  return nullptr;
}

std::optional<int> ParseInt(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// "<", "<=", ">", ">=" then a number: the comparison of `actual` with it; nullopt if malformed.
std::optional<bool> Compare(std::string_view text, int actual, const auto& parse_level) {
  std::string_view op;
  for (std::string_view candidate : {"<=", ">=", "<", ">"})
    if (text.starts_with(candidate)) {
      op = candidate;
      break;
    }
  if (op.empty()) return std::nullopt;
  const std::optional<int> level = parse_level(text.substr(op.size()));
  if (!level) return std::nullopt;
  if (op == "<") return actual < *level;
  if (op == "<=") return actual <= *level;
  if (op == ">") return actual > *level;
  return actual >= *level;
}

std::optional<int> ParseDxLevel(std::string_view text) {
  if (!text.starts_with("dx")) return std::nullopt;
  text.remove_prefix(2);
  if (text == "90_20b") return 95;
  const std::optional<int> level = ParseInt(text);
  constexpr std::array kLevels = {60, 70, 80, 81, 90, 95, 98, 100};
  if (!level || std::find(kLevels.begin(), kLevels.end(), *level) == kLevels.end()) return std::nullopt;
  return level;
}

// A DX level or GPU level comparison ("<dx90", "gpu>=2"), lowercase; nullopt when not one.
std::optional<bool> EvaluateLevelCondition(std::string_view lower, const VmtHardware& hw) {
  if (lower.starts_with("gpu")) return Compare(lower.substr(3), hw.gpu_level, ParseInt);
  return Compare(lower, hw.dx_level, ParseDxLevel);
}

// Whether a sub-block applies on `hw`; nullopt when the name is not a condition parallax9 knows.
std::optional<bool> EvaluateBlockCondition(std::string_view name, std::string_view shader, const VmtHardware& hw) {
  std::string lower = ToLower(name);
  if (auto level = EvaluateLevelCondition(lower, hw)) return level;
  if (lower.starts_with("sdk_")) lower.erase(0, 4);
  const std::string prefix = ToLower(shader) + "_";
  if (!lower.starts_with(prefix)) return std::nullopt;
  const std::string suffix = lower.substr(prefix.size());
  if (suffix == "dx9" || suffix == "dx90" || suffix == "dx95") return hw.dx_level >= 90;
  if (suffix == "hdr_dx9") return hw.dx_level >= 90 && hw.hdr;
  if (suffix == "ldr") return !hw.hdr;
  if (suffix == "dx8" || suffix == "dx80" || suffix == "dx81" || suffix == "dx7" || suffix == "dx6") return hw.dx_level < 90;
  return std::nullopt;
}

// The condition before `?` in a key ("srgb?$basetexture"); nullopt when unknown.
std::optional<bool> EvaluateKeyCondition(std::string_view condition, const VmtHardware& hw) {
  const bool negate = condition.starts_with('!');
  if (negate) condition.remove_prefix(1);
  const std::string lower = ToLower(condition);
  std::optional<bool> value = EvaluateLevelCondition(lower, hw);
  if (!value) {
    if (lower == "srgb" || lower == "srgb_pc") value = hw.srgb;
    else if (lower == "hdr") value = hw.hdr;
    else if (lower == "ldr") value = !hw.hdr;
    else if (lower == "360" || lower == "x360" || lower == "ps3" || lower == "lowfill") value = false;
  }
  if (!value) return std::nullopt;
  return negate ? !*value : *value;
}

struct Reader {
  const VmtFileReader& read;
  Diagnostics& diagnostics;
  const VmtHardware& hardware;
  VmtMaterial& out;
  std::vector<std::string> chain;  // lowercase paths being read, for cycle detection

  std::unique_ptr<KeyValues> LoadTree(std::string_view name, const std::string& from, int depth);
  void ApplyPatch(KeyValues& base, const KeyValues& patch, const std::string& file);
  void Flatten(const KeyValues& block, std::string_view shader);
  void SetParam(std::string key, std::string value);
};

void Reader::SetParam(std::string key, std::string value) {
  key = ToLower(key);
  for (VmtParam& p : out.params)
    if (p.key == key) {
      p.value = std::move(value);  // a later definition wins, as Source re-sets the var
      return;
    }
  out.params.push_back({std::move(key), std::move(value)});
}

// insert: every key set or added (blocks merged); replace: only keys the base has.
void MergeInto(KeyValues& base, const KeyValues& section, bool add_missing, std::vector<std::string>& ignored) {
  for (std::size_t i = 0; i < section.GetSubKeyCount(); ++i) {
    const KeyValues& key = *section.GetSubKey(i);
    KeyValues* existing = DirectChild(base, key.GetName());
    if (existing == nullptr) {
      if (add_missing)
        base.AddSubKey(key.MakeCopy());
      else
        ignored.push_back(key.GetName());
    } else if (key.IsBlock() && existing->IsBlock()) {
      MergeInto(*existing, key, add_missing, ignored);
    } else if (key.IsBlock() || existing->IsBlock()) {
      base.AddSubKey(key.MakeCopy());  // a value replaced by a block or back: the new form wins
      base.RemoveSubKey(existing);
    } else {
      existing->SetValue(key.GetValue());
    }
  }
}

void Reader::ApplyPatch(KeyValues& base, const KeyValues& patch, const std::string& file) {
  std::vector<std::string> ignored;
  for (std::size_t i = 0; i < patch.GetSubKeyCount(); ++i) {
    const KeyValues& section = *patch.GetSubKey(i);
    const std::string lower = ToLower(section.GetName());
    if (lower == "insert" || lower == "replace")
      MergeInto(base, section, lower == "insert", ignored);
    else if (lower != "include")
      out.notes.push_back(file + ": patch key '" + section.GetName() + "' is not include, insert or replace; ignored");
  }
  for (const std::string& key : ignored)
    out.notes.push_back(file + ": replace of '" + key + "', which the included material does not set; ignored (as Source)");
}

std::unique_ptr<KeyValues> Reader::LoadTree(std::string_view name, const std::string& from, int depth) {
  const std::string normalized = NormalizeMaterialName(name);
  const FileData data = read(normalized);
  if (data.status == ReadStatus::kNotFound) {
    diagnostics.Error({from.empty() ? "materials/" + normalized + ".vmt" : from, 0, 0},
                      "material " + QuoteForMessage(normalized) + " not found in any search path");
    return nullptr;
  }
  if (data.status == ReadStatus::kError) {
    diagnostics.Error({data.origin, 0, 0}, data.error);
    return nullptr;
  }
  const std::string& file = data.origin;
  const std::string key = ToLower(file);
  if (std::find(chain.begin(), chain.end(), key) != chain.end()) {
    diagnostics.Error({file, 0, 0}, "patch include cycle: " + QuoteForMessage(normalized) + " includes itself");
    return nullptr;
  }
  out.files.emplace_back(file);
  KeyValuesOptions options;
  options.escapes = false;  // VMTs hold Windows paths; Source reads them without escapes
  KeyValues document;
  if (!document.LoadFromBuffer(file, data.Text(), &diagnostics, options)) return nullptr;
  KeyValues* root = document.GetSubKeyCount() > 0 ? document.GetSubKey(0) : nullptr;
  if (root == nullptr || !root->IsBlock()) {
    diagnostics.Error({file, 1, 1}, "expected a shader name followed by a { } block, found " +
                                       (root == nullptr ? std::string("an empty file") : QuoteForMessage(root->GetName())));
    return nullptr;
  }
  if (ToLower(root->GetName()) != "patch") return root->MakeCopy();
  const char* include = root->GetString("include", "");
  if (*include == '\0') {
    diagnostics.Error({file, 0, 0}, "patch material has no \"include\" key naming the material it patches");
    return nullptr;
  }
  if (depth >= kMaxPatchDepth) {
    diagnostics.Error({file, 0, 0}, "patch includes nest deeper than " + std::to_string(kMaxPatchDepth) + " levels at " +
                                        QuoteForMessage(include));
    return nullptr;
  }
  out.includes.emplace_back(include);
  chain.push_back(key);
  std::unique_ptr<KeyValues> base = LoadTree(include, file, depth + 1);
  chain.pop_back();
  if (base) ApplyPatch(*base, *root, file);
  return base;
}

void Reader::Flatten(const KeyValues& block, std::string_view shader) {
  for (std::size_t i = 0; i < block.GetSubKeyCount(); ++i) {
    const KeyValues& key = *block.GetSubKey(i);
    const std::string& name = key.GetName();
    if (key.IsBlock()) {
      if (ToLower(name) == "proxies") {
        for (std::size_t p = 0; p < key.GetSubKeyCount(); ++p) out.proxies.push_back(key.GetSubKey(p)->GetName());
      } else if (const std::optional<bool> applies = EvaluateBlockCondition(name, shader, hardware)) {
        if (*applies) Flatten(key, shader);
      } else {
        out.notes.push_back("block '" + name + "' is not a fallback or condition parallax9 knows; ignored");
      }
      continue;
    }
    const std::size_t question = name.find('?');
    if (question == std::string::npos) {
      SetParam(name, key.GetValue());
      continue;
    }
    const std::optional<bool> applies = EvaluateKeyCondition(std::string_view(name).substr(0, question), hardware);
    if (!applies)
      out.notes.push_back("key '" + name + "' has a condition parallax9 does not know; ignored");
    else if (*applies)
      SetParam(name.substr(question + 1), key.GetValue());
  }
}

}  // namespace

std::optional<std::string_view> VmtMaterial::Find(std::string_view key) const {
  const std::string wanted = ToLower(key);
  for (const VmtParam& p : params)
    if (p.key == wanted) return p.value;
  return std::nullopt;
}

std::string NormalizeMaterialName(std::string_view name) {
  std::string out(name);
  std::replace(out.begin(), out.end(), '\\', '/');
  while (!out.empty() && out.front() == '/') out.erase(0, 1);
  if (HasPrefixIgnoreCase(out, "materials/")) out.erase(0, 10);
  if (out.size() > 4 && ToLower(out.substr(out.size() - 4)) == ".vmt") out.resize(out.size() - 4);
  return out;
}

std::string NormalizeShaderName(std::string_view shader) {
  if (HasPrefixIgnoreCase(shader, "sdk_")) shader.remove_prefix(4);
  const std::string lower = ToLower(shader);
  for (const char* known : kSourceShaders)
    if (ToLower(known) == lower) return known;
  return std::string(shader);
}

VmtFileReader FileSystemVmtReader(const FileSystem& filesystem) {
  return [&filesystem](std::string_view name) { return filesystem.ReadFile("materials/" + std::string(name) + ".vmt"); };
}

std::optional<VmtMaterial> LoadVmt(std::string_view name, const VmtFileResolver& resolve, Diagnostics& diagnostics,
                                   const VmtHardware& hardware) {
  // A resolved path is read as a loose file; its origin is the path, as before.
  const VmtFileReader read = [&resolve](std::string_view material) {
    FileData data;
    const std::optional<std::filesystem::path> path = resolve(material);
    if (!path) return data;
    data.origin = path->string();
    std::ifstream in(*path, std::ios::binary);
    if (!in) {
      data.status = ReadStatus::kError;
      data.error = "cannot open file";
      return data;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    data.bytes.resize(text.size());
    std::transform(text.begin(), text.end(), data.bytes.begin(), [](char c) { return static_cast<std::byte>(c); });
    data.status = ReadStatus::kOk;
    return data;
  };
  return LoadVmt(name, read, diagnostics, hardware);
}

std::optional<VmtMaterial> LoadVmt(std::string_view name, const VmtFileReader& read, Diagnostics& diagnostics,
                                   const VmtHardware& hardware) {
  VmtMaterial material;
  Reader reader{read, diagnostics, hardware, material, {}};
  std::unique_ptr<KeyValues> root = reader.LoadTree(name, "", 0);
  if (!root) return std::nullopt;
  material.shader = root->GetName();
  reader.Flatten(*root, NormalizeShaderName(material.shader));
  if (!material.proxies.empty())
    material.notes.push_back(std::to_string(material.proxies.size()) + " material prox" + (material.proxies.size() == 1 ? "y" : "ies") +
                             " parsed and not run");
  return material;
}

}  // namespace p9
