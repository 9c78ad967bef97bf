// Compiler-style diagnostics of the shader validator: `FILE:LINE:COL: error P9NNN: message (fxc X####)`.
// Every rule has its own code; docs/validator.md lists them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace p9 {

enum class Rule : std::uint8_t {
  kGlslang,             // P9000 glslang rejected the source (syntax, types)
  kNonInductiveLoop,    // P9001 Appendix A: for loop not in inductive form
  kWhileLoop,           // P9002 Appendix A: while / do-while
  kNonConstantIndex,    // P9003 Appendix A: indexing by a non-constant-index-expression
  kTripCountUnknown,    // P9010
  kLoopNeverEnds,       // P9011
  kLoopForcedUnroll,    // P9012 (warning)
  kLoopNesting,         // P9013
  kDynamicFlowControl,  // P9014
  kFloatConstants,      // P9020
  kIntBoolConstants,    // P9021
  kSamplers,            // P9022
  kInputs,              // P9023
  kOutputs,             // P9024
  kBitwise,             // P9030
  kTexelFetch,          // P9031
  kTextureSize,         // P9032
  kTextureGather,       // P9033
  kImages,              // P9034
  kVertexInstanceId,    // P9035
  kVertexDerivatives,   // P9036
  kArithmeticSlots,     // P9040
  kTextureSlots,        // P9041
  kTotalSlots,          // P9042
  kExecutedSlots,       // P9043
  kNoSpirvEstimate,     // P9044 (note)
  kComboSyntax,         // P9050 malformed STATIC/DYNAMIC/SKIP line
  kComboRange,          // P9051 bad "min..max" range or duplicate name
};

enum class ShaderSeverity : std::uint8_t { kError, kWarning, kNote };

struct RuleInfo {
  std::string_view code;  // "P9010"
  std::string_view fxc;   // "X3511", or empty where fxc has no counterpart
  std::string_view title; // one line, for docs and --json
};

const RuleInfo& GetRuleInfo(Rule rule);
// Every rule, in code order (docs/validator.md's rule table lists each; a test checks that it does).
std::vector<Rule> AllRules();

// Not `Diagnostic`: tier1 owns p9::Diagnostic, and two classes of one name in one namespace break
// the one-definition rule in any binary that links both (the tool does).
struct ShaderDiagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  ShaderSeverity severity = ShaderSeverity::kError;
  Rule rule = Rule::kGlslang;
  std::string message;
};

// `FILE:LINE:COL: error P9NNN: message (fxc X####)`.
std::string FormatDiagnostic(const ShaderDiagnostic& diagnostic);
std::string_view SeverityName(ShaderSeverity severity);

}  // namespace p9
