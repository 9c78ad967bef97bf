// Compiling shaders that include common/parallax_correct.inc in-process: the include directories
// of the shader tree and of texturepack (the same ones a build-time shader passes as -I).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shaderapi/ishaderapi.h"
#include "shadercompile/glsl.h"

namespace p9::test {

inline std::vector<std::string> ParallaxIncludeDirs() { return {P9_STDSHADERS_GLSL_DIR, P9_TEXTUREPACK_GLSL_DIR}; }

inline ShaderHandle CreateParallaxShader(IShaderAPI& api, const std::string& name, ShaderStage stage, const std::string& glsl,
                                         std::vector<std::pair<std::string, std::string>> defines = {}) {
  GlslCompileOptions options;
  options.file_name = name + (stage == ShaderStage::kVertex ? ".vert" : ".frag");
  options.include_dirs = ParallaxIncludeDirs();
  options.defines = std::move(defines);
  GlslCompileResult result = CompileGlslToSpirv(glsl, stage, options);
  if (!result.ok) throw std::runtime_error(options.file_name + " does not compile:\n" + result.diagnostics);
  ShaderDesc desc;
  desc.name = name;
  desc.stage = stage;
  desc.dynamic_combos.push_back(std::move(result.spirv));
  return api.CreateShader(desc);
}

}  // namespace p9::test
