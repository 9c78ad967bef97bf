// Compiles every non-skipped combo of one shader source (Source: shadercompile.exe) into a combo
// archive, validating each combo against the shader's profile.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shadercompile/archive.h"
#include "shadercompile/combo.h"
#include "shadercompile/diagnostic.h"
#include "shadercompile/profile.h"

namespace p9 {

struct ShaderCompileOptions {
  std::optional<Profile> profile;  // overrides `// PROFILE:` and the file-name suffix
  int jobs = 0;                    // worker threads; 0 = hardware concurrency
  std::vector<std::string> include_dirs;  // `#include` search directories (ValidateOptions::include_dirs)
};

struct ShaderCompileResult {
  bool ok = false;
  std::string shader_name;  // file stem: the name of the archive and the index classes
  Profile profile = Profile::kPs30;
  ComboHeader header;
  ComboArchive archive;
  std::vector<ShaderDiagnostic> diagnostics;  // deduplicated over combos, each naming its first combo
  int combos_compiled = 0;
  int combos_skipped = 0;
  std::vector<std::string> included_files;  // every file an #include opened in any combo, sorted, unique
};

// The profile of a shader: `explicit_profile`, else its `// PROFILE:` line, else a Source-style
// name suffix (`_ps20b`, `_ps30`, `_vs20`, `_vs30`, `_ps20`), else the extension (.vert/.frag
// give vs_3_0 / ps_3_0).
[[nodiscard]] std::optional<Profile> ResolveProfile(const std::string& source, const std::string& path,
                                                    std::optional<Profile> explicit_profile);

[[nodiscard]] ShaderCompileResult CompileShaderCombos(const std::string& source, const std::string& path,
                                                      const ShaderCompileOptions& options);

// Compiles combos on first use and keeps them, so a scene pays only for the combos it draws.
class ComboCache {
 public:
  ComboCache(std::string source, std::string path, Profile profile, std::vector<std::string> include_dirs = {});
  // SPIR-V of (static index, dynamic index); empty if skipped, out of range or invalid, with the
  // reasons appended to `diagnostics`. Thread-safe; the span stays valid while the cache lives.
  std::span<const std::uint32_t> Get(std::int64_t static_index, std::int64_t dynamic_index,
                                     std::vector<ShaderDiagnostic>* diagnostics = nullptr);
  const ComboHeader& header() const { return header_; }

 private:
  std::string source_;
  std::string path_;
  Profile profile_;
  std::vector<std::string> include_dirs_;
  ComboHeader header_;
  std::mutex mutex_;
  std::map<std::int64_t, std::vector<std::uint32_t>> compiled_;
};

}  // namespace p9
