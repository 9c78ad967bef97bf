// Combo archives: one file per shader, like Source's .vcs — a header naming the shader, its
// profile and combo variables, then the SPIR-V of every compiled (non-skipped) combo.
//
// Layout (little-endian u32 words): magic 'P9CA', version 1, stage, profile, name, static and
// dynamic variables (name, min, max), entry count, entries {combo index, word offset, word
// count} sorted by index, then the SPIR-V words. Strings are a u32 length and bytes padded to 4.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shadercompile/combo.h"
#include "shadercompile/profile.h"

namespace p9 {

class ComboArchive {
 public:
  struct Entry {
    std::int64_t combo_index = 0;  // static index + dynamic index
    std::vector<std::uint32_t> spirv;
  };

  ComboArchive() = default;
  ComboArchive(std::string shader_name, Profile profile, ComboHeader header);

  void Add(std::int64_t combo_index, std::vector<std::uint32_t> spirv);
  std::vector<std::uint8_t> Serialize() const;
  [[nodiscard]] bool WriteFile(const std::string& path, std::string* error) const;

  [[nodiscard]] static std::optional<ComboArchive> Parse(std::span<const std::uint8_t> bytes, std::string* error);
  [[nodiscard]] static std::optional<ComboArchive> ReadFile(const std::string& path, std::string* error);

  // SPIR-V of the combo with these indices (what <shader>_Static_Index / _Dynamic_Index::GetIndex
  // return); empty when the combo was skipped or is out of range.
  std::span<const std::uint32_t> Find(std::int64_t static_index, std::int64_t dynamic_index) const;
  std::span<const std::uint32_t> Find(std::int64_t combo_index) const;

  const std::string& shader_name() const { return shader_name_; }
  Profile profile() const { return profile_; }
  ShaderStage stage() const { return GetProfileLimits(profile_).stage; }
  const ComboHeader& header() const { return header_; }  // variables only (no SKIP expressions)
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string shader_name_;
  Profile profile_ = Profile::kPs30;
  ComboHeader header_;
  std::vector<Entry> entries_;  // sorted by combo_index
};

}  // namespace p9
