// The view: Source's camera conventions and the view-projection matrix in the shader API's
// conventions (docs/architecture.md "Conventions", docs/entities.md "Camera").
//
// Source (mathlib/mathlib_base.cpp, engine view setup):
//   * world Z is up; angles are (pitch, yaw, roll) in degrees (QAngle order);
//   * yaw turns about +Z from +X toward +Y, positive pitch looks down, roll turns about forward;
//   * fov is horizontal (fov_x), 90 by default, and the vertical one follows from the image aspect.
// The matrix maps a world point to D3D9 clip space: rows applied with dp4 (clip = rows . (p, 1)),
// depth 0 at z_near and 1 at z_far, NDC +x to the image's right and +y to its top (row 0).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "vmf/vmf.h"
#include "tier1/diagnostic.h"

namespace p9 {

// QAngle component order (Source's PITCH, YAW, ROLL indices).
inline constexpr int kPitch = 0;
inline constexpr int kYaw = 1;
inline constexpr int kRoll = 2;

// Source's player eye height above info_player_start's origin (VEC_VIEW, 64 units in HL2).
inline constexpr double kPlayerEyeHeight = 64.0;

struct Camera {
  glm::dvec3 origin{0.0};
  glm::dvec3 angles{0.0};      // pitch, yaw, roll in degrees
  double fov_x_degrees = 90;   // horizontal field of view, 0 < fov < 180
  int width = 640, height = 480;  // image size in pixels; aspect = width / height
  double z_near = 4, z_far = 32768;  // Source's defaults (r_nearz's 4 / the map's extent)
};

struct AngleBasis {
  glm::dvec3 forward, right, up;  // unit vectors; right = -(model Y), i.e. forward x up
};

// Source's AngleVectors(angles, &forward, &right, &up), the same formulas as mathlib:
// angles (0, 0, 0) give forward +X, right -Y, up +Z; pitch 90 looks straight down (-Z).
AngleBasis AngleVectors(const glm::dvec3& angles);

// Source's AngleMatrix(angles, matrix3x4_t) rotation part, as columns (glm is column-major):
// column 0 = forward, column 1 = left (-right), column 2 = up, so M * model_point turns model
// space (X forward, Y left, Z up) into world space. matrix3x4_t row i = (M[0][i], M[1][i], M[2][i]).
glm::dmat3 AngleMatrix(const glm::dvec3& angles);

// The world -> clip transform as four float4 rows: clip.x = dot(rows[0], (p, 1)), ... (dp4, the
// layout shaders read from registers). View space is D3D's left-handed (x = right, y = up,
// z = forward); the projection is D3DXMatrixPerspectiveFovLH's with x scale 1/tan(fov_x / 2) and
// y scale x scale * width / height, so depth = z_far (z - z_near) / ((z_far - z_near) z): 0 at the
// near plane, 1 at the far plane. A world triangle clockwise as seen from the camera stays
// clockwise on screen (D3D9's front face). Throws std::invalid_argument when the camera is not
// usable (CameraProblem says why).
std::array<glm::vec4, 4> ViewProjection(const Camera& camera);

// Empty when `camera` can be projected; otherwise what is wrong with the bad value ("fov_x 180 is
// outside (0, 180)", "image size 0x480 ...", "z_near 0 must be positive and below z_far ...").
[[nodiscard]] std::string CameraProblem(const Camera& camera);

// The classnames a camera can come from, in the order CameraFromEntity lists them.
inline constexpr std::array<std::string_view, 4> kCameraClassnames = {"point_camera", "info_player_start",
                                                                      "info_observer_point", "info_target"};
// Where a player spawns, in the order the default view tries them (HL2's info_player_start first,
// then HL2DM's teleport destination, Counter-Strike's two team spawns and HL2DM's deathmatch spawn).
// Each camera sits kPlayerEyeHeight above the entity's origin with its angles.
inline constexpr std::array<std::string_view, 5> kSpawnClassnames = {"info_player_start", "info_player_teleport",
                                                                     "info_player_counterterrorist", "info_player_terrorist",
                                                                     "info_player_deathmatch"};

// The view a render starts from without --camera/--camera-entity, and the entity it came from.
struct DefaultCamera {
  Camera camera;
  std::string entity;  // e.g. "info_player_start (no targetname) id 12"
  std::string classname;
  glm::dvec3 entity_origin{0.0};  // the entity's "origin" (the camera sits at the eye above a spawn)
};

// The default view of `map` (docs/entities.md, "Default view"): a compiled map (`spawn_first`) starts
// where a player spawns, the first entity of the first class of kSpawnClassnames the map has, then
// falls back to the first point_camera, info_observer_point, info_target; a VMF tries point_camera
// first (the view its author placed), then the spawn classes, then info_observer_point and
// info_target. nullopt when the map has none of them (reported, naming the map) or when the chosen
// entity's keys are bad (reported as CameraFromEntity does).
[[nodiscard]] std::optional<DefaultCamera> DefaultCameraOf(const VmfMap& map, bool spawn_first, Diagnostics& diagnostics);

// The camera of the entity whose targetname is `name` (case-insensitive), among point_camera,
// info_observer_point, info_target and the spawn classes (kSpawnClassnames). When no such entity has that
// targetname and `name` is one of those classnames, the first entity of that class is used (maps
// rarely name their info_player_start). Keys: "origin" (x y z, required), "angles" (pitch yaw roll,
// default 0 0 0), and for point_camera and info_observer_point "FOV"/"fov" when positive (else 90).
// A spawn point's camera sits kPlayerEyeHeight above its origin (the player's eye).
// width/height/z_near/z_far keep Camera's defaults; the caller sets the image size.
// Errors (reported to `diagnostics` with the map file; nullopt returned): no such entity — the
// message lists the available camera entities (classname, targetname, id) — and bad key values,
// quoted. Several entities with the name: the first is used, with a warning.
[[nodiscard]] std::optional<Camera> CameraFromEntity(const VmfMap& map, std::string_view name, Diagnostics& diagnostics);

// Whether CameraFromEntity finds an entity for `name` (its keys unchecked): how tradeoff and
// `sweep plan` decide which of the named views each of several maps takes.
bool HasCameraEntity(const VmfMap& map, std::string_view name);
// The map's camera entities for messages: "camera entities: point_camera 'view_main' id 57, ..."
// (or that it has none).
std::string AvailableCameras(const VmfMap& map);

// Command-line forms: "X,Y,Z" (--camera) and "P,Y,R" (--angles): three finite numbers separated by
// commas, spaces around each allowed. On failure nullopt and `error` says what is wrong, quoting
// the value, e.g. "--camera '1,2' is not X,Y,Z (three numbers separated by commas)".
[[nodiscard]] std::optional<glm::dvec3> ParseCameraOrigin(std::string_view text, std::string& error);
[[nodiscard]] std::optional<glm::dvec3> ParseCameraAngles(std::string_view text, std::string& error);
// --fov DEG: a finite number in (0, 180).
[[nodiscard]] std::optional<double> ParseCameraFov(std::string_view text, std::string& error);

}  // namespace p9
