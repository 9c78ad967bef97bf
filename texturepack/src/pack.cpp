#include "texturepack/pack.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <glm/geometric.hpp>

#include "mathlib/parallax.h"

#include <Imath/half.h>

#include "text.h"

namespace p9 {
namespace {

using texturepack_detail::Cat;

// The largest finite value of each storage precision; larger values would be stored as infinity.
double StorageMax(GeometryPrecision precision) {
  return precision == GeometryPrecision::kRGBA16F ? 65504.0 : static_cast<double>(std::numeric_limits<float>::max());
}

int ItemCount(const GeometryRowInput& row) {
  return static_cast<int>(row.kind == GeometryKind::kConvexPlanes ? row.planes.size() : row.triangles.size());
}

int TexelsPerItem(GeometryKind kind) {
  return kind == GeometryKind::kConvexPlanes ? kGeometryTexelsPerPlane : kGeometryTexelsPerTriangle;
}

bool Finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string Format(const glm::dvec3& v) { return Cat("(", v.x, ", ", v.y, ", ", v.z, ")"); }

// Checks the world-space input of one row; appends "row R: ..." messages.
void CheckInput(int r, const GeometryRowInput& row, const GeometryLimits& limits, std::vector<std::string>& errors) {
  const std::string where = Cat("row ", r);
  if (!Finite(row.origin)) errors.push_back(Cat(where, ": sample origin is not finite ", Format(row.origin)));
  if (row.flags > limits.max_flags)
    errors.push_back(Cat(where, ": flags ", row.flags, " exceed ", limits.max_flags, " (the header stores them as a half-exact integer)"));
  if (row.kind == GeometryKind::kConvexPlanes) {
    if (!row.triangles.empty()) errors.push_back(Cat(where, ": a convex-planes row has ", row.triangles.size(), " triangles"));
    if (ItemCount(row) > limits.max_planes_per_row)
      errors.push_back(Cat(where, ": ", ItemCount(row), " planes; at most ", limits.max_planes_per_row, " per row (one ps_3_0 loop)"));
    for (std::size_t i = 0; i < row.planes.size(); ++i) {
      const glm::dvec4& p = row.planes[i];
      if (!Finite(glm::dvec3(p)) || !std::isfinite(p.w))
        errors.push_back(Cat(where, ": plane ", i, ": value is not finite (", p.x, ", ", p.y, ", ", p.z, ", ", p.w, ")"));
      else if (glm::length(glm::dvec3(p)) < 1e-12)
        errors.push_back(Cat(where, ": plane ", i, ": normal is zero"));
    }
  } else {
    if (!row.planes.empty()) errors.push_back(Cat(where, ": a concave-triangles row has ", row.planes.size(), " planes"));
    if (ItemCount(row) > limits.max_triangles_per_row)
      errors.push_back(Cat(where, ": ", ItemCount(row), " triangles; at most ", limits.max_triangles_per_row, " per row"));
    for (std::size_t i = 0; i < row.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (!Finite(row.triangles[i][static_cast<std::size_t>(k)]))
          errors.push_back(Cat(where, ": triangle ", i, " vertex ", k, ": not finite ", Format(row.triangles[i][static_cast<std::size_t>(k)])));
  }
}

// Storage overflows to infinity: refuse values it cannot hold, naming the first one per row.
// `edges`: the row's RelativeEdges (computed once by the caller: O(planes^3)).
void CheckStorageRange(int r, const GeometryRowInput& row, std::span<const std::array<glm::dvec3, 2>> edges, GeometryPrecision precision,
                       std::vector<std::string>& errors) {
  const double max = StorageMax(precision);
  auto check = [&](double value, const std::string& what) {
    if (!(std::abs(value) <= max)) {
      errors.push_back(Cat("row ", r, ": ", what, ": ", value, " relative to the sample origin does not fit ", GeometryPrecisionName(precision),
                           " (|x| <= ", max, ")"));
      return false;
    }
    return true;
  };
  if (row.kind == GeometryKind::kConvexPlanes) {
    const auto planes = RelativePlanes(row);
    for (std::size_t i = 0; i < planes.size(); ++i)
      if (!check(planes[i].w, Cat("plane ", i, " distance"))) return;
    // An open volume's edges run to the extent cube, which a half texture may not hold.
    for (std::size_t e = 0; e < edges.size(); ++e)
      for (int k = 0; k < 2; ++k)
        for (int c = 0; c < 3; ++c)
          if (!check(edges[e][static_cast<std::size_t>(k)][c], Cat("edge ", e, " end ", k))) return;
  } else {
    const auto triangles = RelativeTriangles(row);
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c)
          if (!check(triangles[i][static_cast<std::size_t>(k)][c], Cat("triangle ", i, " vertex ", k))) return;
  }
}

void Store(float* texel, const glm::dvec4& value, GeometryPrecision precision) {
  for (int c = 0; c < 4; ++c) texel[c] = RoundToPrecision(value[c], precision);
}

}  // namespace

std::vector<glm::dvec4> RelativePlanes(const GeometryRowInput& row) {
  std::vector<glm::dvec4> out;
  out.reserve(row.planes.size());
  for (const glm::dvec4& p : row.planes) {
    const glm::dvec3 n(p);
    const double length = glm::length(n);
    // dot(n, o + q) = d  <=>  dot(n, q) = d - dot(n, o): the subtraction happens here in double,
    // before any rounding, so the stored distance is small and exact for a plane near its sample.
    out.emplace_back(n / length, (p.w - glm::dot(n, row.origin)) / length);
  }
  return out;
}

std::vector<std::array<glm::dvec3, 2>> RelativeEdges(const GeometryRowInput& row, std::optional<GeometryPrecision> stored) {
  std::vector<glm::dvec4> planes = RelativePlanes(row);
  if (stored)
    for (glm::dvec4& p : planes)
      for (int c = 0; c < 4; ++c) p[c] = static_cast<double>(RoundToPrecision(p[c], *stored));
  return ConvexEdges(planes);
}

std::vector<std::array<glm::dvec3, 3>> RelativeTriangles(const GeometryRowInput& row) {
  std::vector<std::array<glm::dvec3, 3>> out;
  out.reserve(row.triangles.size());
  for (const auto& t : row.triangles) out.push_back({t[0] - row.origin, t[1] - row.origin, t[2] - row.origin});
  return out;
}

float RoundToPrecision(double value, GeometryPrecision precision) {
  const float as_float = static_cast<float>(value);
  switch (precision) {
    case GeometryPrecision::kRGBA32F: return as_float;
    // Through float, as a float image uploaded to a half texture is converted.
    case GeometryPrecision::kRGBA16F: return static_cast<float>(Imath::half(as_float));
  }
  return as_float;
}

GeometryPackResult PackGeometry(std::span<const GeometryRowInput> rows, const GeometryPackOptions& options) {
  GeometryPackResult result;
  const GeometryLimits& limits = options.limits;
  if (rows.empty()) result.errors.push_back("no rows: a geometry texture needs at least one");
  if (std::ssize(rows) > limits.max_rows)
    result.errors.push_back(Cat(rows.size(), " rows; at most ", limits.max_rows, " (one per cubemap sample)"));

  int width = std::max(1, options.min_width);
  std::vector<std::vector<std::array<glm::dvec3, 2>>> edges(rows.size());  // per convex row, stored after its planes
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const GeometryRowInput& row = rows[r];
    GeometryRowLayout layout;
    layout.kind = row.kind;
    layout.count = ItemCount(row);
    const std::size_t before = result.errors.size();
    CheckInput(static_cast<int>(r), row, limits, result.errors);
    if (result.errors.size() == before && row.kind == GeometryKind::kConvexPlanes) edges[r] = RelativeEdges(row, options.precision);
    if (result.errors.size() == before) CheckStorageRange(static_cast<int>(r), row, edges[r], options.precision, result.errors);
    layout.edges = static_cast<int>(edges[r].size());
    layout.texel_count = 1 + layout.count * TexelsPerItem(row.kind) + layout.edges * kGeometryTexelsPerEdge;
    result.layout.push_back(layout);
    width = std::max(width, layout.texel_count);
  }
  if (width > limits.max_width)
    result.errors.push_back(Cat("texture width ", width, " texels exceeds ", limits.max_width, " (the widest row needs it)"));
  if (!result.errors.empty()) return result;

  GeometryTexture texture;
  texture.width = width;
  texture.rows = static_cast<int>(rows.size());
  texture.precision = options.precision;
  texture.texels.assign(static_cast<std::size_t>(width) * rows.size() * 4, 0.0f);
  for (int r = 0; r < texture.rows; ++r) {
    const GeometryRowInput& row = rows[static_cast<std::size_t>(r)];
    const GeometryRowLayout& layout = result.layout[static_cast<std::size_t>(r)];
    Store(texture.Texel(r, P9_GEOMETRY_HEADER_TEXEL),
          glm::dvec4(layout.count, static_cast<int>(row.kind), static_cast<double>(row.flags), layout.edges), options.precision);
    if (row.kind == GeometryKind::kConvexPlanes) {
      const auto planes = RelativePlanes(row);
      for (int i = 0; i < layout.count; ++i) Store(texture.Texel(r, P9_GEOMETRY_PLANE_TEXEL(i)), planes[static_cast<std::size_t>(i)], options.precision);
      const auto& row_edges = edges[static_cast<std::size_t>(r)];
      for (int e = 0; e < layout.edges; ++e)
        for (int k = 0; k < 2; ++k)
          Store(texture.Texel(r, P9_GEOMETRY_EDGE_TEXEL(layout.count, e, k)),
                glm::dvec4(row_edges[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)], 0.0), options.precision);
    } else {
      const auto triangles = RelativeTriangles(row);
      for (int i = 0; i < layout.count; ++i)
        for (int k = 0; k < 3; ++k)
          Store(texture.Texel(r, P9_GEOMETRY_TRIANGLE_TEXEL(i, k)), glm::dvec4(triangles[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)], 0.0),
                options.precision);
    }
  }
  result.texture = std::move(texture);
  return result;
}

std::string_view GeometryPrecisionName(GeometryPrecision precision) {
  switch (precision) {
    case GeometryPrecision::kRGBA32F: return "rgba32f";
    case GeometryPrecision::kRGBA16F: return "rgba16f";
  }
  return "unknown";
}

}  // namespace p9
