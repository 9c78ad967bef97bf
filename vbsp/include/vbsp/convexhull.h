// The convex hull of a point set as planes, for the convex proxy of a concave parallax volume
// (several brushes): the smallest convex volume the convex shader can correct against.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vbsp/winding.h"

namespace p9 {

struct ConvexHullResult {
  std::vector<Plane> planes;  // outward normals, coplanar facets merged (one plane per face)
  std::string error;          // why there is no hull (fewer than 4 points, flat input); empty on success
};

// Qhull's (libqhull_r) 3-d hull with its default coplanar-facet merging, so a box of any number
// of points gives 6 planes. Points exactly on the hull lie on a plane within qhull's roundoff.
[[nodiscard]] ConvexHullResult ConvexHullPlanes(const std::vector<glm::dvec3>& points);

}  // namespace p9
