// Walks glslang's AST for the rules Appendix A lacks: trip counts, fxc's unroll decisions, loop
// nesting, flow control and DX10-only features (docs/validator.md).
#pragma once

#include <glslang/Include/intermediate.h>

#include <string>
#include <vector>

#include "shadercompile/diagnostic.h"
#include "shadercompile/profile.h"
#include "tripcount.h"

namespace p9 {

struct AstLoop {
  glslang::TIntermLoop* node = nullptr;
  TripCount trip;
  bool unrolled = false;
  bool indexes_constants = false;  // indexes uniforms/samplers by its counter
  int depth = 0;
};

struct AstFacts {
  std::vector<AstLoop> loops;           // in source (pre-)order
  std::vector<std::size_t> call_order;  // loop indices as inlining lays them out from main
  int main_line = 1;
  int main_column = 1;
};

// The file a node comes from: an #include'd file's resolved name, else `main_file`.
inline std::string LocFile(const glslang::TSourceLoc& loc, const std::string& main_file) {
  return loc.name != nullptr && !loc.name->empty() ? std::string(loc.name->c_str()) : main_file;
}

// Checks `root`; appends diagnostics unless `diagnostics` is null (used to re-derive the unroll
// decisions on a second parse of the same source).
AstFacts CheckAst(TIntermNode* root, const ProfileLimits& limits, const std::string& file,
                  std::vector<ShaderDiagnostic>* diagnostics);

// Marks the loops fxc would unroll so that SPIR-V's loop control asks SPIRV-Tools to unroll them.
void MarkUnrolledLoops(const AstFacts& facts);

}  // namespace p9
