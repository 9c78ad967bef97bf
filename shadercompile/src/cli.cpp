#include "shadercompile/cli.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "shadercompile/compiler.h"
#include "shadercompile/validator.h"
#include "tier1/atomicfile.h"

namespace p9 {
namespace {

constexpr int kFits = 0, kViolates = 1, kUsage = 2;

bool ReadText(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

std::optional<ShaderStage> StageFrom(const std::string& stage, const std::string& file) {
  if (stage == "vs") return ShaderStage::kVertex;
  if (stage == "ps") return ShaderStage::kPixel;
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext == ".vert") return ShaderStage::kVertex;
  if (ext == ".frag") return ShaderStage::kPixel;
  return std::nullopt;
}

nlohmann::json ToJson(const ValidationResult& r, Profile profile) {
  nlohmann::json j;
  j["profile"] = std::string(ProfileName(profile));
  j["fits"] = r.ok();
  j["diagnostics"] = nlohmann::json::array();
  for (const ShaderDiagnostic& d : r.diagnostics) {
    const RuleInfo& info = GetRuleInfo(d.rule);
    j["diagnostics"].push_back({{"file", d.file}, {"line", d.line}, {"column", d.column},
                                {"severity", std::string(SeverityName(d.severity))}, {"code", std::string(info.code)},
                                {"fxc", std::string(info.fxc)}, {"message", d.message}});
  }
  j["loops"] = nlohmann::json::array();
  for (const LoopReport& l : r.loops) {
    j["loops"].push_back({{"line", l.line}, {"column", l.column}, {"counter", l.counter}, {"depth", l.depth},
                          {"unrolled", l.unrolled},
                          {"trip_count", l.trip_count ? nlohmann::json(*l.trip_count) : nlohmann::json(nullptr)}});
  }
  const ProfileLimits& limits = GetProfileLimits(profile);
  j["registers"] = {{"float_constants", r.usage.float_constants}, {"float_constants_limit", limits.float_constants},
                    {"int_bool_constants", r.usage.int_bool_constants}, {"samplers", r.usage.samplers},
                    {"samplers_limit", limits.samplers}, {"inputs", r.usage.inputs}, {"inputs_limit", limits.inputs},
                    {"outputs", r.usage.outputs}, {"outputs_limit", limits.outputs}};
  j["slots"] = {{"available", r.slots.available}, {"arithmetic", r.slots.arithmetic}, {"texture", r.slots.texture},
                {"total", r.slots.total()}, {"executed", r.slots.executed},
                {"arithmetic_limit", limits.arithmetic_slots}, {"texture_limit", limits.texture_slots},
                {"total_limit", limits.total_slots}, {"executed_limit", limits.executed_limit},
                {"estimate", DescribeEstimate(r.slots, profile)}};
  if (!r.slots.available) j["slots"]["unavailable_reason"] = r.slots.unavailable_reason;
  return j;
}

// Makes `dir` (and its parents): "" or "'DIR': the reason".
std::string CreateFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && !std::filesystem::is_directory(dir, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  return ec ? "'" + dir + "': " + ec.message() : "";
}

std::vector<std::string> ShaderFiles(const std::vector<std::string>& inputs, std::ostream& err, bool& ok) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : std::filesystem::directory_iterator(input)) {
        const std::string ext = entry.path().extension().string();
        if (ext == ".glsl" || ext == ".vert" || ext == ".frag") found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(input, ec)) {
      files.push_back(input);
    } else {
      err << "shadercompile: error: cannot open " << input << "\n";
      ok = false;
    }
  }
  return files;
}

// 1 = the shader violates its profile, 2 = I/O.
int CompileOne(const std::string& file, const ShaderCompileCommand& command, std::optional<Profile> profile,
               std::ostream& out, std::ostream& err, std::vector<std::string>& included) {
  std::string source;
  if (!ReadText(file, source)) return err << "shadercompile: error: cannot read " << file << "\n", kUsage;
  ShaderCompileOptions options;
  options.profile = profile;
  options.jobs = command.jobs;
  options.include_dirs = command.include_dirs;
  const ShaderCompileResult result = CompileShaderCombos(source, file, options);
  included.insert(included.end(), result.included_files.begin(), result.included_files.end());
  for (const ShaderDiagnostic& d : result.diagnostics) err << FormatDiagnostic(d) << "\n";
  if (!result.ok) return kViolates;
  const std::filesystem::path archive = std::filesystem::path(command.output_dir) / (result.shader_name + ".p9ca");
  const std::string header_dir = command.header_dir.empty() ? command.output_dir : command.header_dir;
  const std::filesystem::path header = std::filesystem::path(header_dir) / (result.shader_name + ".inc");
  if (const std::string problem = CreateFolder(header_dir); !problem.empty())
    return err << "shadercompile: error: cannot create the header folder " << problem << "\n", kUsage;
  std::string error;
  if (!result.archive.WriteFile(archive.string(), &error)) return err << "shadercompile: error: " << error << "\n", kUsage;
  if (error = WriteFileAtomically(header, GenerateIndexHeader(result.shader_name, result.header)); !error.empty())
    return err << "shadercompile: error: cannot write the index header: " << error << "\n", kUsage;
  out << file << ": " << ProfileName(result.profile) << ", " << result.combos_compiled << " combos compiled, "
      << result.combos_skipped << " skipped -> " << archive.string() << "\n";
  return kFits;
}

}  // namespace

int RunValidate(const ValidateCommand& command, std::ostream& out, std::ostream& err) {
  const auto profile = ParseProfile(command.profile);
  if (!profile) return err << "validate: error: unknown profile '" << command.profile << "'\n", kUsage;
  const auto stage = StageFrom(command.stage, command.file);
  if (!command.stage.empty() && command.stage != "vs" && command.stage != "ps") return err << "validate: error: --stage must be vs or ps\n", kUsage;
  if (stage && *stage != GetProfileLimits(*profile).stage) {
    return err << "validate: error: " << command.file << " is a " << (*stage == ShaderStage::kVertex ? "vertex" : "pixel")
               << " shader but " << command.profile << " is not\n",
           kUsage;
  }
  ValidateOptions options;
  options.profile = *profile;
  options.file_name = command.file;
  options.include_dirs = command.include_dirs;
  for (const std::string& define : command.defines) {
    const std::size_t eq = define.find('=');
    options.defines.emplace_back(define.substr(0, eq), eq == std::string::npos ? "1" : define.substr(eq + 1));
  }
  std::string source;
  if (!ReadText(command.file, source)) return err << "validate: error: cannot read " << command.file << "\n", kUsage;
  const ValidationResult result = ValidateShader(source, options);
  for (const ShaderDiagnostic& d : result.diagnostics) err << FormatDiagnostic(d) << "\n";
  if (command.json) {
    out << ToJson(result, *profile).dump(2) << "\n";
  } else {
    out << command.file << ": " << (result.ok() ? "fits " : "violates ") << ProfileName(*profile) << "\n  "
        << DescribeEstimate(result.slots, *profile) << "\n";
  }
  return result.ok() ? kFits : kViolates;
}

int RunShaderCompile(const ShaderCompileCommand& command, std::ostream& out, std::ostream& err) {
  std::optional<Profile> profile;
  if (!command.profile.empty() && !(profile = ParseProfile(command.profile)))
    return err << "shadercompile: error: unknown profile '" << command.profile << "'\n", kUsage;
  bool inputs_ok = true;
  const std::vector<std::string> files = ShaderFiles(command.inputs, err, inputs_ok);
  if (const std::string problem = CreateFolder(command.output_dir); !problem.empty())
    return err << "shadercompile: error: cannot create the output folder " << problem << "\n", kUsage;
  int status = inputs_ok ? kFits : kUsage;
  std::vector<std::string> included;
  for (const std::string& file : files) status = std::max(status, CompileOne(file, command, profile, out, err, included));
  if (status == kFits && !command.depfile.empty()) {
    std::sort(included.begin(), included.end());
    included.erase(std::unique(included.begin(), included.end()), included.end());
    std::string dep = command.output_dir + ":";
    for (const std::string& file : files) dep += " " + file;
    for (const std::string& file : included) dep += " " + file;
    if (const std::string error = WriteFileAtomically(command.depfile, dep + "\n"); !error.empty())
      return err << "shadercompile: error: cannot write the depfile: " << error << "\n", kUsage;
  }
  return status;
}

}  // namespace p9
