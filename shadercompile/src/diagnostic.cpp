#include "shadercompile/diagnostic.h"

#include <array>

namespace p9 {
namespace {

// Indexed by Rule; the order must match the enum.
constexpr std::array<RuleInfo, 28> kRules{{
    {"P9000", "", "glslang rejected the source"},
    {"P9001", "", "for loop not in GLSL ES 1.00 Appendix A inductive form"},
    {"P9002", "", "while / do-while loop (GLSL ES 1.00 Appendix A)"},
    {"P9003", "", "index is not a constant-index-expression (GLSL ES 1.00 Appendix A)"},
    {"P9010", "X3511", "loop trip count cannot be determined at compile time"},
    {"P9011", "X3511", "loop does not terminate"},
    {"P9012", "X3569", "loop runs more than 255 times and is forced to unroll"},
    {"P9013", "", "loop nesting deeper than the profile allows"},
    {"P9014", "", "dynamic flow control not available in this profile"},
    {"P9020", "X4507", "too many float constant registers"},
    {"P9021", "", "too many integer/boolean constant registers"},
    {"P9022", "X4510", "too many samplers"},
    {"P9023", "", "too many stage inputs"},
    {"P9024", "", "too many stage outputs"},
    {"P9030", "X3535", "integer bitwise operators and shifts need Direct3D 10"},
    {"P9031", "", "texelFetch (integer texel load) needs Direct3D 10"},
    {"P9032", "", "textureSize needs Direct3D 10"},
    {"P9033", "", "textureGather needs Direct3D 10.1"},
    {"P9034", "", "images (load/store) need Direct3D 11"},
    {"P9035", "", "gl_VertexID / gl_InstanceID need Direct3D 10"},
    {"P9036", "X4532", "derivatives in a vertex shader"},
    {"P9040", "X5608", "estimated arithmetic instruction slots exceed the profile"},
    {"P9041", "X5609", "estimated texture instruction slots exceed the profile"},
    {"P9042", "", "estimated instruction slots exceed the profile"},
    {"P9043", "", "estimated executed instructions exceed the profile"},
    {"P9044", "", "no SPIR-V for this source version; no slot estimate"},
    {"P9050", "", "malformed combo header line (STATIC/DYNAMIC/SKIP)"},
    {"P9051", "", "bad combo range or duplicate combo name"},
}};

}  // namespace

const RuleInfo& GetRuleInfo(Rule rule) { return kRules[static_cast<std::size_t>(rule)]; }

std::vector<Rule> AllRules() {
  std::vector<Rule> rules;
  for (std::size_t i = 0; i < kRules.size(); ++i) rules.push_back(static_cast<Rule>(i));
  return rules;
}

std::string_view SeverityName(ShaderSeverity severity) {
  switch (severity) {
    case ShaderSeverity::kError: return "error";
    case ShaderSeverity::kWarning: return "warning";
    case ShaderSeverity::kNote: return "note";
  }
  return "error";
}

std::string FormatDiagnostic(const ShaderDiagnostic& d) {
  const RuleInfo& info = GetRuleInfo(d.rule);
  std::string text = d.file + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": " +
                     std::string(SeverityName(d.severity)) + " " + std::string(info.code) + ": " + d.message;
  if (!info.fxc.empty()) text += " (fxc " + std::string(info.fxc) + ")";
  return text;
}

}  // namespace p9
