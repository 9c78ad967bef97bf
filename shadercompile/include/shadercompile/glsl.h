// GLSL -> SPIR-V through glslang: the one front end every parallax9 shader goes through.
//
// The module returned here is the module shaderapi runs (GL_ARB_gl_spirv), so what the validator
// checks is what executes.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "shaderapi/types.h"

namespace p9 {

struct GlslCompileOptions {
  std::string file_name = "<source>";                         // used in diagnostics
  std::vector<std::pair<std::string, std::string>> defines;  // -D NAME=VALUE, in order
  bool optimize = false;                                      // run glslang's SPIR-V optimizer
  // Directories searched for `#include "NAME"` (after the including file's own directory) and
  // `#include <NAME>`, in order (GL_GOOGLE_include_directive; enabled for sources that include).
  std::vector<std::string> include_dirs;
};

struct GlslCompileResult {
  bool ok = false;
  std::vector<std::uint32_t> spirv;
  std::string diagnostics;  // glslang's info logs, empty on clean success
  std::vector<std::string> included_files;  // files #include opened, as diagnostics name them
};

// Compiles one GLSL 4.50 shader of `stage` for OpenGL SPIR-V (GL_ARB_gl_spirv semantics). Thread-safe.
[[nodiscard]] GlslCompileResult CompileGlslToSpirv(const std::string& source, ShaderStage stage, const GlslCompileOptions& options = {});

}  // namespace p9

namespace glslang {
class TShader;
}

namespace p9 {

// Links an already parsed shader (OpenGL SPIR-V environment) and emits its module; empty on
// failure, with glslang's messages appended to `log`.
[[nodiscard]] std::vector<std::uint32_t> GenerateSpirv(glslang::TShader& shader, ShaderStage stage, bool optimize, std::string* log);

}  // namespace p9
