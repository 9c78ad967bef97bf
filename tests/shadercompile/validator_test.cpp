// Accepted and rejected shaders across rules and profiles: each case names the exact rule codes
// and lines it must produce (errors and warnings), nothing more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "shadercompile/validator.h"

namespace p9 {
namespace {

// 5 lines: bodies start on line 6 (kPs + 5 = body line n is line 5 + n).
constexpr const char* kPs =
    "#version 450\n"
    "layout(location = 0) in vec2 uv;\n"
    "layout(location = 0) out vec4 color;\n"
    "layout(std140, binding = 1) uniform PixelConstants { vec4 c[32]; };\n"
    "layout(binding = 0) uniform sampler2D base;\n";
// 4 lines: bodies start on line 5.
constexpr const char* kVs =
    "#version 450\n"
    "layout(location = 0) in vec4 position;\n"
    "layout(location = 0) out vec2 uv;\n"
    "layout(std140, binding = 0) uniform VertexConstants { vec4 c[64]; };\n";

struct Case {
  const char* name;
  Profile profile;
  std::string source;
  std::set<std::pair<std::string, int>> expected;  // {code, line}; empty = accepted
};

// Names the case in test output instead of dumping its bytes.
[[maybe_unused]] void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string Ps(const char* body) { return std::string(kPs) + body; }
std::string Vs(const char* body) { return std::string(kVs) + body; }
int P(int body_line) { return 5 + body_line; }
int V(int body_line) { return 4 + body_line; }

std::vector<Case> Cases() {
  return {
      // ---- accepted ----
      {"ps20_texture", Profile::kPs20, Ps("void main() { color = texture(base, uv) * c[0]; }\n"), {}},
      {"ps30_loop_indexes_constants_unrolls", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 8; i++) acc += c[i];\n  color = acc;\n}\n"), {}},
      {"ps2b_loop_16", Profile::kPs2b,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 16; i++) acc += c[i] * uv.x;\n  color = acc;\n}\n"), {}},
      {"ps30_dissertation_plane_loop", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int j = 0; j < 32; j++)\n"
          "    if (c[0].x > float(j)) acc += c[j];\n  color = acc;\n}\n"), {}},
      {"vs30_indexes_uniform_by_expression", Profile::kVs30,
       Vs("void main() {\n  int k = int(position.w);\n  gl_Position = c[k];\n  uv = position.xy;\n}\n"), {}},
      {"ps30_float_counter", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (float a = 0.0; a < 4.0; a += 0.5) acc += vec4(a);\n  color = acc;\n}\n"), {}},
      {"ps30_255_iterations_stay_a_loop", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 255; i++) acc = acc * c[0] + c[1];\n  color = acc;\n}\n"), {}},
      {"ps30_nesting_4", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int a = 0; a < 3; a++)\n   for (int b = 0; b < 3; b++)\n"
          "    for (int d = 0; d < 3; d++)\n     for (int e = 0; e < 3; e++) acc = acc * c[1] + c[2];\n  color = acc;\n}\n"), {}},
      {"vs20_single_loop", Profile::kVs20,
       Vs("void main() {\n  vec4 p = position;\n  for (int i = 0; i < 10; i++) p = p * c[0] + c[1];\n"
          "  gl_Position = p;\n  uv = p.xy;\n}\n"), {}},
      {"ps30_dynamic_break", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 8; i++) {\n    if (acc.x > uv.x) break;\n"
          "    acc += c[0];\n  }\n  color = acc;\n}\n"), {}},
      {"ps20_discard", Profile::kPs20, Ps("void main() {\n  if (uv.x < 0.5) discard;\n  color = c[0];\n}\n"), {}},
      {"ps30_zero_trip_loop", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int i = 0; i < 0; i++) acc += c[1];\n  color = acc;\n}\n"), {}},
      {"es100_appendix_a_fragment", Profile::kPs20,
       "#version 100\nprecision mediump float;\nvarying vec2 uv;\nuniform vec4 k[4];\n"
       "void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 4; i++) acc += k[i];\n  gl_FragColor = acc;\n}\n", {}},
      {"ps30_decrement_by_3", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 10; i > 0; i -= 3) acc += c[0];\n  color = acc;\n}\n"), {}},
      {"ps30_not_equal_terminates", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i != 10; i += 2) acc += c[0];\n  color = acc;\n}\n"), {}},
      {"vs30_four_vertex_samplers", Profile::kVs30,
       Vs("layout(binding = 16) uniform sampler2D heights[4];\nvoid main() {\n"
          "  gl_Position = position + textureLod(heights[0], position.xy, 0.0) + textureLod(heights[3], position.xy, 0.0);\n"
          "  uv = position.xy;\n}\n"), {}},
      {"ps30_224_constants", Profile::kPs30,
       "#version 450\nlayout(location = 0) out vec4 color;\n"
       "layout(std140, binding = 1) uniform PixelConstants { vec4 c[224]; };\nvoid main() { color = c[223]; }\n", {}},
      {"ps30_constant_index_is_fine", Profile::kPs30, Ps("void main() { color = c[3] + c[2 * 4]; }\n"), {}},

      // ---- rejected: loops and trip counts ----
      {"ps30_float_not_equal_never_ends", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (float a = 0.0; a != 20.0; a -= 2.0) acc += vec4(a);\n  color = acc;\n}\n"),
       {{"P9011", P(3)}}},
      {"ps30_uniform_bound", Profile::kPs30,
       Ps("layout(std140, binding = 2) uniform Counts { int n; };\nvoid main() {\n  vec4 acc = vec4(0.0);\n"
          "  for (int i = 0; i < n; i++) acc += c[0];\n  color = acc;\n}\n"),
       {{"P9010", P(4)}, {"P9001", P(4)}}},
      {"ps30_while", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  while (acc.x < 1.0) acc += c[0];\n  color = acc;\n}\n"),
       {{"P9002", P(3)}, {"P9010", P(3)}}},
      {"ps30_do_while_counted", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  int i = 0;\n  do {\n    acc += c[0];\n    i++;\n  } while (i < 4);\n"
          "  color = acc;\n}\n"),
       {{"P9002", P(4)}}},  // glslang places a do-while at its 'do'
      {"ps30_counter_written_in_body", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 8; i++) {\n    acc += c[0];\n    i += 1;\n  }\n"
          "  color = acc;\n}\n"),
       {{"P9001", P(5)}, {"P9010", P(3)}}},
      {"ps30_int_overflow_never_ends", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i >= 0; i++) acc += c[0];\n  color = acc;\n}\n"),
       {{"P9011", P(3)}}},
      {"ps30_wrong_direction_never_ends", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 10; i--) acc += c[0];\n  color = acc;\n}\n"),
       {{"P9011", P(3)}}},
      {"ps2b_uniform_bound", Profile::kPs2b,
       Ps("uniform int n;\nvoid main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < n; i++) acc += c[0];\n  color = acc;\n}\n"),
       // ps_2_b has no i# registers: the loose int takes c32, one past the 32 float constants.
       {{"P9010", P(4)}, {"P9001", P(4)}, {"P9020", P(1)}}},
      {"ps30_300_iterations_forced_unroll_overflows_slots", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int i = 0; i < 300; i++) acc = sin(acc) * c[1];\n  color = acc;\n}\n"),
       {{"P9012", P(3)}, {"P9042", P(1)}}},
      {"ps30_nesting_5", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int a = 0; a < 2; a++)\n   for (int b = 0; b < 2; b++)\n"
          "    for (int d = 0; d < 2; d++)\n     for (int e = 0; e < 2; e++)\n      for (int f = 0; f < 2; f++) acc = acc * c[1] + c[2];\n"
          "  color = acc;\n}\n"),
       {{"P9013", P(3)}}},
      {"vs20_nesting_2", Profile::kVs20,
       Vs("void main() {\n  vec4 p = position;\n  for (int i = 0; i < 4; i++)\n    for (int j = 0; j < 4; j++) p = p * c[0] + c[1];\n"
          "  gl_Position = p;\n  uv = p.xy;\n}\n"),
       {{"P9013", V(3)}}},
      {"ps20_dynamic_break", Profile::kPs20,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 4; i++) {\n    if (acc.x > uv.x) break;\n"
          "    acc += c[0];\n  }\n  color = acc;\n}\n"),
       {{"P9014", P(4)}}},
      {"ps30_executed_limit", Profile::kPs30,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int a = 0; a < 250; a++)\n    for (int b = 0; b < 250; b++) acc = acc * c[1] + c[2];\n"
          "  color = acc;\n}\n"),
       {{"P9043", P(1)}}},

      // ---- rejected: indexing (Appendix A) ----
      {"ps20_uniform_index_by_varying", Profile::kPs20,
       Ps("void main() {\n  int k = int(uv.x);\n  color = c[k];\n}\n"), {{"P9003", P(3)}}},
      {"ps30_sampler_index_by_varying", Profile::kPs30,
       Ps("layout(binding = 2) uniform sampler2D maps[4];\nvoid main() {\n  int k = int(uv.x);\n  color = texture(maps[k], uv);\n}\n"),
       {{"P9003", P(4)}}},
      {"ps30_local_array_index_by_varying", Profile::kPs30,
       Ps("void main() {\n  vec4 t[2] = vec4[2](c[0], c[1]);\n  color = t[int(uv.x)];\n}\n"), {{"P9003", P(3)}}},

      // ---- rejected: DX10+ features ----
      {"ps30_bitwise_and", Profile::kPs30, Ps("void main() {\n  int x = int(uv.x) & 3;\n  color = c[0] * float(x);\n}\n"),
       {{"P9030", P(2)}}},
      {"ps30_shift", Profile::kPs30, Ps("void main() {\n  int x = int(uv.x) << 2;\n  color = c[0] * float(x);\n}\n"),
       {{"P9030", P(2)}}},
      {"ps30_texel_fetch", Profile::kPs30, Ps("void main() {\n  color = texelFetch(base, ivec2(2, 3), 0);\n}\n"),
       {{"P9031", P(2)}}},
      {"ps30_texture_size", Profile::kPs30,
       Ps("void main() {\n  vec2 size = vec2(textureSize(base, 0));\n  color = c[0] * size.x;\n}\n"), {{"P9032", P(2)}}},
      {"ps30_texture_gather", Profile::kPs30, Ps("void main() {\n  color = textureGather(base, uv);\n}\n"),
       {{"P9033", P(2)}}},
      {"ps30_image_load", Profile::kPs30,
       Ps("layout(binding = 3, rgba8) uniform readonly image2D img;\nvoid main() {\n  color = imageLoad(img, ivec2(0));\n}\n"),
       {{"P9034", P(3)}}},
      {"vs30_vertex_id", Profile::kVs30,
       Vs("void main() {\n  gl_Position = position * float(gl_VertexID);\n  uv = position.xy;\n}\n"), {{"P9035", V(2)}}},
      {"vs30_derivative", Profile::kVs30,
       Vs("void main() {\n  gl_Position = position;\n  uv = dFdx(position.xy);\n}\n"), {{"P9036", V(3)}}},

      // ---- rejected: register budgets ----
      {"ps20_40_constants", Profile::kPs20,
       "#version 450\nlayout(location = 0) out vec4 color;\n"
       "layout(std140, binding = 1) uniform Big { vec4 k[40]; };\nvoid main() { color = k[0]; }\n",
       {{"P9020", 3}}},
      {"ps30_register_by_offset", Profile::kPs30,
       "#version 450\nlayout(location = 0) out vec4 color;\n"
       "layout(std140, binding = 1) uniform Regs {\n  layout(offset = 3680) vec4 c230;\n};\nvoid main() { color = c230; }\n",
       {{"P9020", 3}}},
      {"ps20_17_samplers", Profile::kPs20,
       "#version 450\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 color;\n"
       "layout(binding = 0) uniform sampler2D maps[17];\nvoid main() { color = texture(maps[16], uv); }\n",
       {{"P9022", 4}}},
      {"vs20_any_sampler", Profile::kVs20,
       Vs("layout(binding = 16) uniform sampler2D heights;\nvoid main() {\n"
          "  gl_Position = position + textureLod(heights, position.xy, 0.0);\n  uv = position.xy;\n}\n"),
       {{"P9022", V(1)}}},
      {"vs30_five_samplers", Profile::kVs30,
       Vs("layout(binding = 16) uniform sampler2D heights[5];\nvoid main() {\n"
          "  gl_Position = position + textureLod(heights[4], position.xy, 0.0);\n  uv = position.xy;\n}\n"),
       {{"P9022", V(1)}}},
      {"ps20_11_interpolators", Profile::kPs20,
       "#version 450\nlayout(location = 0) in vec4 t[11];\nlayout(location = 0) out vec4 color;\n"
       "void main() { color = t[0] + t[10]; }\n",
       {{"P9023", 2}}},
      {"ps30_5_outputs", Profile::kPs30,
       "#version 450\nlayout(location = 0) out vec4 mrt[5];\n"
       "void main() { for (int i = 0; i < 5; i++) mrt[i] = vec4(float(i)); }\n",
       {{"P9024", 2}}},

      // ---- rejected: instruction slots ----
      {"ps20_arithmetic_slots", Profile::kPs20,
       Ps("void main() {\n  vec4 acc = c[0];\n  for (int i = 0; i < 40; i++) acc = normalize(acc * c[1] + c[2]);\n  color = acc;\n}\n"),
       {{"P9040", P(1)}}},
      {"ps20_texture_slots", Profile::kPs20,
       Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (int i = 0; i < 40; i++) acc += texture(base, uv + c[i].xy);\n"
          "  color = acc;\n}\n"),
       {{"P9040", P(1)}, {"P9041", P(1)}}},

      // ---- other ----
      {"es100_while_still_reported", Profile::kPs20,
       "#version 100\nprecision mediump float;\nvarying vec2 uv;\n"
       "void main() {\n  float x = 0.0;\n  while (x < uv.x) x += 0.25;\n  gl_FragColor = vec4(x);\n}\n",
       {{"P9002", 6}, {"P9010", 6}}},
      {"syntax_error", Profile::kPs30, Ps("void main() {\n  color = vec4(1.0) +;\n}\n"), {{"P9000", P(2)}}},
  };
}

class ValidatorCase : public testing::TestWithParam<Case> {};

TEST_P(ValidatorCase, ReportsExactlyTheExpectedRulesAndLines) {
  const Case& c = GetParam();
  ValidateOptions options;
  options.profile = c.profile;
  options.file_name = std::string(c.name) + ".glsl";
  const ValidationResult result = ValidateShader(c.source, options);
  std::set<std::pair<std::string, int>> actual;
  std::string all;
  for (const ShaderDiagnostic& d : result.diagnostics) {
    all += FormatDiagnostic(d) + "\n";
    if (d.severity != ShaderSeverity::kNote) actual.insert({std::string(GetRuleInfo(d.rule).code), d.line});
  }
  EXPECT_EQ(actual, c.expected) << all;
  const bool has_error = std::any_of(result.diagnostics.begin(), result.diagnostics.end(),
                                     [](const ShaderDiagnostic& d) { return d.severity == ShaderSeverity::kError; });
  EXPECT_EQ(result.ok(), !has_error);
  if (c.expected.empty()) {
    EXPECT_TRUE(result.ok()) << all;
  }
}

INSTANTIATE_TEST_SUITE_P(Shaders, ValidatorCase, testing::ValuesIn(Cases()),
                         [](const testing::TestParamInfo<Case>& param_info) { return std::string(param_info.param.name); });

TEST(Validator, DiagnosticFormatNamesFileLineColumnCodeAndFxc) {
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.file_name = "loop.frag";
  const ValidationResult result = ValidateShader(
      Ps("void main() {\n  vec4 acc = vec4(0.0);\n  for (float a = 0.0; a != 20.0; a -= 2.0) acc += vec4(a);\n  color = acc;\n}\n"),
      options);
  ASSERT_FALSE(result.diagnostics.empty());
  EXPECT_EQ(FormatDiagnostic(result.diagnostics.front()).rfind("loop.frag:8:3: error P9011: loop does not terminate", 0), 0u)
      << FormatDiagnostic(result.diagnostics.front());
  EXPECT_NE(FormatDiagnostic(result.diagnostics.front()).find("(fxc X3511)"), std::string::npos);
}

TEST(Validator, Es100HasNoSpirvButSaysSo) {
  ValidateOptions options;
  options.profile = Profile::kPs20;
  const ValidationResult result =
      ValidateShader("#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n", options);
  EXPECT_TRUE(result.ok());
  EXPECT_FALSE(result.slots.available);
  EXPECT_FALSE(result.slots.unavailable_reason.empty());
  EXPECT_NE(DescribeEstimate(result.slots, Profile::kPs20).find("no estimate"), std::string::npos);
}

TEST(Validator, DefinesReachThePreprocessor) {
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.defines = {{"COUNT", "300"}};
  const std::string source = Ps("void main() {\n  vec4 acc = c[0];\n  for (int i = 0; i < COUNT; i++) acc = acc * c[1];\n  color = acc;\n}\n");
  ValidationResult result = ValidateShader(source, options);
  ASSERT_EQ(result.loops.size(), 1u);
  EXPECT_EQ(result.loops[0].trip_count, 300);
  EXPECT_TRUE(result.loops[0].unrolled);
  options.defines = {{"COUNT", "12"}};
  result = ValidateShader(source, options);
  EXPECT_EQ(result.loops[0].trip_count, 12);
  EXPECT_FALSE(result.loops[0].unrolled);
}

TEST(Validator, SlotEstimateCountsCostTable) {
  ValidateOptions options;
  options.profile = Profile::kPs20;
  // normalize ~3, a texture fetch 1: the estimate must see both.
  const ValidationResult result =
      ValidateShader(Ps("void main() { color = texture(base, uv) * vec4(normalize(c[0].xyz), 1.0); }\n"), options);
  ASSERT_TRUE(result.slots.available);
  EXPECT_EQ(result.slots.texture, 1);
  EXPECT_GE(result.slots.arithmetic, 4);
  EXPECT_LE(result.slots.arithmetic, 8);
  EXPECT_FALSE(result.spirv.empty());
}

TEST(Validator, ReportsRegisterUsage) {
  ValidateOptions options;
  options.profile = Profile::kPs30;
  const ValidationResult result = ValidateShader(Ps("void main() { color = texture(base, uv) * c[0]; }\n"), options);
  EXPECT_EQ(result.usage.float_constants, 32);
  EXPECT_EQ(result.usage.samplers, 1);
  EXPECT_EQ(result.usage.inputs, 1);
  EXPECT_EQ(result.usage.outputs, 1);
}

// docs/validator.md's rule table lists every rule (AllRules) once, with its fxc counterpart, and no
// rule that does not exist.
TEST(Validator, EveryRuleIsDocumentedWithItsFxcCode) {
  const char* source_dir = std::getenv("P9_SOURCE_DIR");
  std::ifstream in(std::filesystem::path(source_dir ? source_dir : P9_TEST_SOURCE_DIR) / "docs" / "validator.md");
  ASSERT_TRUE(in) << "docs/validator.md";
  std::map<std::string, std::string> documented;  // code -> fxc column
  const std::regex row(R"(^\| (P9[0-9]{3}) \| *([A-Z0-9]*) *\|)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) {
      EXPECT_TRUE(documented.emplace(m[1], m[2]).second) << m[1] << " is listed twice";
    }
  }
  const std::vector<Rule> rules = AllRules();
  ASSERT_FALSE(rules.empty());
  for (const Rule rule : rules) {
    const RuleInfo& info = GetRuleInfo(rule);
    const auto it = documented.find(std::string(info.code));
    if (it == documented.end()) {
      ADD_FAILURE() << info.code << " (" << info.title << ") is not in docs/validator.md's rule table";
      continue;
    }
    EXPECT_EQ(it->second, info.fxc) << info.code << "'s fxc code";
    documented.erase(it);
  }
  for (const auto& [code, fxc] : documented) ADD_FAILURE() << "docs/validator.md lists " << code << ", which is no rule";
}

}  // namespace
}  // namespace p9
