#include "shadercompile/glsl.h"

#include <glslang/SPIRV/GlslangToSpv.h>

#include "glslang_util.h"

namespace p9 {

GlslCompileResult CompileGlslToSpirv(const std::string& source, ShaderStage stage, const GlslCompileOptions& options) {
  GlslCompileResult result;
  ParsedShader parsed = ParseGlsl(source, stage, options.file_name, options.defines, false, true, options.include_dirs);
  result.included_files = parsed.included_files;
  if (!parsed.ok) {
    result.diagnostics = parsed.shader->getInfoLog();
    return result;
  }
  result.spirv = GenerateSpirv(*parsed.shader, stage, options.optimize, &result.diagnostics);
  result.ok = !result.spirv.empty();
  return result;
}

std::vector<std::uint32_t> GenerateSpirv(glslang::TShader& shader, ShaderStage stage, bool optimize, std::string* log) {
  const EShLanguage language = ToLanguage(stage);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules);
  glslang::TProgram program;
  program.addShader(&shader);
  std::vector<std::uint32_t> spirv;
  if (!program.link(messages)) {
    if (log) *log += program.getInfoLog();
    return spirv;
  }
  glslang::SpvOptions spv_options;
  spv_options.disableOptimizer = !optimize;
  spv_options.validate = true;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &logger, &spv_options);
  if (log) *log += shader.getInfoLog() + logger.getAllMessages();
  return spirv;
}

}  // namespace p9
