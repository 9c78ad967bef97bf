#include "vmf/vmf.h"

#include <gtest/gtest.h>

namespace p9 {
namespace {

const std::string kData = P9_ENGINE_TEST_DATA;

TEST(Vmf, ReadsHammerOutputWithEntitiesSolidsAndConnections) {
  Diagnostics d;
  const auto map = LoadVmf(kData + "/test_regression.vmf", d);
  ASSERT_TRUE(map.has_value()) << d.ToString();
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  EXPECT_TRUE(EqualsIgnoreCase(map->world.classname, "worldspawn"));
  std::size_t connections = 0, displaced_sides = 0;
  for (const auto& e : map->entities) connections += e.connections.size();
  for (const auto& solid : map->world.solids)
    for (const auto& side : solid.sides) if (side.has_dispinfo) ++displaced_sides;
  for (const auto& e : map->entities)
    for (const auto& solid : e.solids)
      for (const auto& side : solid.sides) if (side.has_dispinfo) ++displaced_sides;
  EXPECT_GE(connections, 1u);
  EXPECT_GE(displaced_sides, 1u);
}

TEST(Vmf, SkipsHiddenEditorAndCordonBlocksAndMatchesNamesCaseInsensitively) {
  const char* text = R"vmf(
World { "id" "1" "ClassName" "worldspawn"
  solid { "id" "2" side { "id" "3" "plane" "(0 0 0) (1 0 0) (1 1 0)" "Material" "DEV/DEV_MEASUREGENERIC01B" } }
  hidden { solid { "id" "9" } }
}
entity { "id" "4" "classname" "Parallax_obb" "TargetName" "room" editor { "color" "1 2 3" } }
hidden { entity { "id" "5" "classname" "light" } }
cordons { cordon { "name" "x" } }
)vmf";
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("t.vmf", text, d);
  ASSERT_TRUE(map.has_value());
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(map->world.solids.size(), 1u);
  EXPECT_EQ(map->world.solids[0].sides[0].material, "DEV/DEV_MEASUREGENERIC01B");
  ASSERT_EQ(map->entities.size(), 1u);
  EXPECT_EQ(map->entities[0].GetOr("targetname", ""), "room");
  EXPECT_TRUE(EqualsIgnoreCase(map->entities[0].classname, "parallax_obb"));
}

TEST(Vmf, BadValuesNameTheIdsAndTheValue) {
  const char* text = R"vmf(world { "id" "1" "classname" "worldspawn"
  solid { "id" "7" side { "id" "8" "plane" "(0 0 0) (1 0) (1 1 0)" }
                   side { "id" "9" "plane" "(0 0 0) (1 0 nan) (1 1 0)" }
                   side { "id" "10" "plane" "(0 0 0) (1 0 0) (1 1 0)" "uaxis" "[1 0 0] 0.25" } } })vmf";
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("bad.vmf", text, d);
  ASSERT_TRUE(map.has_value());
  ASSERT_EQ(d.ErrorCount(), 3u) << d.ToString();
  const std::string all = d.ToString();
  EXPECT_NE(all.find("bad.vmf"), std::string::npos);
  EXPECT_NE(all.find("solid 7 side 8"), std::string::npos) << all;
  EXPECT_NE(all.find("(1 0)"), std::string::npos) << all;
  EXPECT_NE(all.find("side 10"), std::string::npos) << all;
  EXPECT_EQ(map->world.solids[0].sides.size(), 1u);  // only side 10 parsed (its bad uaxis is reported)
}

TEST(Vmf, MissingFilesGarbageAndNoWorldAreErrorsNotCrashes) {
  Diagnostics d;
  EXPECT_FALSE(LoadVmf(kData + "/no_such_map.vmf", d).has_value());
  EXPECT_NE(d.ToString().find("no_such_map.vmf"), std::string::npos);
  Diagnostics g;
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919) % 256);
  EXPECT_FALSE(LoadVmfFromBuffer("garbage.vmf", garbage, g).has_value());
  EXPECT_TRUE(g.HasErrors());
  Diagnostics e;
  EXPECT_FALSE(LoadVmfFromBuffer("empty.vmf", "", e).has_value());
  EXPECT_NE(e.ToString().find("no \"world\" block"), std::string::npos);
}

}  // namespace
}  // namespace p9
