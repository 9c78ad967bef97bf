// The two shader-compiler commands, shared by `parallax9 validate|shadercompile` and the
// stand-alone build-time compiler `p9-shadercompile`. Exit codes: 0 fits, 1 violates, 2 usage/I/O.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadercompile/profile.h"

namespace p9 {

struct ValidateCommand {
  std::string profile;  // required
  std::string file;
  std::vector<std::string> defines;  // NAME=VALUE (or NAME, meaning 1)
  std::string stage;                 // "vs" / "ps" / "" (from the extension or the profile)
  bool json = false;
  std::vector<std::string> include_dirs;  // -I DIR: `#include` search directories, in order
};

struct ShaderCompileCommand {
  std::vector<std::string> inputs;  // files or directories (*.glsl, *.vert, *.frag)
  std::string output_dir;
  std::string header_dir;  // where <shader>.inc goes; default output_dir
  std::string profile;     // optional override
  int jobs = 0;
  std::string depfile;     // optional Makefile-style depfile for the build step (lists included files too)
  std::vector<std::string> include_dirs;  // -I DIR: `#include` search directories, in order
};

[[nodiscard]] int RunValidate(const ValidateCommand& command, std::ostream& out, std::ostream& err);
[[nodiscard]] int RunShaderCompile(const ShaderCompileCommand& command, std::ostream& out, std::ostream& err);

}  // namespace p9
