// Every `parallax9` command on bad input (issue 8): the exit code (1 bad input or a failed check,
// 2 usage or an output that cannot be written), a message on stderr in the one error style —
// "FILE[:LINE:COL]: error: message" when the problem is in a file (map data naming entity, solid
// and side ids), else "parallax9 <command>: error: message" — and the offending value quoted.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

enum class Style { kCommand, kFile };

struct Case {
  const char* name;
  std::vector<std::string> args;  // {dir} = the case's scratch folder, {data} {scenes} {shaders} = test data
  int exit_code;
  Style style;
  std::string where;              // kFile: the file the first line names; kCommand: "parallax9 <command>"
  std::string quoted;             // a value that must appear in the message, in single quotes ("" = none)
  std::string also = "";          // another text the message must contain
  bool progress_on_stderr = false;  // the command also logs progress to stderr: only the error lines are checked
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ShellQuote(const std::string& arg) { return "'" + Replace(arg, "'", "'\\''") + "'"; }

// Bad inputs, written fresh for each case.
void WriteFixtures(const std::filesystem::path& dir) {
  std::string garbage;
  for (int i = 0; i < 3000; ++i) garbage += static_cast<char>((i * 37 + 11) % 256);
  const std::string room = ReadFile(std::filesystem::path(P9_CLI_ENGINE_DATA) / "obb_room.vmf");
  const std::string first_plane = "(-128 64 96) (128 64 96)";
  ASSERT_NE(room.find(first_plane), std::string::npos);
  const auto with_first_plane = [&](const std::string& plane) { return room.substr(0, room.find(first_plane)) + plane + room.substr(room.find(first_plane) + first_plane.size()); };
  WriteFile(dir / "empty.vmf", "");
  WriteFile(dir / "garbage.vmf", garbage);
  WriteFile(dir / "empty.bsp", "");
  WriteFile(dir / "garbage.bsp", garbage);
  WriteFile(dir / "empty.mdl", "");
  WriteFile(dir / "garbage.mdl", garbage);
  WriteFile(dir / "short.bsp", std::string("VBSP\x14\0\0\0", 8));  // version 20, the lump directory cut off
  WriteFile(dir / "truncated.vmf", room.substr(0, room.find(first_plane) + 10));
  WriteFile(dir / "nan.vmf", with_first_plane("(-128 nan 96) (128 64 96)"));
  WriteFile(dir / "inf.vmf", with_first_plane("(-128 64 inf) (128 64 96)"));
  WriteFile(dir / "huge.vmf", with_first_plane("(-128 64 1e308) (128 64 96)"));
  WriteFile(dir / "empty.vert", "\n");
  WriteFile(dir / "garbage.frag", garbage);
  WriteFile(dir / "tiny.vert", "void main() { gl_Position = vec4(0.0); }\n");
  WriteFile(dir / "game/materials/t/garbage.vmt", garbage);
  WriteFile(dir / "game/materials/t/empty.vmt", "");
  WriteFile(dir / "afile", "a file where an output folder is asked for\n");
}

const std::vector<Case>& Cases() {
  const Style C = Style::kCommand, F = Style::kFile;
  static const std::vector<Case> cases = {
      // The command line itself.
      {"no_command", {}, 2, C, "parallax9", "", "no command given"},
      {"unknown_command", {"frobnicate"}, 2, C, "parallax9", "frobnicate"},
      {"unknown_global_option", {"--frob"}, 2, C, "parallax9", "--frob"},
      // inspect
      {"inspect_no_map", {"inspect"}, 2, C, "parallax9 inspect", "", "missing required argument map"},
      {"inspect_unknown_option", {"inspect", "{dir}/empty.vmf", "--frob"}, 2, C, "parallax9 inspect", "--frob"},
      {"inspect_missing_file", {"inspect", "{dir}/missing.vmf"}, 1, F, "{dir}/missing.vmf", "", "cannot read"},
      {"inspect_empty_file", {"inspect", "{dir}/empty.vmf"}, 1, F, "{dir}/empty.vmf", "", "not a VMF map"},
      {"inspect_empty_bsp", {"inspect", "{dir}/empty.bsp"}, 1, F, "{dir}/empty.bsp", "", "not a Source BSP"},
      {"inspect_garbage_bsp", {"inspect", "{dir}/garbage.bsp"}, 1, F, "{dir}/garbage.bsp", "", "not a Source BSP"},
      {"inspect_short_bsp", {"inspect", "{dir}/short.bsp"}, 1, F, "{dir}/short.bsp", ""},
      {"inspect_empty_mdl", {"inspect", "{dir}/empty.mdl"}, 1, F, "{dir}/empty.mdl", "", "not a Source model"},
      {"inspect_garbage_mdl", {"inspect", "{dir}/garbage.mdl"}, 1, F, "{dir}/garbage.mdl", "", "not a Source model"},
      {"inspect_missing_mdl", {"inspect", "{dir}/missing.mdl"}, 1, F, "{dir}/missing.mdl", "", "cannot read"},
      {"inspect_mdl_windings", {"inspect", "{dir}/empty.mdl", "--windings"}, 2, C, "parallax9 inspect", "{dir}/empty.mdl", "is a studio model"},
      {"render_garbage_bsp", {"render", "{dir}/garbage.bsp", "-o", "{dir}/r/x.png"}, 1, F, "{dir}/garbage.bsp", "", "not a Source BSP"},
      {"compare_garbage_bsp", {"compare", "{data}/obb_room.vmf", "{dir}/garbage.bsp"}, 1, F, "{dir}/garbage.bsp", "", "not a Source BSP"},
      {"inspect_binary_garbage", {"inspect", "{dir}/garbage.vmf"}, 1, F, "{dir}/garbage.vmf", ""},
      {"inspect_ends_mid_token", {"inspect", "{dir}/truncated.vmf"}, 1, F, "{dir}/truncated.vmf", "(-128 64 9", "end of file"},
      {"inspect_nan_coordinate", {"inspect", "{dir}/nan.vmf"}, 1, F, "{dir}/nan.vmf", "(-128 nan 96) (128 64 96) (128 -64 96)", "solid 3 side 1"},
      {"inspect_inf_coordinate", {"inspect", "{dir}/inf.vmf"}, 1, F, "{dir}/inf.vmf", "(-128 64 inf) (128 64 96) (128 -64 96)", "solid 3 side 1"},
      {"inspect_1e308_coordinate", {"inspect", "{dir}/huge.vmf"}, 1, F, "{dir}/huge.vmf", "", "solid 3 side 1"},
      // compile
      {"compile_no_map", {"compile"}, 2, C, "parallax9 compile", "", "missing required argument map"},
      {"compile_missing_file", {"compile", "{dir}/missing.vmf", "-o", "{dir}/out"}, 1, F, "{dir}/missing.vmf", "", "cannot read"},
      {"compile_empty_file", {"compile", "{dir}/empty.vmf", "-o", "{dir}/out"}, 1, F, "{dir}/empty.vmf", ""},
      {"compile_binary_garbage", {"compile", "{dir}/garbage.vmf", "-o", "{dir}/out"}, 1, F, "{dir}/garbage.vmf", ""},
      {"compile_bad_precision", {"compile", "{data}/obb_room.vmf", "--precision", "rgba8", "-o", "{dir}/out"}, 2, C, "parallax9 compile", "rgba8"},
      {"compile_missing_game", {"compile", "{data}/obb_room.vmf", "--game", "{dir}/no_game", "-o", "{dir}/out"}, 2, C, "parallax9 compile", "{dir}/no_game"},
      {"compile_out_without_value", {"compile", "{data}/obb_room.vmf", "-o"}, 2, C, "parallax9 compile", "", "--out needs a value"},
      {"compile_unwritable_out", {"compile", "{data}/obb_room.vmf", "-o", "{dir}/afile/out"}, 2, C, "parallax9 compile", "{dir}/afile/out"},
      // material
      {"material_no_game", {"material", "dev/x"}, 2, C, "parallax9 material", "", "missing required option --game"},
      {"material_missing_game", {"material", "dev/x", "--game", "{dir}/no_game"}, 2, C, "parallax9 material", "{dir}/no_game"},
      {"material_not_found", {"material", "t/none", "--game", "{dir}/game"}, 1, F, "materials/t/none.vmt", "t/none"},
      {"material_empty_file", {"material", "t/empty", "--game", "{dir}/game"}, 1, F, "{dir}/game/materials/t/empty.vmt", ""},
      {"material_binary_garbage", {"material", "t/garbage", "--game", "{dir}/game"}, 1, F, "{dir}/game/materials/t/garbage.vmt", ""},
      {"material_missing_library", {"material", "parallax9/ceiling", "--game", "{scenes}/game", "--shaders", "{dir}/no.so"}, 2, C,
       "parallax9 material", "{dir}/no.so"},
      // render
      {"render_no_out", {"render", "{data}/obb_room.vmf"}, 2, C, "parallax9 render", "", "missing required option --out"},
      {"render_missing_file", {"render", "{dir}/missing.vmf", "-o", "{dir}/r/x.png"}, 1, F, "{dir}/missing.vmf", "", "cannot read"},
      {"render_empty_file", {"render", "{dir}/empty.vmf", "-o", "{dir}/r/x.png"}, 1, F, "{dir}/empty.vmf", ""},
      {"render_binary_garbage", {"render", "{dir}/garbage.vmf", "-o", "{dir}/r/x.png"}, 1, F, "{dir}/garbage.vmf", ""},
      {"render_bad_size", {"render", "{data}/obb_room.vmf", "--size", "10x", "-o", "{dir}/r/x.png"}, 2, C, "parallax9 render", "10x"},
      {"render_bad_mode", {"render", "{data}/obb_room.vmf", "--mode", "fancy", "-o", "{dir}/r/x.png"}, 2, C, "parallax9 render", "fancy"},
      {"render_cubemap_size_out_of_range", {"render", "{data}/obb_room.vmf", "--cubemap-size", "5000", "-o", "{dir}/r/x.png"}, 2, C,
       "parallax9 render", "5000"},
      {"render_bad_camera", {"render", "{data}/obb_room.vmf", "--camera", "1,2", "-o", "{dir}/r/x.png"}, 2, C, "parallax9 render", "1,2"},
      {"render_bad_fov", {"render", "{data}/obb_room.vmf", "--fov", "abc", "-o", "{dir}/r/x.png"}, 2, C, "parallax9 render", "abc"},
      {"render_camera_excludes_entity", {"render", "{data}/obb_room.vmf", "--camera", "0,0,0", "--camera-entity", "x", "-o", "{dir}/r/x.png"}, 2, C,
       "parallax9 render", "", "excludes"},
      {"render_unwritable_out", {"render", "{data}/obb_room.vmf", "-o", "{dir}/afile/x.png"}, 2, C, "parallax9 render", "{dir}/afile"},
      {"render_unknown_camera_entity", {"render", "{data}/obb_room.vmf", "--camera-entity", "nobody", "--cubemap-size", "8", "-o", "{dir}/r/x.png"}, 1,
       F, "{data}/obb_room.vmf", "nobody"},
      // demo
      {"demo_bad_width", {"demo", "--width", "1", "--out", "{dir}/d"}, 2, C, "parallax9 demo", "1"},
      {"demo_missing_scene", {"demo", "--scene", "{dir}/missing.vmf", "--out", "{dir}/d"}, 1, F, "{dir}/missing.vmf", "", "cannot read"},
      {"demo_empty_scene", {"demo", "--scene", "{dir}/empty.vmf", "--out", "{dir}/d"}, 1, F, "{dir}/empty.vmf", ""},
      {"demo_missing_game", {"demo", "--game", "{dir}/no_game", "--out", "{dir}/d"}, 2, C, "parallax9 demo", "{dir}/no_game"},
      {"demo_unwritable_out", {"demo", "--out", "{dir}/afile/d"}, 2, C, "parallax9 demo", "{dir}/afile/d"},
      // validate
      {"validate_no_profile", {"validate", "{dir}/tiny.vert"}, 2, C, "parallax9 validate", "", "missing required option --profile"},
      {"validate_unknown_profile", {"validate", "--profile", "ps_9_9", "{dir}/tiny.vert"}, 2, C, "parallax9 validate", "ps_9_9"},
      {"validate_bad_stage", {"validate", "--profile", "ps_2_0", "--stage", "gs", "{dir}/garbage.frag"}, 2, C, "parallax9 validate", "gs"},
      {"validate_wrong_stage", {"validate", "--profile", "ps_2_0", "{dir}/tiny.vert"}, 2, C, "parallax9 validate", "ps_2_0", "vertex shader"},
      {"validate_missing_file", {"validate", "--profile", "vs_2_0", "{dir}/missing.vert"}, 1, F, "{dir}/missing.vert", "", "cannot read"},
      {"validate_empty_file", {"validate", "--profile", "vs_2_0", "{dir}/empty.vert"}, 1, F, "{dir}/empty.vert", "", "empty"},
      {"validate_binary_garbage", {"validate", "--profile", "ps_2_0", "{dir}/garbage.frag"}, 1, F, "{dir}/garbage.frag", ""},
      // shadercompile
      {"shadercompile_no_output", {"shadercompile", "{dir}/tiny.vert"}, 2, C, "parallax9 shadercompile", "", "missing required option --output"},
      {"shadercompile_unknown_profile", {"shadercompile", "{dir}/tiny.vert", "-o", "{dir}/sc", "--profile", "ps_9"}, 2, C, "parallax9 shadercompile",
       "ps_9"},
      {"shadercompile_bad_jobs", {"shadercompile", "{dir}/tiny.vert", "-o", "{dir}/sc", "-j", "-5"}, 2, C, "parallax9 shadercompile", "-5"},
      {"shadercompile_jobs_not_a_number", {"shadercompile", "{dir}/tiny.vert", "-o", "{dir}/sc", "-j", "many"}, 2, C, "parallax9 shadercompile",
       "many"},
      {"shadercompile_missing_file", {"shadercompile", "{dir}/missing.glsl", "-o", "{dir}/sc"}, 1, F, "{dir}/missing.glsl", "", "cannot read"},
      {"shadercompile_empty_file", {"shadercompile", "{dir}/empty.vert", "-o", "{dir}/sc"}, 1, F, "{dir}/empty.vert", "", "empty"},
      {"shadercompile_binary_garbage", {"shadercompile", "{dir}/garbage.frag", "-o", "{dir}/sc"}, 1, F, "{dir}/garbage.frag", ""},
      {"shadercompile_unwritable_output", {"shadercompile", "{dir}/tiny.vert", "-o", "{dir}/afile/sc"}, 2, C, "parallax9 shadercompile",
       "{dir}/afile/sc"},
      // tradeoff and stability: option errors, inputs and outputs checked before any measuring
      {"tradeoff_no_out", {"tradeoff"}, 2, C, "parallax9 tradeoff", "", "missing required option --out"},
      {"tradeoff_bad_frames", {"tradeoff", "--frames", "2", "--out", "{dir}/t"}, 2, C, "parallax9 tradeoff", "2"},
      {"tradeoff_bad_cubemap_sizes", {"tradeoff", "--cubemap-sizes", "16,abc", "--out", "{dir}/t"}, 2, C, "parallax9 tradeoff", "16,abc"},
      {"tradeoff_bad_size", {"tradeoff", "--size", "0x0", "--out", "{dir}/t"}, 2, C, "parallax9 tradeoff", "0x0"},
      {"tradeoff_empty_map", {"tradeoff", "{dir}/empty.vmf", "--out", "{dir}/t"}, 1, F, "{dir}/empty.vmf", ""},
      {"stability_bad_inputs_per_case", {"stability", "--inputs-per-case", "0", "--out", "{dir}/s"}, 2, C, "parallax9 stability", "0"},
      {"stability_unknown_option", {"stability", "--frob"}, 2, C, "parallax9 stability", "--frob"},
      {"tradeoff_missing_file", {"tradeoff", "{dir}/missing.vmf", "--out", "{dir}/t"}, 1, F, "{dir}/missing.vmf", "", "cannot read"},
      {"tradeoff_unwritable_out", {"tradeoff", "{data}/obb_room.vmf", "--out", "{dir}/afile/t"}, 2, C, "parallax9 tradeoff", "{dir}/afile/t"},
      {"stability_filter_matches_nothing", {"stability", "--filter", "no_such_case", "--out", "{dir}/s"}, 2, C, "parallax9 stability",
       "no_such_case"},
      {"stability_unwritable_out", {"stability", "--out", "{dir}/afile/s"}, 2, C, "parallax9 stability", "{dir}/afile/s"},
  };
  return cases;
}

// gtest's name for a case in its messages (instead of the bytes of the struct).
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class CliErrors : public ::testing::TestWithParam<Case> {};

TEST_P(CliErrors, ExitCodeAndMessageStyle) {
  const Case& c = GetParam();
  const std::filesystem::path dir = std::filesystem::path(P9_TEST_BINARY_DIR) / "cli_tests" / c.name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  WriteFixtures(dir);
  const auto expand = [&](std::string s) {
    s = Replace(s, "{dir}", dir.string());
    s = Replace(s, "{data}", P9_CLI_ENGINE_DATA);
    s = Replace(s, "{scenes}", P9_CLI_SCENES);
    return Replace(s, "{shaders}", P9_CLI_SHADERS);
  };
  std::string command = ShellQuote(P9_CLI);
  for (const std::string& arg : c.args) command += " " + ShellQuote(expand(arg));
  command += " >" + ShellQuote((dir / "stdout.txt").string()) + " 2>" + ShellQuote((dir / "stderr.txt").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command << ": did not exit normally (status " << status << ")";
  const std::string err = ReadFile(dir / "stderr.txt");
  EXPECT_EQ(WEXITSTATUS(status), c.exit_code) << command << "\nstderr:\n" << err;
  ASSERT_FALSE(err.empty()) << command << ": a failure without a message";

  // FILE[:LINE:COL]: error[ Pnnnn]: message   (the shader validator adds its rule codes)
  static const std::regex file_line(R"(^(.+?)(:[0-9]+:[0-9]+)?: (error|warning|note)( P[0-9]+)?: .+$)");
  static const std::regex command_line(R"(^(parallax9( [a-z0-9]+)?): (error|warning|note): .+$)");
  std::istringstream lines(err);
  std::string line, first_error;
  while (std::getline(lines, line)) {
    const bool styled = std::regex_match(line, command_line) || std::regex_match(line, file_line);
    if (c.progress_on_stderr && !styled) continue;
    EXPECT_TRUE(styled) << "not in the error style: " << line;
    if (first_error.empty() && line.find("error") != std::string::npos) first_error = line;
  }
  ASSERT_FALSE(first_error.empty()) << "no error line in:\n" << err;
  std::smatch m;
  if (c.style == Style::kCommand) {
    ASSERT_TRUE(std::regex_match(first_error, m, command_line)) << first_error;
    EXPECT_EQ(m[1].str(), c.where) << first_error;
  } else {
    ASSERT_FALSE(std::regex_match(first_error, command_line)) << "expected a file's name first: " << first_error;
    ASSERT_TRUE(std::regex_match(first_error, m, file_line)) << first_error;
    EXPECT_EQ(m[1].str(), expand(c.where)) << first_error;
  }
  if (!c.quoted.empty()) {
    EXPECT_NE(err.find("'" + expand(c.quoted) + "'"), std::string::npos) << "value not quoted in:\n" << err;
  }
  if (!c.also.empty()) {
    EXPECT_NE(err.find(c.also), std::string::npos) << "\"" << c.also << "\" not in:\n" << err;
  }
}

INSTANTIATE_TEST_SUITE_P(Commands, CliErrors, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
