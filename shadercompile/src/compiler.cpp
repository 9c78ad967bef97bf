#include "shadercompile/compiler.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>
#include <thread>

#include "shadercompile/validator.h"

namespace p9 {
namespace {

std::optional<Profile> ProfileFromSuffix(const std::string& stem) {
  const std::size_t underscore = stem.rfind('_');
  if (underscore == std::string::npos) return std::nullopt;
  return ParseProfile(stem.substr(underscore + 1));
}

struct ComboOutcome {
  std::vector<ShaderDiagnostic> diagnostics;
  std::vector<std::uint32_t> spirv;
  std::vector<std::string> included_files;
};

ComboOutcome CompileCombo(const std::string& source, const std::string& path, Profile profile, const ComboHeader& header,
                          const Combo& combo, const std::vector<std::string>& include_dirs) {
  ValidateOptions options;
  options.profile = profile;
  options.file_name = path;
  options.defines = ComboDefines(header, combo);
  options.include_dirs = include_dirs;
  ValidationResult result = ValidateShader(source, options);
  ComboOutcome outcome{std::move(result.diagnostics), {}, std::move(result.included_files)};
  if (result.ok()) outcome.spirv = std::move(result.spirv);
  return outcome;
}

// Identical messages from many combos are reported once, naming the first combo that hit them.
void Merge(const ComboHeader& header, const Combo& combo, std::vector<ShaderDiagnostic>& from, std::set<std::string>& seen,
           std::vector<ShaderDiagnostic>& into) {
  for (ShaderDiagnostic& d : from) {
    if (d.severity == ShaderSeverity::kNote) continue;
    if (!seen.insert(FormatDiagnostic(d)).second) continue;
    if (!header.statics.empty() || !header.dynamics.empty()) d.message += " [combo " + DescribeCombo(header, combo) + "]";
    into.push_back(std::move(d));
  }
}

}  // namespace

std::optional<Profile> ResolveProfile(const std::string& source, const std::string& path,
                                      std::optional<Profile> explicit_profile) {
  if (explicit_profile) return explicit_profile;
  const ComboHeader header = ParseComboHeader(source, path, std::nullopt, nullptr);
  if (header.declared_profile) return header.declared_profile;
  const std::filesystem::path p(path);
  if (auto suffix = ProfileFromSuffix(p.stem().string())) return suffix;
  if (p.extension() == ".vert") return Profile::kVs30;
  if (p.extension() == ".frag") return Profile::kPs30;
  return std::nullopt;
}

ShaderCompileResult CompileShaderCombos(const std::string& source, const std::string& path,
                                        const ShaderCompileOptions& options) {
  ShaderCompileResult result;
  result.shader_name = std::filesystem::path(path).stem().string();
  const auto profile = ResolveProfile(source, path, options.profile);
  if (!profile) {
    result.diagnostics.push_back({path, 1, 1, ShaderSeverity::kError, Rule::kComboSyntax,
                                  "no profile: add '// PROFILE: ps_3_0', a _ps30-style name suffix, or pass --profile"});
    return result;
  }
  result.profile = *profile;
  result.header = ParseComboHeader(source, path, profile, &result.diagnostics);
  result.archive = ComboArchive(result.shader_name, *profile, result.header);
  const std::vector<Combo> combos = EnumerateCombos(result.header);
  result.combos_skipped = static_cast<int>(result.header.TotalCount() - static_cast<std::int64_t>(combos.size()));

  std::vector<ComboOutcome> outcomes(combos.size());
  std::atomic<std::size_t> next{0};
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = std::min<std::size_t>(options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : hardware,
                                                 std::max<std::size_t>(1, combos.size()));
  auto work = [&] {
    for (std::size_t i = next++; i < combos.size(); i = next++) outcomes[i] = CompileCombo(source, path, *profile, result.header, combos[i], options.include_dirs);
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < jobs; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  std::set<std::string> seen, included;
  for (std::size_t i = 0; i < combos.size(); ++i) {
    included.insert(outcomes[i].included_files.begin(), outcomes[i].included_files.end());
    Merge(result.header, combos[i], outcomes[i].diagnostics, seen, result.diagnostics);
    if (!outcomes[i].spirv.empty()) {
      result.archive.Add(combos[i].index(), std::move(outcomes[i].spirv));
      ++result.combos_compiled;
    }
  }
  result.included_files.assign(included.begin(), included.end());
  result.ok = std::none_of(result.diagnostics.begin(), result.diagnostics.end(),
                           [](const ShaderDiagnostic& d) { return d.severity == ShaderSeverity::kError; });
  return result;
}

ComboCache::ComboCache(std::string source, std::string path, Profile profile, std::vector<std::string> include_dirs)
    : source_(std::move(source)), path_(std::move(path)), profile_(profile), include_dirs_(std::move(include_dirs)),
      header_(ParseComboHeader(source_, path_, profile_, nullptr)) {}

std::span<const std::uint32_t> ComboCache::Get(std::int64_t static_index, std::int64_t dynamic_index,
                                               std::vector<ShaderDiagnostic>* diagnostics) {
  const std::int64_t index = static_index + dynamic_index;
  {
    std::lock_guard lock(mutex_);
    if (auto it = compiled_.find(index); it != compiled_.end()) return it->second;
  }
  // Decode digits from the lowest: a value's residue modulo its range count picks it uniquely
  // (values are not offset by min, so dividing from the top would be ambiguous).
  Combo combo;
  bool valid = true;
  auto decode = [&valid](const std::vector<ComboVar>& vars, std::int64_t rest, std::vector<int>& values) {
    for (const ComboVar& var : vars) {
      const std::int64_t c = var.count();
      const std::int64_t value = var.min + (((rest - var.min) % c) + c) % c;
      values.push_back(static_cast<int>(value));
      rest = (rest - value) / c;
    }
    valid = valid && rest == 0;
  };
  const std::int64_t dynamic_count = header_.DynamicCount();
  valid = static_index >= 0 && dynamic_index >= 0 && static_index % dynamic_count == 0;
  decode(header_.statics, static_index / dynamic_count, combo.static_values);
  decode(header_.dynamics, dynamic_index, combo.dynamic_values);
  combo.static_index = static_index;
  combo.dynamic_index = dynamic_index;
  if (!valid || IsSkipped(header_, combo)) return {};
  ComboOutcome outcome = CompileCombo(source_, path_, profile_, header_, combo, include_dirs_);
  if (diagnostics) diagnostics->insert(diagnostics->end(), outcome.diagnostics.begin(), outcome.diagnostics.end());
  if (outcome.spirv.empty()) return {};
  std::lock_guard lock(mutex_);
  return compiled_.emplace(index, std::move(outcome.spirv)).first->second;
}

}  // namespace p9
