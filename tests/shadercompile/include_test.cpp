// #include in shaders (GL_GOOGLE_include_directive through glslang's includer): search order,
// diagnostics naming the included file and line, combos and the validator on including shaders,
// the build step's -I, and the depfile listing included files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shader_source.h"
#include "shadercompile/cli.h"
#include "shadercompile/combo.h"
#include "shadercompile/compiler.h"
#include "shadercompile/glsl.h"
#include "shadercompile/validator.h"

namespace p9 {
namespace {

const std::string kIncludeDir = P9_TEST_SHADER_INCLUDE_DIR;

// A fresh folder under the build tree for files a test writes.
std::filesystem::path TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "test-output" / "shadercompile" /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void Write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string Formatted(const std::vector<ShaderDiagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += FormatDiagnostic(d) + "\n";
  return text;
}

constexpr const char* kUsesTint = R"(#version 450
#include "p9test/tint.inc"
layout(location = 0) out vec4 o;
void main() { o = p9TestTint(vec4(1.0), vec4(0.5)); }
)";

TEST(GlslInclude, FindsFilesInIncludeDirsAndNextToTheIncludingFile) {
  GlslCompileOptions options;
  options.include_dirs = {kIncludeDir};
  const GlslCompileResult result = CompileGlslToSpirv(kUsesTint, ShaderStage::kPixel, options);
  ASSERT_TRUE(result.ok) << result.diagnostics;
  EXPECT_FALSE(result.spirv.empty());
  // tint.inc includes scale.inc by a path relative to itself.
  ASSERT_EQ(result.included_files.size(), 2u);
  EXPECT_NE(result.included_files[0].find("p9test/tint.inc"), std::string::npos);
  EXPECT_NE(result.included_files[1].find("p9test/scale.inc"), std::string::npos);
}

TEST(GlslInclude, MissingIncludeNamesTheHeader) {
  const GlslCompileResult result = CompileGlslToSpirv(kUsesTint, ShaderStage::kPixel);  // no include dirs
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.diagnostics.find("p9test/tint.inc"), std::string::npos) << result.diagnostics;
}

TEST(GlslInclude, SourcesWithoutIncludeParseAsBefore) {
  // No #include line: the preamble gets no extension, so an ES 1.00 source still parses.
  ValidateOptions options;
  options.profile = Profile::kPs20;
  const auto result = ValidateShader("#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n", options);
  EXPECT_TRUE(result.ok()) << Formatted(result.diagnostics);
}

TEST(GlslInclude, ErrorsInAnIncludedFileNameThatFileAndLine) {
  const auto dir = TempDir();
  Write(dir / "inc" / "bad.inc", "// line 1\n// line 2\nvec4 broken() { return undefined_name; }\n");
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.file_name = (dir / "main_ps30.glsl").string();
  options.include_dirs = {(dir / "inc").string()};
  const auto result = ValidateShader("#version 450\n#include \"bad.inc\"\nlayout(location = 0) out vec4 o;\nvoid main() { o = broken(); }\n", options);
  ASSERT_FALSE(result.ok());
  const std::string text = Formatted(result.diagnostics);
  EXPECT_NE(text.find("bad.inc:3:"), std::string::npos) << text;
  EXPECT_NE(text.find("undefined_name"), std::string::npos) << text;

  // The same through the SPIR-V compiler's log.
  GlslCompileOptions compile;
  compile.include_dirs = options.include_dirs;
  const auto compiled = CompileGlslToSpirv("#version 450\n#include \"bad.inc\"\nvoid main() {}\n", ShaderStage::kPixel, compile);
  EXPECT_FALSE(compiled.ok);
  EXPECT_NE(compiled.diagnostics.find("bad.inc:3:"), std::string::npos) << compiled.diagnostics;
}

TEST(GlslInclude, ValidatorRulesApplyInsideIncludedFilesWithTheirLocation) {
  const auto dir = TempDir();
  // Line 4: a while loop (Appendix A, P9002).
  Write(dir / "loops.inc",
        "// helpers\n"
        "float spin(float x) {\n"
        "  float y = x;\n"
        "  while (y < 4.0) { y += 1.0; }\n"
        "  return y;\n"
        "}\n");
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.file_name = (dir / "main_ps30.glsl").string();
  const auto result = ValidateShader("#version 450\n#include \"loops.inc\"\nlayout(location = 0) out vec4 o;\n"
                                     "void main() { o = vec4(spin(1.0)); }\n",
                                     options);
  const std::string text = Formatted(result.diagnostics);
  EXPECT_FALSE(result.ok()) << text;
  EXPECT_NE(text.find("loops.inc:4:"), std::string::npos) << text;
  EXPECT_NE(text.find("P9002"), std::string::npos) << text;
  // main itself is clean: every diagnostic is located in the included file.
  for (const auto& d : result.diagnostics) EXPECT_NE(d.file.find("loops.inc"), std::string::npos) << FormatDiagnostic(d);
}

TEST(GlslInclude, CombosAndValidatorWorkOnIncludingShaders) {
  const std::string source = ReadSource("included_ps20b.glsl");
  const std::string path = std::string(P9_TEST_SHADER_SOURCE_DIR) + "/included_ps20b.glsl";
  const ComboHeader header = ParseComboHeader(source, path, Profile::kPs2b, nullptr);
  ASSERT_EQ(header.statics.size(), 1u);
  ASSERT_EQ(header.dynamics.size(), 1u);
  ShaderCompileOptions options;
  options.include_dirs = {kIncludeDir};
  options.jobs = 1;
  const ShaderCompileResult result = CompileShaderCombos(source, path, options);
  ASSERT_TRUE(result.ok) << Formatted(result.diagnostics);
  EXPECT_EQ(result.combos_compiled, 4);
  ASSERT_EQ(result.included_files.size(), 2u);  // unique over the combos
  // Without the include directory every combo fails, naming the header.
  options.include_dirs.clear();
  const ShaderCompileResult missing = CompileShaderCombos(source, path, options);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(Formatted(missing.diagnostics).find("p9test/tint.inc"), std::string::npos) << Formatted(missing.diagnostics);
}

TEST(GlslInclude, ComboCacheUsesIncludeDirs) {
  const std::string path = std::string(P9_TEST_SHADER_SOURCE_DIR) + "/included_ps20b.glsl";
  ComboCache cache(ReadSource("included_ps20b.glsl"), path, Profile::kPs2b, {kIncludeDir});
  std::vector<ShaderDiagnostic> diagnostics;
  EXPECT_FALSE(cache.Get(0, 1, &diagnostics).empty()) << Formatted(diagnostics);
}

TEST(GlslInclude, ShaderCompileCommandTakesIncludeDirsAndWritesThemToTheDepfile) {
  const auto dir = TempDir();
  ShaderCompileCommand command;
  command.inputs = {std::string(P9_TEST_SHADER_SOURCE_DIR) + "/included_ps20b.glsl"};
  command.output_dir = dir.string();
  command.include_dirs = {kIncludeDir};
  command.depfile = (dir / "shaders.d").string();
  command.jobs = 1;
  std::ostringstream out, err;
  ASSERT_EQ(RunShaderCompile(command, out, err), 0) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "included_ps20b.p9ca"));
  std::ifstream dep(command.depfile);
  std::stringstream text;
  text << dep.rdbuf();
  EXPECT_NE(text.str().find("p9test/tint.inc"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("p9test/scale.inc"), std::string::npos) << text.str();
}

TEST(GlslInclude, BuildStepCompiledTheIncludingShader) {
  // p9_compile_shaders(... INCLUDE_DIRS shaders/include) ran p9-shadercompile -I at build time.
  EXPECT_TRUE(std::filesystem::exists(std::string(P9_TEST_SHADER_DIR) + "/included_ps20b.p9ca"));
  EXPECT_TRUE(std::filesystem::exists(std::string(P9_TEST_SHADER_DIR) + "/include/included_ps20b.inc"));
}

}  // namespace
}  // namespace p9
