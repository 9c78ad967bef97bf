// tier1's shared text helpers: numbers from text and Source's ASCII case-insensitive comparisons.
#include <gtest/gtest.h>

#include "tier1/strtools.h"

namespace p9 {
namespace {

TEST(StrTools, ParseFiniteNumberTakesWholeFiniteTokensOnly) {
  EXPECT_EQ(ParseFiniteNumber("-12.5e1"), -125.0);
  EXPECT_FALSE(ParseFiniteNumber("12abc"));
  EXPECT_FALSE(ParseFiniteNumber("1e999"));
  EXPECT_FALSE(ParseFiniteNumber("nan"));
  EXPECT_FALSE(ParseFiniteNumber(""));
}

TEST(StrTools, CaseInsensitiveComparisonsFoldAsciiOnly) {
  EXPECT_TRUE(EqualsIgnoreCase("Prop_Static", "prop_static"));
  EXPECT_FALSE(EqualsIgnoreCase("prop_static", "prop_statics"));
  EXPECT_FALSE(EqualsIgnoreCase("\xc3\x89", "\xc3\xa9")) << "UTF-8 \u00c9 and \u00e9 differ, as V_stricmp has them";
  EXPECT_TRUE(HasPrefixIgnoreCase("Materials/dev/floor", "materials/"));
  EXPECT_FALSE(HasPrefixIgnoreCase("mat", "materials/"));
  EXPECT_TRUE(HasSuffixIgnoreCase("pak01_DIR.VPK", "_dir.vpk"));
  EXPECT_FALSE(HasSuffixIgnoreCase("vpk", "_dir.vpk"));
  EXPECT_EQ(ToLower("DEV\\Dev_Floor.VMT"), "dev\\dev_floor.vmt");
  EXPECT_EQ(ToLowerForwardSlashes("DEV\\Dev_Floor"), "dev/dev_floor");
}

}  // namespace
}  // namespace p9
