// Inputs found by the fuzz targets (fuzz/fuzz_keyvalues*.cpp) that once broke tier1's readers.
#include <gtest/gtest.h>

#include <variant>

#include "tier1/keyvalues2.h"

namespace p9 {
namespace {

// An attribute given twice used to keep the first one's pending element reference: it was then
// resolved into whatever attribute took that slot (an int here, or an array with fewer values),
// and writing the document threw std::bad_variant_access (or wrote out of bounds).
TEST(FuzzRegression, DuplicateAttributeDropsTheReferencesOfTheValueItReplaces) {
  const char* text = R"(<!-- dmx encoding keyvalues2 1 format vpd 1 -->
"DmElement"
{
	"id" "elementid" "x"
	"a" "element" "x"
	"b" "int" "1"
	"a" "element" "x"
	"c" "element_array" [ "element" "x", "element" "x" ]
	"c" "int_array" [ ]
	"d" "element" "x"
	"d" "float" "2"
	"e" "element" "x"
	"e" "DmeInline" { }
}
)";
  DmxDocument document;
  Diagnostics diagnostics;
  EXPECT_FALSE(document.LoadFromBuffer("dup.dmx", text, &diagnostics));
  EXPECT_EQ(diagnostics.ErrorCount(), 4u) << diagnostics.ToString();  // one per repeated name
  const DmElement* element = document.FindElement("x");
  ASSERT_NE(element, nullptr);
  EXPECT_EQ(element->GetElement("a"), element);  // the second reference is resolved
  EXPECT_EQ(element->GetInt("b"), 1);
  const DmAttribute* c = element->Find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->type, DmAttributeType::Int);
  EXPECT_TRUE(c->values.empty());
  EXPECT_EQ(element->GetFloat("d"), 2.0f);
  ASSERT_NE(element->GetElement("e"), nullptr);
  EXPECT_EQ(element->GetElement("e")->GetType(), "DmeInline");
  EXPECT_NO_THROW((void)document.SaveToString());
}

}  // namespace
}  // namespace p9
