// Shared glslang set-up for the validator and the SPIR-V compiler.
#pragma once

#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shaderapi/types.h"

namespace p9 {

void EnsureGlslangInitialised();
EShLanguage ToLanguage(ShaderStage stage);
std::string DefinesPreamble(const std::vector<std::pair<std::string, std::string>>& defines);

struct ParsedShader {
  std::unique_ptr<glslang::TShader> shader;
  std::string preamble;  // must outlive `shader`
  std::vector<std::string> included_files;  // every file #include opened, in order, as named in diagnostics
  bool ok = false;
};

// Parses `source`. `appendix_a` switches on every TBuiltInResource::limits restriction (GLSL ES
// 1.00 Appendix A); `for_spirv` selects OpenGL SPIR-V semantics (GL_ARB_gl_spirv).
// `#include "NAME"` (GL_GOOGLE_include_directive, enabled by the preamble when the source has an
// #include line) looks for NAME next to the including file, then in `include_dirs` in order;
// `#include <NAME>` only in `include_dirs`. Diagnostics inside an included file name that file
// (the directory joined with NAME) and its own line numbers.
[[nodiscard]] ParsedShader ParseGlsl(const std::string& source, ShaderStage stage, const std::string& file_name,
                                     const std::vector<std::pair<std::string, std::string>>& defines, bool appendix_a, bool for_spirv,
                                     const std::vector<std::string>& include_dirs = {});

}  // namespace p9
