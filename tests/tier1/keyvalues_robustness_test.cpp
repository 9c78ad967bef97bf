// Hostile input: random bytes, truncation, unbalanced braces, deep nesting. The parsers must
// only ever produce diagnostics — never crash, hang or recurse without bound.
#include <gtest/gtest.h>

#include <random>

#include "tier1/keyvalues.h"
#include "tier1/keyvalues2.h"

namespace p9 {
namespace {

std::string RandomBytes(std::size_t size, std::uint32_t seed, std::string_view alphabet = {}) {
  std::mt19937 rng(seed);
  std::string bytes(size, '\0');
  for (char& c : bytes) {
    const auto r = static_cast<std::uint32_t>(rng());
    c = alphabet.empty() ? static_cast<char>(r & 0xFF) : alphabet[r % alphabet.size()];
  }
  return bytes;
}

void ExpectOnlyDiagnostics(std::string_view text) {
  KeyValues kv;
  Diagnostics diagnostics;
  const bool loaded = kv.LoadFromBuffer("fuzz.txt", text, &diagnostics);
  EXPECT_EQ(loaded, !diagnostics.HasErrors()) << "true exactly when nothing was reported";
  for (const Diagnostic& d : diagnostics.All()) {
    EXPECT_EQ(d.where.file, "fuzz.txt");
    EXPECT_GE(d.where.line, 1);
    EXPECT_FALSE(d.message.empty());
  }
  (void)kv.SaveToString();  // whatever was built can be written
  DmxDocument dmx;
  Diagnostics dmx_diagnostics;
  EXPECT_FALSE(dmx.LoadFromBuffer("fuzz.dmx", text, &dmx_diagnostics));
  EXPECT_TRUE(dmx_diagnostics.HasErrors());  // no header, at least
  (void)dmx.SaveToString();
}

TEST(KeyValuesRobustness, SixtyFourKilobytesOfRandomBytes) {
  const std::string bytes = RandomBytes(64 * 1024, 20240601u);
  KeyValues kv;
  Diagnostics diagnostics;
  EXPECT_FALSE(kv.LoadFromBuffer("fuzz.bin", bytes, &diagnostics));
  EXPECT_TRUE(diagnostics.HasErrors());
  EXPECT_LE(diagnostics.All().size(), 201u);  // capped
  ExpectOnlyDiagnostics(bytes);
}

TEST(KeyValuesRobustness, RandomTokenSoup) {
  // Mostly syntax characters, so braces, quotes, conditionals and escapes meet in every order.
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    ExpectOnlyDiagnostics(RandomBytes(4096, seed, "{}{}\"\"\\[]$!&|ab \n\r\t/#<>-,"));
  }
}

TEST(KeyValuesRobustness, EveryTruncationOfARealFile) {
  const std::string text = "#base \"b.txt\"\nShader\n{\n\t$a \"x\\\"y\" [$WIN32]\n\tsub { k v }\n}\n";
  for (std::size_t n = 0; n <= text.size(); ++n) ExpectOnlyDiagnostics(std::string_view(text).substr(0, n));
}

TEST(KeyValuesRobustness, DeepNestingIsCappedWithAnError) {
  const int depth = 100000;
  std::string text;
  for (int i = 0; i < depth; ++i) text += "k{";
  text += "leaf 1";
  for (int i = 0; i < depth; ++i) text += "}";
  KeyValues kv;
  Diagnostics diagnostics;
  EXPECT_FALSE(kv.LoadFromBuffer("deep.txt", text, &diagnostics));
  ASSERT_EQ(diagnostics.All().size(), 1u) << diagnostics.ToString();
  const Diagnostic& d = diagnostics.All()[0];
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 2 * 256 + 2);  // the '{' of the 257th block
  EXPECT_NE(d.message.find("256"), std::string::npos);
  int levels = 0;
  for (const KeyValues* k = &kv; k->GetFirstSubKey(); k = k->GetFirstSubKey()) ++levels;
  EXPECT_EQ(levels, 256);
}

TEST(KeyValuesRobustness, UnclosedDeepNestingEndsWithFewErrors) {
  std::string text;
  for (int i = 0; i < 50000; ++i) text += "k {\n";
  KeyValues kv;
  Diagnostics diagnostics;
  EXPECT_FALSE(kv.LoadFromBuffer("open.txt", text, &diagnostics));
  EXPECT_TRUE(diagnostics.HasErrors());
  // The depth cap, the skipped block left open, and the innermost built block left open.
  EXPECT_EQ(diagnostics.All().size(), 3u) << diagnostics.ToString();
}

TEST(KeyValuesRobustness, ManyStrayClosingBracesAreCapped) {
  KeyValues kv;
  Diagnostics diagnostics;
  EXPECT_FALSE(kv.LoadFromBuffer("braces.txt", std::string(100000, '}'), &diagnostics));
  EXPECT_EQ(diagnostics.ErrorCount(), 100000u);
  EXPECT_EQ(diagnostics.All().size(), 201u);
  EXPECT_NE(diagnostics.All().back().message.find("too many errors"), std::string::npos);
}

TEST(KeyValuesRobustness, DeeplyNestedKeyValues2IsCapped) {
  std::string text = "<!-- dmx encoding keyvalues2 1 format dmx 1 -->\n";
  for (int i = 0; i < 20000; ++i) text += "\"DmElement\" { \"c\" ";
  DmxDocument dmx;
  Diagnostics diagnostics;
  EXPECT_FALSE(dmx.LoadFromBuffer("deep.dmx", text, &diagnostics));
  EXPECT_NE(diagnostics.ToString().find("nested deeper than 256"), std::string::npos) << diagnostics.ToString();
}

}  // namespace
}  // namespace p9
