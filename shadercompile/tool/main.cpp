// p9-shadercompile: the build-time shader compiler (cmake/P9Shaders.cmake runs it per shader), a
// small executable that does not depend on the parallax9 tool or shaderapi's device.
#include <CLI/CLI.hpp>

#include <iostream>

#include "shadercompile/cli.h"

int main(int argc, char** argv) {
  p9::ShaderCompileCommand command;
  CLI::App app{"p9-shadercompile — compile every combo of a shader into a combo archive"};
  app.add_option("inputs", command.inputs, "shader files or directories")->required();
  app.add_option("-o,--output", command.output_dir, "archive directory")->required();
  app.add_option("--header-dir", command.header_dir, "directory for the generated <shader>.inc");
  app.add_option("--profile", command.profile, "profile override (vs_2_0 vs_3_0 ps_2_0 ps_2_b ps_3_0)");
  app.add_option("-j,--jobs", command.jobs, "worker threads (default: all cores)");
  app.add_option("-I,--include-dir", command.include_dirs, "directory searched by #include (repeatable, in order)")
      ->allow_extra_args(false);  // -I DIR FILE: FILE stays an input
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return p9::RunShaderCompile(command, std::cout, std::cerr);
}
