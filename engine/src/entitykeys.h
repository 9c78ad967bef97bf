// Entity key values shared by the engine's entity readers (camera, props): "x y z" triples.
#pragma once

#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "vmf/vmf.h"

namespace p9::detail {

// Three finite numbers separated by whitespace ("origin", "angles"), or nullopt.
[[nodiscard]] inline std::optional<glm::dvec3> ParseTripleKey(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string x, y, z, extra;
  in >> x >> y >> z;
  const auto vx = ParseFiniteNumber(x), vy = ParseFiniteNumber(y), vz = ParseFiniteNumber(z);
  if (!vx || !vy || !vz || (in >> extra)) return std::nullopt;
  return glm::dvec3(*vx, *vy, *vz);
}

}  // namespace p9::detail
