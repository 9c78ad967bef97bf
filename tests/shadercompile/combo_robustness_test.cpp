// Hostile combo headers found by fuzz/fuzz_combo.cpp: each case once crashed the parser (an
// uncaught exception, signed overflow or a stack overflow) and must now give a diagnostic.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "shadercompile/combo.h"

namespace p9 {
namespace {

std::vector<ShaderDiagnostic> Parse(const std::string& source, ComboHeader* out = nullptr) {
  std::vector<ShaderDiagnostic> diagnostics;
  ComboHeader header = ParseComboHeader(source, "hostile.glsl", Profile::kPs30, &diagnostics);
  if (out) *out = header;
  return diagnostics;
}

bool Mentions(const std::vector<ShaderDiagnostic>& diagnostics, const std::string& text) {
  for (const ShaderDiagnostic& d : diagnostics) {
    if (d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(ComboRobustness, SkipLiteralTooLargeIsASyntaxError) {
  std::string error;
  EXPECT_FALSE(ParseSkipExpr("$A <= 100000000000000000000000000000000", 1, &error));
  EXPECT_NE(error.find("32 bits"), std::string::npos) << error;
  EXPECT_TRUE(ParseSkipExpr("2147483647", 1, &error));
}

TEST(ComboRobustness, SkipArithmeticWrapsInsteadOfOverflowing) {
  std::string error;
  const auto expr = ParseSkipExpr("2147483647 * 2147483647 * 2147483647 * 2147483647 + -$BIG - 1", 1, &error);
  ASSERT_TRUE(expr) << error;
  (void)expr->Evaluate({{"BIG", std::numeric_limits<int>::max()}});  // defined, whatever the value
  const auto divide = ParseSkipExpr("((0 - 2147483647 - 1) * (0 - 2147483647 - 1) * -2) / -1 + 1 / 0", 1, &error);
  ASSERT_TRUE(divide) << error;
  (void)divide->Evaluate({});
}

TEST(ComboRobustness, DeepSkipExpressionsAreRefusedNotRecursedInto) {
  std::string error;
  EXPECT_FALSE(ParseSkipExpr(std::string(30000, '(') + "1" + std::string(30000, ')'), 1, &error));
  EXPECT_NE(error.find("deeper than"), std::string::npos) << error;
  EXPECT_FALSE(ParseSkipExpr(std::string(30000, '!') + "1", 1, &error));
  std::string chain = "1";
  for (int i = 0; i < 20000; ++i) chain += "+1";
  EXPECT_FALSE(ParseSkipExpr(chain, 1, &error));
  // Real lines are far from the limit.
  EXPECT_TRUE(ParseSkipExpr("((($A))) + !!!-$B", 1, &error)) << error;
}

TEST(ComboRobustness, RangeBoundsOutsideIntAreErrors) {
  const auto diagnostics = Parse("// STATIC: \"A\" \"0..99999999999\"\n// DYNAMIC: \"B\" \"-99999999999..0\"\n");
  ASSERT_EQ(diagnostics.size(), 2u);
  EXPECT_TRUE(Mentions(diagnostics, "does not fit in an int"));
}

TEST(ComboRobustness, CombosBeyondAnIntIndexAreRefused) {
  ComboHeader header;
  const auto diagnostics = Parse(
      "// STATIC: \"A\" \"-2147483648..2147483647\"\n"
      "// STATIC: \"B\" \"0..65535\"\n// STATIC: \"C\" \"0..65535\"\n// DYNAMIC: \"D\" \"0..1\"\n", &header);
  EXPECT_TRUE(Mentions(diagnostics, "combo 'A' makes more than 2147483647 combos"));
  EXPECT_TRUE(Mentions(diagnostics, "combo 'C' makes more than"));
  EXPECT_EQ(header.statics.size(), 1u);  // B alone fits
  EXPECT_EQ(header.TotalCount(), 65536 * 2);
}

TEST(ComboRobustness, OverlongHeaderLinesAreIgnoredWithAnError) {
  const auto diagnostics = Parse("// STATIC: \"A\" \"0..1\" " + std::string(100000, ' ') + "\n// SKIP: " +
                                 std::string(100000, '(') + "\n// STATIC: \"B\" \"0..1\" " + std::string(60000, '[') + "\n");
  EXPECT_EQ(diagnostics.size(), 3u);
  EXPECT_TRUE(Mentions(diagnostics, "longer than 4096 characters"));
  // Long lines that are not combo lines cost nothing and say nothing.
  EXPECT_TRUE(Parse("// " + std::string(100000, 'x') + "\nfloat a = 1.0; " + std::string(100000, ' ') + "\n").empty());
}

}  // namespace
}  // namespace p9
