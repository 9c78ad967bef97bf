// The DX9 shader-model validator: glslang's AST and reflection checked against a profile, every
// violation reported in one run (docs/validator.md lists the rules).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadercompile/diagnostic.h"
#include "shadercompile/profile.h"

namespace p9 {

struct ValidateOptions {
  Profile profile = Profile::kPs30;
  std::string file_name = "<source>";
  std::vector<std::pair<std::string, std::string>> defines;  // -D NAME=VALUE, in order
  bool estimate_slots = true;  // compile to SPIR-V and estimate instruction slots
  // `#include` search directories (GlslCompileOptions::include_dirs). Diagnostics inside an
  // included file name that file and its line.
  std::vector<std::string> include_dirs;
};

// One loop as fxc would see it.
struct LoopReport {
  int line = 0;
  int column = 0;
  std::string counter;              // empty when none was found
  std::optional<std::int64_t> trip_count;  // empty: unknown or never ends
  bool unrolled = false;            // fxc unrolls it (profile rule, > 255 runs, constant indexing)
  int depth = 0;                    // 1 = outermost
};

// Registers the shader uses, from reflection (docs/validator.md, "Budgets").
struct ResourceUsage {
  int float_constants = 0;  // c#: highest register of uniform blocks (offset / 16) + loose uniforms
  int int_bool_constants = 0;
  int samplers = 0;
  int inputs = 0;   // vertex attributes or pixel-shader interpolators (vec4 slots)
  int outputs = 0;  // varyings (vs, without the position) or colour outputs (ps)
};

// Instruction-slot estimate from the optimised SPIR-V (docs/validator.md, "Cost table").
struct SlotEstimate {
  bool available = false;
  std::string unavailable_reason;
  int arithmetic = 0;
  int texture = 0;
  std::int64_t executed = 0;  // with loops that stay loops counted per iteration
  int total() const { return arithmetic + texture; }
};

struct ValidationResult {
  std::vector<ShaderDiagnostic> diagnostics;
  std::vector<LoopReport> loops;
  ResourceUsage usage;
  SlotEstimate slots;
  std::vector<std::uint32_t> spirv;  // the module that runs (GL_ARB_gl_spirv), when produced
  std::vector<std::string> included_files;  // files #include opened (first parse), as diagnostics name them
  bool ok() const;                   // no errors (warnings and notes allowed)
};

// Validates one GLSL source of the profile's stage. Thread-safe.
[[nodiscard]] ValidationResult ValidateShader(const std::string& source, const ValidateOptions& options);

// A human summary of the estimate against the profile, e.g. "arithmetic 40/64 (margin 24) ...".
std::string DescribeEstimate(const SlotEstimate& estimate, Profile profile);

}  // namespace p9
