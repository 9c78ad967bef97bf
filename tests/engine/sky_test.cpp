// The sky's face table and size, and the map's tonemap scale (engine/sky.h, engine/renderer.h).
#include "engine/sky.h"

#include <string>
#include <vector>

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

// Two nodes: x >= 0 and x < 1000 is leaf 1, x < 0 leaf 2 (both area 1), x >= 1000 leaf 3 (area
// 2: the skybox room); leaf 0 is the solid leaf. Leaf faces: 1 {0, 1}, 2 {1, 2}, 3 {3}.
BspFile TwoAreas() {
  BspFile f;
  f.planes = {{{1, 0, 0}, 0.0f, 0}, {{1, 0, 0}, 1000.0f, 0}};
  BspNode root, room;
  root.planenum = 0, root.children = {1, -3};  // front: node 1; back: leaf 2
  room.planenum = 1, room.children = {-4, -2};  // front: leaf 3; back: leaf 1
  f.nodes = {root, room};
  BspLeaf solid, a, b, sky;
  solid.contents = 1;
  a.area = b.area = 1, sky.area = 2;
  a.firstleafface = 0, a.numleaffaces = 2;
  b.firstleafface = 2, b.numleaffaces = 2;
  sky.firstleafface = 4, sky.numleaffaces = 1;
  f.leafs = {solid, a, b, sky};
  f.leaf_faces = {0, 1, 1, 2, 3};
  f.faces.resize(4);
  return f;
}

TEST(SkyboxArea, TheFacesOfEveryLeafInTheSkyCamerasArea) {
  const BspFile f = TwoAreas();
  std::string problem;
  EXPECT_EQ(SkyboxAreaFaces(f, {1500, 0, 0}, problem), std::vector<int>({3}));
  EXPECT_EQ(problem, "");
  EXPECT_EQ(SkyboxAreaFaces(f, {-5, 0, 0}, problem), std::vector<int>({0, 1, 2})) << "both leaves of area 1, face 1 once";
  EXPECT_EQ(SkyboxAreaFaces(f, {5, 0, 0}, problem), std::vector<int>({0, 1, 2}));
  EXPECT_EQ(problem, "");
}

TEST(SkyboxArea, BadTreesAreProblemsNotReads) {
  BspFile f = TwoAreas();
  f.leaf_faces[4] = 9;  // face 9 of 4
  std::string problem;
  EXPECT_TRUE(SkyboxAreaFaces(f, {1500, 0, 0}, problem).empty());
  EXPECT_EQ(problem, "leaf 3 lists leaf face 4 outside LUMP_LEAFFACES or LUMP_FACES");
  f = TwoAreas();
  f.leafs[3].numleaffaces = 3;  // past the end of leaf_faces
  EXPECT_TRUE(SkyboxAreaFaces(f, {1500, 0, 0}, problem).empty());
  EXPECT_EQ(problem, "leaf 3 lists leaf face 5 outside LUMP_LEAFFACES or LUMP_FACES");
  f = TwoAreas();
  f.nodes[1].children = {-1, -2};  // x >= 1000 is the solid leaf
  EXPECT_TRUE(SkyboxAreaFaces(f, {1500, 0, 0}, problem).empty());
  EXPECT_EQ(problem, "the point is in solid leaf 0");
  f.nodes.clear();
  EXPECT_TRUE(SkyboxAreaFaces(f, {1500, 0, 0}, problem).empty());
  EXPECT_EQ(problem, "the map has no nodes (LUMP_NODES)");
}

TEST(SkyboxArea, TheRoomIsItsDrawnFacesByMaterial) {
  std::vector<BspDrawFace> faces(3);
  for (int i = 0; i < 3; ++i) {
    faces[static_cast<std::size_t>(i)].face = 10 + i;
    faces[static_cast<std::size_t>(i)].material = i == 1 ? "b" : "a";
    faces[static_cast<std::size_t>(i)].vertices = {{{0, 0, float(i)}}, {{1, 0, float(i)}}, {{1, 1, float(i)}}};
    faces[static_cast<std::size_t>(i)].indices = {0, 1, 2};
  }
  const Skybox3D room = BuildSkybox3D({}, faces, {10, 12}, nullptr);
  ASSERT_EQ(room.mesh.batches.size(), 1u) << "face 11 (material b) is not in the area";
  EXPECT_EQ(room.mesh.batches[0].material, "a");
  EXPECT_EQ(room.mesh.batches[0].index_count, 6u);
  EXPECT_EQ(room.mesh.vertices[3].position, glm::vec3(0, 0, 2));
  EXPECT_TRUE(room.lightmap_uvs.empty());
}

// w = scale (p - origin): the sky_camera's origin lands on the world origin, a unit step in the
// room is `scale` units; and the far plane moves out by `scale` while x, y and w stay.
TEST(SkyboxTransform, RoomPointsScaleAboutTheSkyCamera) {
  const std::array<float, 12> m = SkyboxToWorld({100, -200, 50}, 16);
  auto apply = [&](glm::vec3 p) {
    return glm::vec3(m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7], m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]);
  };
  EXPECT_EQ(apply({100, -200, 50}), glm::vec3(0, 0, 0));
  EXPECT_EQ(apply({101, -200, 52}), glm::vec3(16, 0, 32));
  Camera c;
  c.z_far = 1000;
  std::array<float, 16> rows{};
  const auto r = ViewProjection(c);
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) rows[i * 4 + static_cast<std::size_t>(k)] = r[i][k];
  const std::array<float, 16> sky = SkyboxViewProjection(rows, 16);
  auto depth = [](const std::array<float, 16>& v, glm::vec3 p) {
    const float z = v[8] * p.x + v[9] * p.y + v[10] * p.z + v[11], w = v[12] * p.x + v[13] * p.y + v[14] * p.z + v[15];
    return z / w;
  };
  EXPECT_GT(depth(rows, {1500, 0, 0}), 1.0f) << "past the view's far plane";
  EXPECT_NEAR(depth(sky, {16000, 0, 0}), 1.0f, 1e-4) << "the sky pass's far plane is 16 x 1000";
  EXPECT_NEAR(depth(sky, {4, 0, 0}), 0.0f, 1e-5) << "the near plane stays";
  for (std::size_t k : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 12u, 13u, 14u, 15u}) EXPECT_EQ(sky[k], rows[k]) << k;
}

VmfEntity Entity(int id, std::string classname, std::vector<VmfKeyValue> keys, std::vector<VmfKeyValue> connections = {}) {
  VmfEntity e;
  e.id = id;
  e.classname = std::move(classname);
  e.keys = std::move(keys);
  e.connections = std::move(connections);
  return e;
}

TEST(SkyCamera, OriginAndScaleWithSourcesDefault) {
  VmfMap map = test::EmptyMap("m.bsp");
  Diagnostics d;
  EXPECT_FALSE(FindSkyCamera(map, d));
  map.entities.push_back(Entity(4, "sky_camera", {{"origin", "1 2 3"}}));
  auto c = FindSkyCamera(map, d);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->origin, glm::dvec3(1, 2, 3));
  EXPECT_EQ(c->scale, 16.0) << "no scale: 16";
  map.entities[0].keys.push_back({"scale", "0"});
  EXPECT_EQ(FindSkyCamera(map, d)->scale, 16.0) << "scale 0: 16";
  map.entities[0].keys.back().value = "32";
  EXPECT_EQ(FindSkyCamera(map, d)->scale, 32.0);
  EXPECT_TRUE(d.Empty());
  map.entities[0].keys.back().value = "-2";
  EXPECT_FALSE(FindSkyCamera(map, d));
  EXPECT_NE(d.ToString().find("sky_camera id 4: \"scale\" '-2' is not a number >= 0"), std::string::npos) << d.ToString();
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
