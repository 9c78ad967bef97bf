// The sky's face table and size, and the map's tonemap scale (engine/sky.h, engine/renderer.h).
#include "engine/sky.h"

#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/renderer.h"
#include "map_builders.h"

namespace p9 {
namespace {

// MakeSkyVec for axis 0 (+X, "rt"): st_to_vec {3,-1,2} puts s on -Y and t on +Z; (s, t) = (-1,-1)
// is the lower left seen from inside (+Y side, bottom), uv (0, 1).
TEST(SkyFaces, QuadsFollowMakeSkyVec) {
  const auto rt = SkyFaceQuad(0);
  EXPECT_EQ(rt[0].position, glm::vec3(1, 1, -1));
  EXPECT_EQ(rt[0].uv, glm::vec2(0, 1));
  EXPECT_EQ(rt[2].position, glm::vec3(1, -1, 1));
  EXPECT_EQ(rt[2].uv, glm::vec2(1, 0));
  // up (+Z): st_to_vec {-2,-1,3}: x = -t, y = -s; the image's top row (t = 1) at -X.
  const auto up = SkyFaceQuad(4);
  EXPECT_EQ(up[1].position, glm::vec3(-1, 1, 1));  // (s, t) = (-1, 1)
  EXPECT_EQ(up[1].uv, glm::vec2(0, 0));
  // dn (-Z): st_to_vec {2,-1,-3}: x = t, y = -s; the top row at +X.
  const auto dn = SkyFaceQuad(5);
  EXPECT_EQ(dn[1].position, glm::vec3(1, 1, -1));
  EXPECT_EQ(dn[1].uv, glm::vec2(0, 0));
  EXPECT_EQ(kSkyFaces[1].suffix, "lf");
  EXPECT_EQ(kSkyFaces[2].normal, glm::vec3(0, 1, 0)) << "bk is +Y (skytexorder)";
}

TEST(SkyFaces, DrawnAtHalfTheFarPlane) {
  Camera c;
  c.angles = {20, 75, 5};
  c.origin = {100, -40, 9};
  std::array<float, 16> rows{};
  auto fill = [&] {
    const auto r = ViewProjection(c);
    for (std::size_t i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k) rows[i * 4 + static_cast<std::size_t>(k)] = r[i][k];
  };
  fill();
  EXPECT_NEAR(SkyDistance(rows), 16384.0f, 2.0f);
  c.z_far = 1000;
  fill();
  EXPECT_NEAR(SkyDistance(rows), 500.0f, 0.1f);
  EXPECT_EQ(SkyDistance(std::array<float, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), 16384.0f) << "not a perspective: the default";
}

VmfEntity Entity(int id, std::string classname, std::vector<VmfKeyValue> keys, std::vector<VmfKeyValue> connections = {}) {
  VmfEntity e;
  e.id = id;
  e.classname = std::move(classname);
  e.keys = std::move(keys);
  e.connections = std::move(connections);
  return e;
}

TEST(Tonemap, ALogicAutoSettingTheControllersScaleAtSpawn) {
  VmfMap map = test::EmptyMap();
  Diagnostics d;
  EXPECT_EQ(MapTonemap(map, d).scale, 1.0f) << "no controller: 1";
  map.entities.push_back(Entity(2, "env_tonemap_controller", {{"targetname", "tm"}}));
  map.entities.push_back(Entity(3, "logic_auto", {}, {{"OnMapSpawn", "tm,SetTonemapScale,0.5,0,-1"}}));
  Tonemap t = MapTonemap(map, d);
  EXPECT_EQ(t.scale, 0.5f);
  EXPECT_NE(t.source.find("logic_auto id 3 OnMapSpawn"), std::string::npos) << t.source;
  // A BSP keeps outputs as keys, fields separated by ESC; another target does not count.
  map.entities[1] = Entity(3, "logic_auto", {{"OnMapSpawn", "other,SetTonemapScale,3,0,-1"}, {"OnNewGame", "tm\x1bSetTonemapScale\x1b" "2\x1b" "0\x1b-1"}});
  EXPECT_EQ(MapTonemap(map, d).scale, 2.0f);
  EXPECT_TRUE(d.Empty()) << d.ToString();
  map.entities[1] = Entity(3, "logic_auto", {}, {{"OnMapSpawn", "tm,SetTonemapScale,bright,0,-1"}});
  EXPECT_EQ(MapTonemap(map, d).scale, 1.0f);
  EXPECT_NE(d.ToString().find("parameter 'bright' is not a number >= 0"), std::string::npos) << d.ToString();
}

}  // namespace
}  // namespace p9
