#include "engine/camera.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "entitykeys.h"

namespace p9 {
namespace {

double Radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool IsSpawnClass(std::string_view classname) {
  for (const std::string_view c : kSpawnClassnames)
    if (EqualsIgnoreCase(classname, c)) return true;
  return false;
}

bool IsCameraClass(std::string_view classname) {
  for (const std::string_view c : kCameraClassnames)
    if (EqualsIgnoreCase(classname, c)) return true;
  return IsSpawnClass(classname);
}

std::string Describe(const VmfEntity& e) {
  const std::string_view name = e.GetOr("targetname", "");
  return e.classname + (name.empty() ? std::string(" (no targetname)") : " " + QuoteForMessage(name)) + " id " +
         std::to_string(e.id);
}

}  // namespace

std::string AvailableCameras(const VmfMap& map) {
  std::string list;
  for (const VmfEntity& e : map.entities) {
    if (!IsCameraClass(e.classname)) continue;
    list += list.empty() ? "" : ", ";
    list += Describe(e);
  }
  return list.empty() ? "the map has no point_camera, player spawn (info_player_*), info_observer_point or info_target" : "camera entities: " + list;
}

namespace {

// Parses "a<sep>b<sep>c" for the command line, spaces around each number allowed.
std::optional<glm::dvec3> ParseCommaTriple(std::string_view text) {
  glm::dvec3 out{0.0};
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string_view::npos)) return std::nullopt;  // exactly two commas
    std::string_view part = text.substr(start, i < 2 ? comma - start : std::string_view::npos);
    while (!part.empty() && (part.front() == ' ' || part.front() == '\t')) part.remove_prefix(1);
    while (!part.empty() && (part.back() == ' ' || part.back() == '\t')) part.remove_suffix(1);
    const auto value = ParseFiniteNumber(part);
    if (!value) return std::nullopt;
    out[i] = *value;
    start = comma + 1;
  }
  return out;
}

}  // namespace

// One camera entity's view (origin, angles, fov), errors reported naming the entity.
std::optional<Camera> CameraOf(const VmfMap& map, const VmfEntity& e, Diagnostics& diagnostics);

AngleBasis AngleVectors(const glm::dvec3& angles) {
  const double sy = std::sin(Radians(angles[kYaw])), cy = std::cos(Radians(angles[kYaw]));
  const double sp = std::sin(Radians(angles[kPitch])), cp = std::cos(Radians(angles[kPitch]));
  const double sr = std::sin(Radians(angles[kRoll])), cr = std::cos(Radians(angles[kRoll]));
  AngleBasis b;
  b.forward = {cp * cy, cp * sy, -sp};
  b.right = {-1 * sr * sp * cy + -1 * cr * -sy, -1 * sr * sp * sy + -1 * cr * cy, -1 * sr * cp};
  b.up = {cr * sp * cy + -sr * -sy, cr * sp * sy + -sr * cy, cr * cp};
  return b;
}

glm::dmat3 AngleMatrix(const glm::dvec3& angles) {
  const double sy = std::sin(Radians(angles[kYaw])), cy = std::cos(Radians(angles[kYaw]));
  const double sp = std::sin(Radians(angles[kPitch])), cp = std::cos(Radians(angles[kPitch]));
  const double sr = std::sin(Radians(angles[kRoll])), cr = std::cos(Radians(angles[kRoll]));
  const double crcy = cr * cy, crsy = cr * sy, srcy = sr * cy, srsy = sr * sy;
  // mathlib's matrix[row][col] written as glm's m[col][row].
  glm::dmat3 m;
  m[0][0] = cp * cy;
  m[0][1] = cp * sy;
  m[0][2] = -sp;
  m[1][0] = sp * srcy - crsy;
  m[1][1] = sp * srsy + crcy;
  m[1][2] = sr * cp;
  m[2][0] = sp * crcy + srsy;
  m[2][1] = sp * crsy - srcy;
  m[2][2] = cr * cp;
  return m;
}

std::string CameraProblem(const Camera& camera) {
  if (!(camera.fov_x_degrees > 0 && camera.fov_x_degrees < 180)) return "fov_x " + Number(camera.fov_x_degrees) + " is outside (0, 180)";
  if (camera.width <= 0 || camera.height <= 0)
    return "image size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) + " is not positive";
  if (!(camera.z_near > 0 && camera.z_near < camera.z_far && std::isfinite(camera.z_far)))
    return "z_near " + Number(camera.z_near) + " must be positive and below z_far " + Number(camera.z_far);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(camera.origin[i]) || !std::isfinite(camera.angles[i])) return "origin or angles are not finite";
  return {};
}

std::array<glm::vec4, 4> ViewProjection(const Camera& camera) {
  if (const std::string problem = CameraProblem(camera); !problem.empty()) throw std::invalid_argument("ViewProjection: " + problem);
  const AngleBasis b = AngleVectors(camera.angles);
  const double sx = 1.0 / std::tan(Radians(camera.fov_x_degrees) / 2);
  const double sy = sx * static_cast<double>(camera.width) / static_cast<double>(camera.height);
  const double n = camera.z_near, f = camera.z_far;
  const double a = f / (f - n), c = -n * f / (f - n);
  const glm::dvec3& o = camera.origin;
  const auto row = [](const glm::dvec3& axis, double w) { return glm::vec4(glm::dvec4(axis, w)); };
  return {row(sx * b.right, -sx * glm::dot(b.right, o)), row(sy * b.up, -sy * glm::dot(b.up, o)),
          row(a * b.forward, -a * glm::dot(b.forward, o) + c), row(b.forward, -glm::dot(b.forward, o))};
}

namespace {

// The entities CameraFromEntity would take for `name`: those of a camera class with that
// targetname, else the first of the class `name` names.
std::vector<const VmfEntity*> CameraEntitiesNamed(const VmfMap& map, std::string_view name) {
  std::vector<const VmfEntity*> found;
  for (const VmfEntity& e : map.entities)
    if (IsCameraClass(e.classname) && EqualsIgnoreCase(e.GetOr("targetname", ""), name)) found.push_back(&e);
  if (found.empty() && IsCameraClass(name))
    for (const VmfEntity& e : map.entities)
      if (EqualsIgnoreCase(e.classname, name)) {
        found.push_back(&e);
        break;
      }
  return found;
}

}  // namespace

bool HasCameraEntity(const VmfMap& map, std::string_view name) { return !CameraEntitiesNamed(map, name).empty(); }

std::optional<Camera> CameraFromEntity(const VmfMap& map, std::string_view name, Diagnostics& diagnostics) {
  const SourceLocation where{map.file, 0, 0};
  const std::vector<const VmfEntity*> found = CameraEntitiesNamed(map, name);
  if (found.empty()) {
    diagnostics.Error(where, "no camera entity named " + QuoteForMessage(name) + "; " + AvailableCameras(map));
    return std::nullopt;
  }
  const VmfEntity& e = *found.front();
  if (found.size() > 1)
    diagnostics.Warning(where, std::to_string(found.size()) + " camera entities are named " + QuoteForMessage(name) + "; using " +
                                   Describe(e));
  return CameraOf(map, e, diagnostics);
}

std::optional<DefaultCamera> DefaultCameraOf(const VmfMap& map, bool spawn_first, Diagnostics& diagnostics) {
  std::vector<std::string_view> order;
  if (!spawn_first) order.push_back("point_camera");
  order.insert(order.end(), kSpawnClassnames.begin(), kSpawnClassnames.end());
  if (spawn_first) order.push_back("point_camera");
  order.insert(order.end(), {"info_observer_point", "info_target"});
  for (const std::string_view cls : order)
    for (const VmfEntity& e : map.entities)
      if (EqualsIgnoreCase(e.classname, cls)) {
        auto camera = CameraOf(map, e, diagnostics);
        if (!camera) return std::nullopt;
        return DefaultCamera{*camera, Describe(e), e.classname, detail::ParseTripleKey(e.GetOr("origin", "")).value_or(camera->origin)};
      }
  diagnostics.Error({map.file, 0, 0}, "no camera: give --camera X,Y,Z or --camera-entity NAME (" + AvailableCameras(map) + ")");
  return std::nullopt;
}

std::optional<Camera> CameraOf(const VmfMap& map, const VmfEntity& e, Diagnostics& diagnostics) {
  const SourceLocation where{map.file, 0, 0};
  const std::string what = Describe(e) + ": ";
  Camera camera;
  const auto origin_text = e.Get("origin");
  const auto origin = origin_text ? detail::ParseTripleKey(*origin_text) : std::nullopt;
  if (!origin) {
    diagnostics.Error(where, what + (origin_text ? "\"origin\" " + QuoteForMessage(*origin_text) + " is not three numbers" : "has no \"origin\""));
    return std::nullopt;
  }
  camera.origin = *origin;
  if (IsSpawnClass(e.classname)) camera.origin.z += kPlayerEyeHeight;  // the player's eye (VEC_VIEW)
  if (const auto angles_text = e.Get("angles"); angles_text && !angles_text->empty()) {
    const auto angles = detail::ParseTripleKey(*angles_text);
    if (!angles) {
      diagnostics.Error(where, what + "\"angles\" " + QuoteForMessage(*angles_text) + " is not three numbers (pitch yaw roll)");
      return std::nullopt;
    }
    camera.angles = *angles;
  }
  if (EqualsIgnoreCase(e.classname, "point_camera") || EqualsIgnoreCase(e.classname, "info_observer_point")) {
    if (const auto fov_text = e.Get("fov"); fov_text && !fov_text->empty()) {
      const auto fov = ParseFiniteNumber(*fov_text);
      if (!fov || *fov < 0 || *fov >= 180) {
        diagnostics.Error(where, what + "\"FOV\" " + QuoteForMessage(*fov_text) + " is not a number in (0, 180)");
        return std::nullopt;
      }
      if (*fov > 0) camera.fov_x_degrees = *fov;  // 0 means the default, as info_observer_point's
    }
  }
  return camera;
}

std::optional<glm::dvec3> ParseCameraOrigin(std::string_view text, std::string& error) {
  if (auto v = ParseCommaTriple(text)) return v;
  error = "--camera " + QuoteForMessage(text) + " is not X,Y,Z (three numbers separated by commas)";
  return std::nullopt;
}

std::optional<glm::dvec3> ParseCameraAngles(std::string_view text, std::string& error) {
  if (auto v = ParseCommaTriple(text)) return v;
  error = "--angles " + QuoteForMessage(text) + " is not P,Y,R (pitch, yaw, roll in degrees, separated by commas)";
  return std::nullopt;
}

std::optional<double> ParseCameraFov(std::string_view text, std::string& error) {
  const auto fov = ParseFiniteNumber(text);
  if (fov && *fov > 0 && *fov < 180) return fov;
  error = "--fov " + QuoteForMessage(text) + " is not a horizontal field of view in degrees in (0, 180)";
  return std::nullopt;
}

}  // namespace p9
