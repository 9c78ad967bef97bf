#include "shadercompile/validator.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <regex>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "ast_checker.h"
#include "budget.h"
#include "glslang_util.h"
#include "shadercompile/glsl.h"
#include "slots.h"

namespace p9 {
namespace {

struct GlslangMessage {
  std::string file;  // empty when glslang named none
  int line = 0;
  std::string token;
  std::string text;
};

std::vector<GlslangMessage> ParseInfoLog(const std::string& log) {
  static const std::regex kLine(R"(^ERROR: (.*):(\d+): '([^']*)' : (.*?)\s*$)");
  std::vector<GlslangMessage> messages;
  std::istringstream in(log);
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (line.find("compilation terminated") != std::string::npos) continue;
    if (std::regex_match(line, match, kLine)) messages.push_back({match[1], std::stoi(match[2]), match[3], match[4]});
    else if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") == std::string::npos)
      messages.push_back({"", 0, "", line.substr(7)});
  }
  return messages;
}

Rule Classify(const GlslangMessage& m, ShaderStage stage) {
  if (m.token == "limitation" || m.token == "limitations") {
    if (m.text.find("while") != std::string::npos) return Rule::kWhileLoop;
    if (m.text.find("index-expression") != std::string::npos) return Rule::kNonConstantIndex;
    return Rule::kNonInductiveLoop;
  }
  const bool derivative = m.token.rfind("dFd", 0) == 0 || m.token.rfind("fwidth", 0) == 0;
  if (derivative && stage == ShaderStage::kVertex) return Rule::kVertexDerivatives;
  return Rule::kGlslang;
}

// The text of an included file (for columns), read once per validation.
const std::string& IncludedText(const std::string& file, std::map<std::string, std::string>& cache) {
  auto [it, inserted] = cache.try_emplace(file);
  if (inserted) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    it->second = buffer.str();
  }
  return it->second;
}

std::string LineOf(const std::string& source, int line) {
  std::istringstream in(source);
  std::string text;
  for (int i = 1; i <= line && std::getline(in, text); ++i) {
  }
  return text;
}

// glslang's messages carry no column: take the loop's own on loop rules, else the first '[' for
// indexing, else the line's first non-blank character.
int ColumnFor(Rule rule, const std::string& file, int line, const std::string& source, const std::string& main_file,
              const AstFacts& facts) {
  if (rule == Rule::kNonInductiveLoop || rule == Rule::kWhileLoop) {
    for (const AstLoop& loop : facts.loops) {
      const glslang::TSourceLoc& loc = loop.node->getLoc();
      if (loc.line == line && LocFile(loc, main_file) == file) return std::max(1, loc.column);
    }
  }
  const std::string text = LineOf(source, line);
  std::size_t pos = rule == Rule::kNonConstantIndex ? text.find('[') : std::string::npos;
  if (pos == std::string::npos) pos = text.find_first_not_of(" \t");
  return pos == std::string::npos ? 1 : static_cast<int>(pos) + 1;
}

void CheckEstimate(const SlotEstimate& e, const ProfileLimits& limits, const ShaderDiagnostic& at, std::vector<ShaderDiagnostic>& out) {
  auto report = [&](Rule rule, std::int64_t value, int limit, const char* what) {
    if (limit <= 0 || value <= limit) return;
    ShaderDiagnostic d = at;
    d.rule = rule;
    d.message = "estimated " + std::to_string(value) + " " + what + ", " + std::string(limits.name) + " allows " +
                std::to_string(limit);
    out.push_back(d);
  };
  report(Rule::kArithmeticSlots, e.arithmetic, limits.arithmetic_slots, "arithmetic instruction slots");
  report(Rule::kTextureSlots, e.texture, limits.texture_slots, "texture instruction slots");
  report(Rule::kTotalSlots, e.total(), limits.total_slots, "instruction slots");
  report(Rule::kExecutedSlots, e.executed, limits.executed_limit, "executed instructions");
}

// Second parse in the OpenGL SPIR-V environment: what runs, and what the estimate counts.
void CompileAndEstimate(const std::string& source, const ValidateOptions& options, const ProfileLimits& limits,
                        const ShaderDiagnostic& main_loc, ValidationResult& result) {
  ParsedShader parsed = ParseGlsl(source, limits.stage, options.file_name, options.defines, false, true, options.include_dirs);
  std::string log;
  if (parsed.ok) {
    const AstFacts facts = CheckAst(parsed.shader->getIntermediate()->getTreeRoot(), limits, options.file_name, nullptr);
    MarkUnrolledLoops(facts);
    result.spirv = GenerateSpirv(*parsed.shader, limits.stage, false, &log);
    std::vector<LoopTrip> trips;
    for (std::size_t index : facts.call_order) {
      const AstLoop& loop = facts.loops[index];
      trips.push_back({loop.trip.status == TripStatus::kKnown ? loop.trip.count : 1, loop.unrolled});
    }
    if (!result.spirv.empty()) result.slots = EstimateSlots(result.spirv, trips, limits);
  } else {
    log = parsed.shader->getInfoLog();
  }
  if (result.slots.available) return CheckEstimate(result.slots, limits, main_loc, result.diagnostics);
  const auto messages = ParseInfoLog(log);
  result.slots.unavailable_reason = messages.empty() ? "glslang produced no SPIR-V" : messages.front().text;
  ShaderDiagnostic note = main_loc;
  note.severity = ShaderSeverity::kNote;
  note.rule = Rule::kNoSpirvEstimate;
  note.message = "no instruction-slot estimate: glslang cannot produce SPIR-V for this source (" +
                 result.slots.unavailable_reason + ")";
  result.diagnostics.push_back(note);
}

}  // namespace

bool ValidationResult::ok() const {
  return std::none_of(diagnostics.begin(), diagnostics.end(),
                      [](const ShaderDiagnostic& d) { return d.severity == ShaderSeverity::kError; });
}

ValidationResult ValidateShader(const std::string& source, const ValidateOptions& options) {
  const ProfileLimits& limits = GetProfileLimits(options.profile);
  ValidationResult result;
  ParsedShader parsed = ParseGlsl(source, limits.stage, options.file_name, options.defines, true, false, options.include_dirs);
  result.included_files = parsed.included_files;
  TIntermNode* root = parsed.shader->getIntermediate() ? parsed.shader->getIntermediate()->getTreeRoot() : nullptr;
  const auto messages = ParseInfoLog(parsed.shader->getInfoLog());
  const bool blocking = std::any_of(messages.begin(), messages.end(), [&](const GlslangMessage& m) {
    const Rule rule = Classify(m, limits.stage);
    return rule == Rule::kGlslang || rule == Rule::kVertexDerivatives;
  });
  AstFacts facts;
  if (!blocking && root != nullptr) {
    facts = CheckAst(root, limits, options.file_name, &result.diagnostics);
    result.usage = CheckBudgets(root, limits, source, options.file_name, &result.diagnostics);
    for (const AstLoop& loop : facts.loops) {
      LoopReport report{loop.node->getLoc().line, std::max(1, loop.node->getLoc().column), loop.trip.counter, {},
                        loop.unrolled, loop.depth};
      if (loop.trip.status == TripStatus::kKnown) report.trip_count = loop.trip.count;
      result.loops.push_back(report);
    }
  }
  std::map<std::string, std::string> included_text;
  std::set<std::pair<std::string, int>> classified_lines;
  for (const GlslangMessage& m : messages) {
    const Rule rule = Classify(m, limits.stage);
    const int line = std::max(1, m.line);
    // A generic error after a classified one on the same line is glslang's cascade from it.
    if (rule != Rule::kGlslang) classified_lines.insert({m.file, line});
    else if (classified_lines.count({m.file, line})) continue;
    std::string text = m.token.empty() || m.token.rfind("limitation", 0) == 0 ? m.text : "'" + m.token + "': " + m.text;
    // Messages inside an #include'd file name it (glslang uses the includer's resolved name).
    const std::string file = m.file.empty() ? options.file_name : m.file;
    const std::string& file_text = file == options.file_name ? source : IncludedText(file, included_text);
    result.diagnostics.push_back(
        {file, line, ColumnFor(rule, file, line, file_text, options.file_name, facts), ShaderSeverity::kError, rule, text});
  }
  if (!blocking && options.estimate_slots) {
    const ShaderDiagnostic main_loc{options.file_name, facts.main_line, std::max(1, facts.main_column), ShaderSeverity::kError,
                              Rule::kGlslang, ""};
    CompileAndEstimate(source, options, limits, main_loc, result);
  }
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(), [](const ShaderDiagnostic& a, const ShaderDiagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return result;
}

std::string DescribeEstimate(const SlotEstimate& e, Profile profile) {
  const ProfileLimits& limits = GetProfileLimits(profile);
  if (!e.available) return "instruction slots: no estimate (" + e.unavailable_reason + ")";
  auto part = [](const char* what, std::int64_t value, int limit) {
    return std::string(what) + " ~" + std::to_string(value) + " of " + std::to_string(limit) + " (margin " +
           std::to_string(limit - value) + ")";
  };
  std::string text = "instruction slots (estimate): ";
  if (limits.total_slots > 0) {
    text += part("total", e.total(), limits.total_slots) + " = " + std::to_string(e.arithmetic) + " arithmetic + " +
            std::to_string(e.texture) + " texture";
  } else {
    text += part("arithmetic", e.arithmetic, limits.arithmetic_slots) + ", " + part("texture", e.texture, limits.texture_slots);
  }
  if (limits.executed_limit > 0) text += "; " + part("executed", e.executed, limits.executed_limit);
  return text;
}

}  // namespace p9
