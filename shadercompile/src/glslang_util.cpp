#include "glslang_util.h"

#include <glslang/Public/ResourceLimits.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

namespace p9 {
namespace {

// glslang's include callback over the file system. Results own their text until glslang
// releases them; the resolved names become the file names of diagnostics and #line markers.
class FileIncluder : public glslang::TShader::Includer {
 public:
  FileIncluder(const std::vector<std::string>& dirs, std::vector<std::string>* opened) : dirs_(dirs), opened_(opened) {}

  IncludeResult* includeLocal(const char* header, const char* includer, std::size_t /*depth*/) override {
    const std::filesystem::path dir = std::filesystem::path(includer ? includer : "").parent_path();
    return Open(dir.empty() ? std::filesystem::path(header) : dir / header);
  }
  IncludeResult* includeSystem(const char* header, const char* /*includer*/, std::size_t /*depth*/) override {
    for (const std::string& dir : dirs_) {
      if (IncludeResult* result = Open(std::filesystem::path(dir) / header)) return result;
    }
    return nullptr;  // glslang reports "Could not process include directive for header name: ..."
  }
  void releaseInclude(IncludeResult* result) override {
    if (result == nullptr) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

 private:
  IncludeResult* Open(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return nullptr;
    std::ifstream in(path, std::ios::binary);
    if (!in) return nullptr;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    auto* text = new std::string(buffer.str());
    const std::string name = path.lexically_normal().generic_string();
    if (opened_) opened_->push_back(name);
    return new IncludeResult(name, text->data(), text->size(), text);
  }

  const std::vector<std::string>& dirs_;
  std::vector<std::string>* opened_;
};

bool HasIncludeLine(const std::string& source) {
  std::istringstream in(source);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#') continue;
    const std::size_t word = line.find_first_not_of(" \t", hash + 1);
    if (word != std::string::npos && line.compare(word, 7, "include") == 0) return true;
  }
  return false;
}

}  // namespace

// glslang's process-wide tables; initialised once, released at exit.
void EnsureGlslangInitialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

EShLanguage ToLanguage(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::kVertex: return EShLangVertex;
    case ShaderStage::kPixel: return EShLangFragment;
  }
  return EShLangFragment;
}

std::string DefinesPreamble(const std::vector<std::pair<std::string, std::string>>& defines) {
  std::string preamble;
  for (const auto& [name, value] : defines) preamble += "#define " + name + " " + value + "\n";
  return preamble;
}

ParsedShader ParseGlsl(const std::string& source, ShaderStage stage, const std::string& file_name,
                       const std::vector<std::pair<std::string, std::string>>& defines, bool appendix_a, bool for_spirv,
                       const std::vector<std::string>& include_dirs) {
  EnsureGlslangInitialised();
  const EShLanguage language = ToLanguage(stage);
  ParsedShader parsed;
  parsed.shader = std::make_unique<glslang::TShader>(language);
  parsed.preamble = DefinesPreamble(defines);
  // P9_SPEC_CONSTANT(id) declares a SPIR-V specialisation constant; the DX9 checks see a plain
  // constant with its default value, so a shader is validated at the largest value it may be
  // specialised to (callers only ever specialise downwards).
  parsed.preamble += for_spirv ? "#define P9_SPEC_CONSTANT(id) layout(constant_id = id)\n" : "#define P9_SPEC_CONSTANT(id)\n";
  // glslang accepts #include only with GL_GOOGLE_include_directive; enabling it only for sources
  // that include keeps every other source's parse exactly as before.
  if (HasIncludeLine(source)) parsed.preamble = "#extension GL_GOOGLE_include_directive : enable\n" + parsed.preamble;
  const char* text = source.c_str();
  const char* name = file_name.c_str();
  parsed.shader->setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  parsed.shader->setPreamble(parsed.preamble.c_str());
  if (for_spirv) {
    parsed.shader->setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientOpenGL, 450);
    parsed.shader->setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    parsed.shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    // Loose uniforms (ES-style sources) get locations instead of failing the SPIR-V parse.
    parsed.shader->setAutoMapLocations(true);
  }
  TBuiltInResource resources = *GetDefaultResources();
  if (appendix_a) {
    // Note: glslang's do-while check reads `whileLoops`, not `doWhileLoops`.
    resources.limits = {false, false, false, false, false, false, false, false, false};
  }
  // Cascading errors: without it glslang stops at the first Appendix A error; we report them all.
  const auto messages = static_cast<EShMessages>(for_spirv ? EShMsgSpvRules : EShMsgCascadingErrors);
  FileIncluder includer(include_dirs, &parsed.included_files);
  parsed.ok = parsed.shader->parse(&resources, 100, false, messages, includer);
  return parsed;
}

}  // namespace p9
