// `validate` / `shadercompile` command behaviour and exit codes (0 fits, 1 violates, 2 usage/I/O).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_dir.h"
#include "shadercompile/cli.h"

namespace p9 {
namespace {

std::string Shader(const std::string& name) { return std::string(P9_TEST_SHADER_SOURCE_DIR) + "/" + name; }

// Inputs go to this suite's own scratch folder (test::ScratchDir), never a fixed /tmp name another
// run could be using.
std::string WriteTemp(const std::string& name, const std::string& text) {
  static const std::filesystem::path dir = test::ScratchDir("shadercompile_tests", "cli_inputs");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ValidateCommand, ExitCodes) {
  std::ostringstream out, err;
  const std::string good = WriteTemp("p9_cli_good.frag", "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  const std::string bad = WriteTemp("p9_cli_bad.frag",
                                    "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() {\n"
                                    "  for (float a = 0.0; a != 20.0; a -= 2.0) c += vec4(a);\n}\n");
  EXPECT_EQ(RunValidate({"ps_3_0", good, {}, "", false, {}}, out, err), 0);
  EXPECT_EQ(RunValidate({"ps_3_0", bad, {}, "", false, {}}, out, err), 1);
  EXPECT_NE(err.str().find(":4:3: error P9011:"), std::string::npos) << err.str();
  EXPECT_EQ(RunValidate({"ps_9_9", good, {}, "", false, {}}, out, err), 2);          // unknown profile
  EXPECT_EQ(RunValidate({"ps_3_0", "/nonexistent.frag", {}, "", false, {}}, out, err), 2);
  EXPECT_EQ(RunValidate({"vs_3_0", good, {}, "", false, {}}, out, err), 2);          // .frag vs a vs profile
  EXPECT_EQ(RunValidate({"ps_3_0", good, {}, "gs", false, {}}, out, err), 2);        // bad --stage
}

TEST(ValidateCommand, JsonHasLoopsRegistersAndSlots) {
  std::ostringstream out, err;
  const std::string file = WriteTemp("p9_cli_json.glsl",
                                     "#version 450\nlayout(location = 0) out vec4 c;\n"
                                     "layout(std140, binding = 1) uniform P { vec4 k[8]; };\n"
                                     "void main() { c = vec4(0.0); for (int i = 0; i < N; i++) c += k[i]; }\n");
  ASSERT_EQ(RunValidate({"ps_2_0", file, {"N=5"}, "ps", true, {}}, out, err), 0) << err.str();
  const auto j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["loops"][0]["trip_count"], 5);
  EXPECT_EQ(j["loops"][0]["unrolled"], true);
  EXPECT_EQ(j["registers"]["float_constants"], 8);
  EXPECT_EQ(j["slots"]["available"], true);
  EXPECT_GT(j["slots"]["arithmetic"].get<int>(), 0);
}

TEST(ShaderCompileCommand, WritesArchiveAndHeaderOrFails) {
  const auto dir = test::ScratchDir("shadercompile_tests", "cli_shadercompile");
  std::ostringstream out, err;
  ShaderCompileCommand command;
  command.inputs = {Shader("tinted_ps30.glsl")};
  command.output_dir = dir.string();
  EXPECT_EQ(RunShaderCompile(command, out, err), 0) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "tinted_ps30.p9ca"));
  EXPECT_TRUE(std::filesystem::exists(dir / "tinted_ps30.inc"));
  command.inputs = {Shader("broken")};  // a directory
  EXPECT_EQ(RunShaderCompile(command, out, err), 1);
  EXPECT_NE(err.str().find("error P9010"), std::string::npos) << err.str();
  command.inputs = {"/nonexistent"};
  EXPECT_EQ(RunShaderCompile(command, out, err), 2);
  std::filesystem::remove_all(dir);
}

// Outputs that cannot be written are errors naming the path and the reason, exit 2: a header folder
// that cannot be made (below a regular file), an index header that cannot replace what is there (a
// folder of its name), a depfile below a regular file.
TEST(ShaderCompileCommand, OutputsThatCannotBeWrittenAreErrorsNamingThem) {
  const auto dir = test::ScratchDir("shadercompile_tests", "cli_shadercompile_outputs");
  std::ofstream(dir / "afile") << "a file where a folder is needed\n";
  const auto run = [&](const ShaderCompileCommand& command, std::string& messages) {
    std::ostringstream out, err;
    const int status = RunShaderCompile(command, out, err);
    messages = err.str();
    return status;
  };
  ShaderCompileCommand command;
  command.inputs = {Shader("tinted_ps30.glsl")};
  command.output_dir = (dir / "out").string();
  std::string err;

  command.header_dir = (dir / "afile" / "inc").string();
  EXPECT_EQ(run(command, err), 2);
  EXPECT_NE(err.find("shadercompile: error: cannot create the header folder '" + command.header_dir + "': Not a directory"), std::string::npos) << err;

  command.header_dir = (dir / "inc").string();
  std::filesystem::create_directories(dir / "inc" / "tinted_ps30.inc" / "x");  // a non-empty folder where the header goes
  EXPECT_EQ(run(command, err), 2);
  EXPECT_NE(err.find("shadercompile: error: cannot write the index header: " + (dir / "inc" / "tinted_ps30.inc").string() + ": "),
            std::string::npos) << err;
  std::filesystem::remove_all(dir / "inc");

  command.depfile = (dir / "afile" / "shaders.d").string();
  EXPECT_EQ(run(command, err), 2);
  EXPECT_NE(err.find("shadercompile: error: cannot write the depfile: " + command.depfile + ": "), std::string::npos) << err;
  EXPECT_NE(err.find("Not a directory"), std::string::npos) << err;

  command.depfile = (dir / "shaders.d").string();
  EXPECT_EQ(run(command, err), 0) << err;
  std::ifstream dep(command.depfile);
  std::string line;
  std::getline(dep, line);
  EXPECT_EQ(line.rfind(command.output_dir + ": " + Shader("tinted_ps30.glsl"), 0), 0u) << line;
  EXPECT_TRUE(std::filesystem::exists(dir / "inc" / "tinted_ps30.inc"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace p9
