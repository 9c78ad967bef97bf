// `parallax9 shadercompile`: compiles every combo of shaders into combo archives (Source:
// shadercompile.exe); the build uses the stand-alone p9-shadercompile with the same options.
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "command.h"
#include "error_style.h"
#include "shadercompile/cli.h"

namespace {

using p9::tools::CommandError;

bool EmptyFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

// What RunShaderCompile would report in its own words (or compile to an empty archive, for an
// empty file), checked first in the tool's style: 2 for a bad option or an output folder that
// cannot be made, 1 for a missing or empty input.
int CheckInputs(const p9::ShaderCompileCommand& command) {
  if (!command.profile.empty() && !p9::ParseProfile(command.profile)) {
    CommandError("shadercompile", "--profile " + p9::tools::QuoteValue(command.profile) + " is not a profile (vs_2_0, vs_3_0, ps_2_0, ps_2_b, ps_3_0)");
    return p9::tools::kExitUsage;
  }
  int status = p9::tools::kExitOk;
  for (const std::string& input : command.inputs) {
    if (const std::string problem = p9::tools::InputProblem(input, true); !problem.empty()) {
      std::fprintf(stderr, "%s: error: cannot read the shader (%s)\n", input.c_str(), problem.c_str());
      status = p9::tools::kExitFailed;
    } else if (!std::filesystem::is_directory(input) && EmptyFile(input)) {
      std::fprintf(stderr, "%s: error: the file is empty: no shader source\n", input.c_str());
      status = p9::tools::kExitFailed;
    }
  }
  if (status != p9::tools::kExitOk) return status;
  std::string problem = p9::tools::CreateOutputFolder("--output", command.output_dir);
  if (problem.empty()) problem = p9::tools::CreateOutputFolder("--header-dir", command.header_dir);
  if (problem.empty()) return p9::tools::kExitOk;
  CommandError("shadercompile", problem);
  return p9::tools::kExitUsage;
}

const bool registered = p9::tools::RegisterCommand({[](CLI::App& app) {
  auto command = std::make_shared<p9::ShaderCompileCommand>();
  auto* sub = app.add_subcommand("shadercompile", "compile all combos of shaders into combo archives (.p9ca)");
  sub->add_option("inputs", command->inputs, "shader files or directories")->required();
  sub->add_option("-o,--output", command->output_dir, "output directory")->required();
  sub->add_option("--header-dir", command->header_dir, "directory for the generated <shader>.inc");
  sub->add_option("--profile", command->profile, "profile override");
  sub->add_option("-j,--jobs", command->jobs, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  return [command] {
    if (const int status = CheckInputs(*command); status != p9::tools::kExitOk) return status;
    p9::tools::RenamedLines renamed(std::cerr, "shadercompile: ", "parallax9 shadercompile: ");
    std::ostream err(&renamed);
    return p9::RunShaderCompile(*command, std::cout, err);
  };
}});

}  // namespace
