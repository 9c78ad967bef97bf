// `parallax9 validate`: checks one shader against a DX9 profile (docs/validator.md).
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "command.h"
#include "error_style.h"
#include "shadercompile/cli.h"

namespace {

using p9::tools::CommandError;

// What the shader compiler's RunValidate would report in its own words (or accept, for an empty
// file), checked first in the tool's style: 2 for a bad option, 1 for a missing or empty file.
int CheckInputs(const p9::ValidateCommand& command) {
  if (!p9::ParseProfile(command.profile)) {
    CommandError("validate", "--profile " + p9::tools::QuoteValue(command.profile) + " is not a profile (vs_2_0, vs_3_0, ps_2_0, ps_2_b, ps_3_0)");
    return p9::tools::kExitUsage;
  }
  const std::string ext = std::filesystem::path(command.file).extension().string();
  const std::string stage = !command.stage.empty() ? command.stage : ext == ".vert" ? "vs" : ext == ".frag" ? "ps" : "";
  const bool vertex_profile = p9::GetProfileLimits(*p9::ParseProfile(command.profile)).stage == p9::ShaderStage::kVertex;
  if (!stage.empty() && (stage == "vs") != vertex_profile) {
    CommandError("validate", "--profile " + p9::tools::QuoteValue(command.profile) + " is for " + (vertex_profile ? "vertex" : "pixel") +
                                 " shaders but " + p9::tools::QuoteValue(command.file) + " is a " + (stage == "vs" ? "vertex" : "pixel") +
                                 " shader (" + (command.stage.empty() ? "its extension" : "--stage") + "); give --stage or another profile");
    return p9::tools::kExitUsage;
  }
  if (const std::string problem = p9::tools::InputProblem(command.file, false); !problem.empty()) {
    std::fprintf(stderr, "%s: error: cannot read the shader (%s)\n", command.file.c_str(), problem.c_str());
    return p9::tools::kExitFailed;
  }
  std::ifstream in(command.file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    std::fprintf(stderr, "%s: error: the file is empty: no shader source\n", command.file.c_str());
    return p9::tools::kExitFailed;
  }
  return p9::tools::kExitOk;
}

const bool registered = p9::tools::RegisterCommand({[](CLI::App& app) {
  auto command = std::make_shared<p9::ValidateCommand>();
  auto* sub = app.add_subcommand("validate", "check a GLSL shader against a DX9 shader model (exit 0 fits, 1 violates)");
  sub->add_option("--profile", command->profile, "vs_2_0, vs_3_0, ps_2_0, ps_2_b or ps_3_0")->required();
  sub->add_option("file", command->file, "GLSL source (.vert / .frag, or give --stage)")->required();
  sub->add_option("-D", command->defines, "preprocessor define NAME=VALUE (repeatable)");
  sub->add_option("--stage", command->stage, "vs or ps, when the extension does not say")->check(CLI::IsMember({"vs", "ps"}));
  sub->add_flag("--json", command->json, "print trip counts, registers and slot estimates as JSON");
  return [command] {
    if (const int status = CheckInputs(*command); status != p9::tools::kExitOk) return status;
    p9::tools::RenamedLines renamed(std::cerr, "validate: ", "parallax9 validate: ");
    std::ostream err(&renamed);
    return p9::RunValidate(*command, std::cout, err);
  };
}});

}  // namespace
