// Real files (srctools' test data) and write/read round trips.
#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "tier1/keyvalues.h"

namespace p9 {
namespace {

const std::filesystem::path kData = P9_TIER1_TEST_DATA;

TEST(KeyValuesData, SrctoolsVmtWithOddBracesAndProxies) {
  KeyValues kv;
  Diagnostics diagnostics;
  ASSERT_TRUE(kv.LoadFromFile(kData / "test_export.vmt", &diagnostics)) << diagnostics.ToString();
  ASSERT_EQ(kv.GetSubKeyCount(), 1u);
  const KeyValues& shader = *kv.GetFirstSubKey();
  EXPECT_EQ(shader.GetName(), "LightmappedGeneric");
  EXPECT_STREQ(shader.GetString("$basetexture"), "tools/toolsskybox");
  EXPECT_STREQ(shader.GetString("$SURFACEPROP"), "dirt");
  EXPECT_EQ(shader.GetInt("$selfillum"), 1);
  EXPECT_STREQ(shader.GetString("$reflectivity"), "[.4 .8 .12]");
  const KeyValues* sine = shader.FindKey("proxies/sine");
  ASSERT_NE(sine, nullptr);
  EXPECT_FLOAT_EQ(sine->GetFloat("period"), 2.3f);
  EXPECT_STREQ(sine->GetString("resultVar"), "$selfillumscale[0]");
}

TEST(KeyValuesData, SrctoolsVmfWithEscapedQuotes) {
  KeyValues kv;
  Diagnostics diagnostics;
  ASSERT_TRUE(kv.LoadFromFile(kData / "test_regression.vmf", &diagnostics)) << diagnostics.ToString();
  EXPECT_EQ(kv.GetInt("versioninfo/editorversion"), 400);
  EXPECT_STREQ(kv.GetString("viewsettings/views/v1/position"), "(128.384 -65536 -12.7467)");
  const KeyValues* entity = nullptr;
  for (const KeyValues& k : kv.SubKeys()) {
    if (KeyNameEquals(k.GetName(), "entity") && KeyNameEquals(k.GetString("classname"), "info_target")) entity = &k;
  }
  ASSERT_NE(entity, nullptr);
  EXPECT_STREQ(entity->GetString("escaped_key"), "Some key with \"quotes\" in it.");
  // Outputs use ESC (0x1B) as the separator, as newer Hammer versions write them.
  EXPECT_STREQ(entity->GetString("connections/OnUser1"), "!player\x1BHolster\"Weapon\"\x1B\x1B" "0.1\x1B-1");
  const KeyValues* side = kv.FindKey("world/solid/side");
  ASSERT_NE(side, nullptr);
  EXPECT_STREQ(side->GetString("plane"), "(128 128 128) (256 128 128) (256 512 128)");
}

void ExpectRoundTrip(const KeyValues& original, const KeyValuesWriteOptions& options = {}) {
  const std::string text = original.SaveToString(options);
  KeyValues reread;
  Diagnostics diagnostics;
  KeyValuesOptions read_options;
  read_options.escapes = options.escapes;
  ASSERT_TRUE(reread.LoadFromBuffer("written", text, &diagnostics, read_options)) << diagnostics.ToString() << text;
  EXPECT_TRUE(reread.Equals(original)) << text;
  EXPECT_EQ(reread.SaveToString(options), text);
}

TEST(KeyValuesData, SharedFilesRoundTripThroughTheWriter) {
  for (const char* file : {"test_export.vmt", "test_regression.vmf"}) {
    KeyValues kv;
    ASSERT_TRUE(kv.LoadFromFile(kData / file)) << file;
    ExpectRoundTrip(kv);
  }
}

TEST(KeyValuesData, AwkwardStringsRoundTrip) {
  KeyValues kv;
  KeyValues* root = kv.CreateNewKey("Root \"quoted\" name");
  root->SetString("quote", "a \"b\" c");
  root->SetString("backslash", "dev\\dev_blend\\");
  root->SetString("escape-lookalike", "\\n is not a newline here");
  root->SetString("newline", "line1\nline2\ttab");
  root->SetString("braces", "{ } // not a comment");
  root->SetString("empty", "");
  root->SetString("cond", "[$X360]");
  root->CreateNewKey("empty block");
  root->AddSubKey(std::make_unique<KeyValues>("dup"))->SetValue("1");
  root->AddSubKey(std::make_unique<KeyValues>("dup"))->SetValue("2");
  ExpectRoundTrip(kv);
}

TEST(KeyValuesData, WriterUsesSourceLayout) {
  KeyValues kv;
  ASSERT_TRUE(kv.LoadFromBuffer("x", "Shader { $a 1 sub { b \"q\\\"\" } }"));
  EXPECT_EQ(kv.SaveToString(), "\"Shader\"\n{\n\t\"$a\"\t\t\"1\"\n\t\"sub\"\n\t{\n\t\t\"b\"\t\t\"q\\\"\"\n\t}\n}\n");
  EXPECT_EQ(kv.FindKey("shader/sub")->WriteNode(), "\"sub\"\n{\n\t\"b\"\t\t\"q\\\"\"\n}\n");
}

TEST(KeyValuesData, SaveToFileAndLoadFromFile) {
  KeyValues kv;
  kv.SetString("a/b", "c");
  const std::filesystem::path path = test::ScratchDir("tier1_tests", "keyvalues_save") / "save.txt";
  ASSERT_TRUE(kv.SaveToFile(path));
  KeyValues reread;
  ASSERT_TRUE(reread.LoadFromFile(path));
  EXPECT_TRUE(reread.Equals(kv));
  std::filesystem::remove(path);
  Diagnostics diagnostics;
  EXPECT_FALSE(reread.LoadFromFile(path, &diagnostics));
  EXPECT_NE(diagnostics.ToString().find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace p9
