#include "engine/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "map_builders.h"

namespace p9 {
namespace {

void ExpectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// clip = rows . (p, 1), then the perspective divide.
struct Projected {
  glm::dvec3 ndc;
  double w;
};
Projected Project(const std::array<glm::vec4, 4>& rows, const glm::dvec3& p) {
  const glm::dvec4 h(p, 1.0);
  const glm::dvec4 clip(glm::dot(glm::dvec4(rows[0]), h), glm::dot(glm::dvec4(rows[1]), h), glm::dot(glm::dvec4(rows[2]), h),
                        glm::dot(glm::dvec4(rows[3]), h));
  return {glm::dvec3(clip) / clip.w, clip.w};
}

Camera TestCamera() {
  Camera c;
  c.origin = {100, 200, 50};
  c.angles = {10, 30, 5};
  c.width = 640;
  c.height = 480;
  return c;
}

TEST(AngleVectors, ZeroAnglesLookDownPlusXWithRightMinusY) {
  const AngleBasis b = AngleVectors({0, 0, 0});
  ExpectNear(b.forward, {1, 0, 0});
  ExpectNear(b.right, {0, -1, 0});
  ExpectNear(b.up, {0, 0, 1});
}

TEST(AngleVectors, YawTurnsFromPlusXTowardPlusY) {
  const AngleBasis b = AngleVectors({0, 90, 0});
  ExpectNear(b.forward, {0, 1, 0});
  ExpectNear(b.right, {1, 0, 0});
  ExpectNear(b.up, {0, 0, 1});
}

TEST(AngleVectors, PositivePitchLooksDown) {
  ExpectNear(AngleVectors({90, 0, 0}).forward, {0, 0, -1});
  const AngleBasis b = AngleVectors({45, 0, 0});
  EXPECT_LT(b.forward.z, 0);
  EXPECT_GT(b.up.x, 0) << "looking down tilts up forward";
}

TEST(AngleVectors, RollTurnsAboutForwardAsMathlib) {
  // mathlib: roll 90 with pitch = yaw = 0 gives right = (0, 0, -1), up = (0, -1, 0).
  const AngleBasis b = AngleVectors({0, 0, 90});
  ExpectNear(b.forward, {1, 0, 0});
  ExpectNear(b.right, {0, 0, -1});
  ExpectNear(b.up, {0, -1, 0});
}

TEST(AngleVectors, GiveAnOrthonormalBasisWithRightEqualToForwardCrossUp) {
  for (const glm::dvec3 angles : {glm::dvec3(10, 30, 5), glm::dvec3(-80, 200, -45), glm::dvec3(33, -120, 170)}) {
    const AngleBasis b = AngleVectors(angles);
    EXPECT_NEAR(glm::length(b.forward), 1, 1e-12);
    EXPECT_NEAR(glm::length(b.right), 1, 1e-12);
    EXPECT_NEAR(glm::length(b.up), 1, 1e-12);
    EXPECT_NEAR(glm::dot(b.forward, b.up), 0, 1e-12);
    ExpectNear(glm::cross(b.forward, b.up), b.right);
  }
}

TEST(AngleMatrix, ColumnsAreForwardLeftUp) {
  for (const glm::dvec3 angles : {glm::dvec3(0, 0, 0), glm::dvec3(10, 30, 5), glm::dvec3(-80, 200, -45)}) {
    const AngleBasis b = AngleVectors(angles);
    const glm::dmat3 m = AngleMatrix(angles);
    ExpectNear(m[0], b.forward);
    ExpectNear(m[1], -b.right);
    ExpectNear(m[2], b.up);
  }
}

TEST(ViewProjection, APointStraightAheadProjectsToTheImageCentre) {
  const Camera c = TestCamera();
  const auto rows = ViewProjection(c);
  const Projected p = Project(rows, c.origin + 500.0 * AngleVectors(c.angles).forward);
  EXPECT_NEAR(p.ndc.x, 0, 1e-5);
  EXPECT_NEAR(p.ndc.y, 0, 1e-5);
  EXPECT_GT(p.w, 0);
}

TEST(ViewProjection, RightIsTheRightHalfAndUpIsTheTopHalf) {
  const Camera c = TestCamera();
  const auto rows = ViewProjection(c);
  const AngleBasis b = AngleVectors(c.angles);
  const glm::dvec3 ahead = c.origin + 500.0 * b.forward;
  const Projected right = Project(rows, ahead + 50.0 * b.right);
  EXPECT_GT(right.ndc.x, 0.05);
  EXPECT_NEAR(right.ndc.y, 0, 1e-5);
  const Projected up = Project(rows, ahead + 50.0 * b.up);
  EXPECT_GT(up.ndc.y, 0.05) << "NDC +y is the top of the image (row 0)";
  EXPECT_NEAR(up.ndc.x, 0, 1e-5);
  // Pixel rows count from the top: y_pixel = (1 - ndc.y) / 2 * height.
  EXPECT_LT((1 - up.ndc.y) / 2 * c.height, c.height / 2.0);
}

TEST(ViewProjection, FovIsHorizontalAndTheVerticalOneFollowsTheAspect) {
  Camera c = TestCamera();
  c.fov_x_degrees = 90;
  const auto rows = ViewProjection(c);
  const AngleBasis b = AngleVectors(c.angles);
  const glm::dvec3 ahead = c.origin + 300.0 * b.forward;
  EXPECT_NEAR(Project(rows, ahead + 300.0 * b.right).ndc.x, 1, 1e-5) << "45 degrees right is the right edge";
  EXPECT_NEAR(Project(rows, ahead - 300.0 * b.right).ndc.x, -1, 1e-5);
  // tan(fov_y / 2) = tan(fov_x / 2) * height / width.
  EXPECT_NEAR(Project(rows, ahead + 300.0 * 480.0 / 640.0 * b.up).ndc.y, 1, 1e-5);
  c.fov_x_degrees = 60;
  const double half = std::tan(30.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(Project(ViewProjection(c), ahead + 300.0 * half * b.right).ndc.x, 1, 1e-5);
}

TEST(ViewProjection, DepthRunsFromZeroAtNearToOneAtFarAndGrowsWithDistance) {
  const Camera c = TestCamera();
  const auto rows = ViewProjection(c);
  const glm::dvec3 f = AngleVectors(c.angles).forward;
  EXPECT_NEAR(Project(rows, c.origin + c.z_near * f).ndc.z, 0, 1e-5);
  EXPECT_NEAR(Project(rows, c.origin + c.z_far * f).ndc.z, 1, 1e-5);
  double previous = -1;
  for (const double d : {8.0, 64.0, 512.0, 4096.0, 30000.0}) {
    const double depth = Project(rows, c.origin + d * f).ndc.z;
    EXPECT_GT(depth, previous) << d;
    previous = depth;
  }
  EXPECT_LT(Project(rows, c.origin - 100.0 * f).w, 0) << "behind the camera";
}

TEST(ViewProjection, ATriangleClockwiseFromTheCameraIsClockwiseOnScreen) {
  Camera c;
  c.origin = {0, 0, 0};
  c.angles = {0, 0, 0};  // looking down +X, right = -Y
  const auto rows = ViewProjection(c);
  // Seen from the camera: top, bottom right, bottom left (clockwise); the vbsp plane normal
  // (p0 - p1) x (p2 - p1) faces the camera.
  const glm::dvec3 p0(100, 0, 10), p1(100, -10, -10), p2(100, 10, -10);
  EXPECT_LT(glm::cross(p0 - p1, p2 - p1).x, 0);
  const glm::dvec3 a = Project(rows, p0).ndc, b = Project(rows, p1).ndc, d = Project(rows, p2).ndc;
  const double signed_area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
  EXPECT_LT(signed_area, 0) << "negative area with y up = clockwise (D3D9 front face)";
}

TEST(ViewProjection, RefusesUnusableCameras) {
  Camera c = TestCamera();
  EXPECT_EQ(CameraProblem(c), "");
  c.fov_x_degrees = 180;
  EXPECT_NE(CameraProblem(c).find("180"), std::string::npos);
  EXPECT_THROW(ViewProjection(c), std::invalid_argument);
  c = TestCamera();
  c.width = 0;
  EXPECT_NE(CameraProblem(c).find("0x480"), std::string::npos);
  c = TestCamera();
  c.z_near = 0;
  EXPECT_NE(CameraProblem(c).find("z_near"), std::string::npos);
  c = TestCamera();
  c.z_far = 2;
  EXPECT_THROW(ViewProjection(c), std::invalid_argument);
}

VmfEntity Entity(int id, std::string classname, std::vector<VmfKeyValue> keys) {
  VmfEntity e;
  e.id = id;
  e.classname = std::move(classname);
  e.keys = std::move(keys);
  return e;
}

VmfMap CameraMap() {
  VmfMap map = test::EmptyMap("cams.vmf");
  map.entities.push_back(Entity(2, "Point_Camera", {{"targetname", "Cam1"}, {"origin", "10 20 30"}, {"angles", "15 90 0"}, {"FOV", "75"}}));
  map.entities.push_back(Entity(3, "info_player_start", {{"origin", "-64 0 0"}, {"angles", "0 180 0"}}));
  map.entities.push_back(Entity(4, "info_target", {{"targetname", "look"}, {"origin", "1 2 3"}}));
  map.entities.push_back(Entity(5, "info_observer_point", {{"targetname", "obs"}, {"origin", "0 0 128"}, {"angles", "89 0 0"}, {"fov", "0"}}));
  map.entities.push_back(Entity(6, "light", {{"targetname", "lamp"}, {"origin", "0 0 0"}}));
  return map;
}

TEST(CameraFromEntity, PointCameraByTargetnameIgnoringCase) {
  Diagnostics d;
  const auto c = CameraFromEntity(CameraMap(), "CAM1", d);
  ASSERT_TRUE(c) << d.ToString();
  EXPECT_TRUE(d.Empty()) << d.ToString();
  ExpectNear(c->origin, {10, 20, 30});
  ExpectNear(c->angles, {15, 90, 0});
  EXPECT_DOUBLE_EQ(c->fov_x_degrees, 75);
}

TEST(CameraFromEntity, InfoPlayerStartByClassnameAtEyeHeight) {
  Diagnostics d;
  const auto c = CameraFromEntity(CameraMap(), "info_player_start", d);
  ASSERT_TRUE(c) << d.ToString();
  ExpectNear(c->origin, {-64, 0, kPlayerEyeHeight});
  ExpectNear(c->angles, {0, 180, 0});
  EXPECT_DOUBLE_EQ(c->fov_x_degrees, 90);
}

TEST(CameraFromEntity, InfoTargetAndObserverPointUseDefaults) {
  Diagnostics d;
  const auto target = CameraFromEntity(CameraMap(), "look", d);
  ASSERT_TRUE(target) << d.ToString();
  ExpectNear(target->angles, {0, 0, 0});
  const auto observer = CameraFromEntity(CameraMap(), "obs", d);
  ASSERT_TRUE(observer) << d.ToString();
  EXPECT_DOUBLE_EQ(observer->fov_x_degrees, 90) << "fov 0 is the default";
  ExpectNear(observer->origin, {0, 0, 128});
}

TEST(CameraFromEntity, AMissingNameListsTheCameraEntities) {
  Diagnostics d;
  EXPECT_FALSE(CameraFromEntity(CameraMap(), "lamp", d)) << "a light is not a camera";
  ASSERT_EQ(d.ErrorCount(), 1u);
  const std::string message = d.All()[0].ToString();
  EXPECT_NE(message.find("cams.vmf"), std::string::npos) << message;
  EXPECT_NE(message.find("'lamp'"), std::string::npos) << message;
  EXPECT_NE(message.find("Point_Camera 'Cam1' id 2"), std::string::npos) << message;
  EXPECT_NE(message.find("info_player_start (no targetname) id 3"), std::string::npos) << message;
  EXPECT_NE(message.find("info_target 'look' id 4"), std::string::npos) << message;
  EXPECT_EQ(message.find("light"), std::string::npos) << message;

  Diagnostics empty;
  EXPECT_FALSE(CameraFromEntity(test::EmptyMap(), "x", empty));
  EXPECT_NE(empty.ToString().find("has no point_camera"), std::string::npos) << empty.ToString();
}

// A compiled map starts where a player spawns, in kSpawnClassnames' order, 64 units above the
// spawn's origin with its angles, whatever else the map holds; a VMF starts at its point_camera.
TEST(DefaultCamera, CompiledMapsStartAtThePlayerSpawnInOrder) {
  VmfMap map = CameraMap();
  map.entities.push_back(Entity(7, "info_player_deathmatch", {{"origin", "5 5 5"}, {"angles", "0 45 0"}}));
  map.entities.push_back(Entity(8, "info_player_terrorist", {{"origin", "1 1 1"}, {"angles", "0 10 0"}}));
  Diagnostics d;
  auto c = DefaultCameraOf(map, true, d);
  ASSERT_TRUE(c) << d.ToString();
  EXPECT_EQ(c->entity, "info_player_start (no targetname) id 3");
  ExpectNear(c->camera.origin, {-64, 0, 64});
  ExpectNear(c->camera.angles, {0, 180, 0});

  map.entities.erase(map.entities.begin() + 1);  // no info_player_start: the next class that exists
  c = DefaultCameraOf(map, true, d);
  ASSERT_TRUE(c) << d.ToString();
  EXPECT_EQ(c->entity, "info_player_terrorist (no targetname) id 8") << "terrorist before deathmatch";
  ExpectNear(c->camera.origin, {1, 1, 65});
  ExpectNear(c->camera.angles, {0, 10, 0});

  c = DefaultCameraOf(map, false, d);  // a VMF: its point_camera
  ASSERT_TRUE(c) << d.ToString();
  EXPECT_EQ(c->entity, "Point_Camera 'Cam1' id 2");
  ExpectNear(c->camera.origin, {10, 20, 30});
}

TEST(DefaultCamera, WithoutSpawnsFallsBackToCameraEntitiesThenFails) {
  VmfMap map = test::EmptyMap("m.bsp");
  map.entities.push_back(Entity(4, "info_target", {{"targetname", "look"}, {"origin", "1 2 3"}}));
  map.entities.push_back(Entity(5, "info_observer_point", {{"origin", "0 0 128"}}));
  Diagnostics d;
  auto c = DefaultCameraOf(map, true, d);
  ASSERT_TRUE(c) << d.ToString();
  EXPECT_EQ(c->entity, "info_observer_point (no targetname) id 5") << "info_observer_point before info_target";
  ExpectNear(c->camera.origin, {0, 0, 128});  // no eye height for a non-spawn
  map.entities.pop_back();
  c = DefaultCameraOf(map, true, d);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->entity, "info_target 'look' id 4");
  Diagnostics none;
  EXPECT_FALSE(DefaultCameraOf(test::EmptyMap("m.bsp"), true, none));
  EXPECT_NE(none.ToString().find("m.bsp"), std::string::npos) << none.ToString();
  EXPECT_NE(none.ToString().find("no camera: give --camera"), std::string::npos) << none.ToString();
}

TEST(DefaultCamera, BadKeysOfTheChosenSpawnAreReported) {
  VmfMap map = test::EmptyMap("m.bsp");
  map.entities.push_back(Entity(9, "info_player_teleport", {{"origin", "1 x 2"}}));
  Diagnostics d;
  EXPECT_FALSE(DefaultCameraOf(map, true, d));
  EXPECT_NE(d.ToString().find("info_player_teleport (no targetname) id 9: \"origin\" '1 x 2' is not three numbers"), std::string::npos)
      << d.ToString();
}

TEST(CameraFromEntity, BadKeysAreQuoted) {
  VmfMap map = test::EmptyMap();
  map.entities.push_back(Entity(2, "point_camera", {{"targetname", "a"}, {"origin", "1 2"}}));
  map.entities.push_back(Entity(3, "point_camera", {{"targetname", "b"}, {"origin", "1 2 3"}, {"angles", "0 x 0"}}));
  map.entities.push_back(Entity(4, "point_camera", {{"targetname", "c"}, {"origin", "1 2 3"}, {"fov", "200"}}));
  map.entities.push_back(Entity(5, "point_camera", {{"targetname", "d"}}));
  for (const auto& [name, quoted] : {std::pair{"a", "'1 2'"}, {"b", "'0 x 0'"}, {"c", "'200'"}, {"d", "no \"origin\""}}) {
    Diagnostics d;
    EXPECT_FALSE(CameraFromEntity(map, name, d)) << name;
    EXPECT_NE(d.ToString().find(quoted), std::string::npos) << d.ToString();
  }
}

TEST(CameraFromEntity, DuplicateNamesUseTheFirstWithAWarning) {
  VmfMap map = test::EmptyMap();
  map.entities.push_back(Entity(2, "info_target", {{"targetname", "spot"}, {"origin", "1 0 0"}}));
  map.entities.push_back(Entity(3, "point_camera", {{"targetname", "SPOT"}, {"origin", "2 0 0"}}));
  Diagnostics d;
  const auto c = CameraFromEntity(map, "spot", d);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->origin.x, 1);
  EXPECT_FALSE(d.HasErrors());
  EXPECT_NE(d.ToString().find("2 camera entities"), std::string::npos) << d.ToString();
}

TEST(CameraCommandLine, ParsesCommaSeparatedTriples) {
  std::string error;
  const auto origin = ParseCameraOrigin("1,-2.5,3e2", error);
  ASSERT_TRUE(origin) << error;
  ExpectNear(*origin, {1, -2.5, 300});
  const auto angles = ParseCameraAngles(" 10 , 90 ,0 ", error);
  ASSERT_TRUE(angles) << error;
  ExpectNear(*angles, {10, 90, 0});
}

TEST(CameraCommandLine, BadValuesAreQuoted) {
  for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "", "1,,3", "1 2 3", "1,2,nan", "1,2,3x"}) {
    std::string error;
    EXPECT_FALSE(ParseCameraOrigin(bad, error)) << bad;
    EXPECT_NE(error.find("--camera '" + std::string(bad) + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("X,Y,Z"), std::string::npos) << error;
    error.clear();
    EXPECT_FALSE(ParseCameraAngles(bad, error)) << bad;
    EXPECT_NE(error.find("--angles '" + std::string(bad) + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("P,Y,R"), std::string::npos) << error;
  }
}

TEST(CameraCommandLine, FovIsInZeroToOneEighty) {
  std::string error;
  EXPECT_EQ(ParseCameraFov("75", error), 75.0);
  for (const char* bad : {"0", "180", "-5", "wide", ""}) {
    EXPECT_FALSE(ParseCameraFov(bad, error)) << bad;
    EXPECT_NE(error.find("'" + std::string(bad) + "'"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace p9
