// Parallax-corrected cubemap lookups in double precision: the CPU reference of the shader
// functions in stdshaders/shaders/common/parallax_correct.inc (same algorithm, same clamp, fade
// and guards, in double), the exact ray/volume intersections the tests use as ground truth, and
// the dissertation's convex prototype, kept for contrast. Math and figures: docs/parallax.md.
//
// "The dissertation" is C. Morris, "Implementing Advanced Rendering Techniques in Valve's Source
// Engine: implementing enhanced specular reflections for Portal: Outside Influence" (2018).
//
// Conventions (as the shaders'): `position` is the shaded point, `reflection` the world
// reflection vector (any length; zero gives a zero direction), `origin` the cubemap sample origin.
// A correction returns the lookup direction (hit point - origin, not normalised) and the edge fade.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace p9 {

// Constants shared with parallax_correct.inc (P9_PARALLAX_*).
inline constexpr double kParallaxEpsilon = 1.0e-8;       // smallest |denominator| (parallel ray)
inline constexpr double kParallaxParallel = 1.0e-6;      // convex: |dot(n, r)| below this is parallel (P9_PARALLAX_PARALLEL)
inline constexpr double kParallaxFar = 1.0e8;            // distance along the ray when nothing is hit
inline constexpr double kParallaxFadeDistance = 8.0;     // default fade distance outside a volume
// Convex clamp: the projection onto the most violated plane is the nearest point when it is
// outside no plane by more than this times (1 + |q|_1), q the point being clamped
// (P9_PARALLAX_FACE_TOLERANCE).
inline constexpr double kParallaxFaceTolerance = 4.0e-7;
// Concave: a triangle whose plane the ray meets at a sine below this is parallel to it
// (P9_PARALLAX_IN_PLANE); such a triangle never stops the ray.
inline constexpr double kParallaxInPlane = 1.0e-5;

struct ParallaxResult {
  glm::dvec3 direction{0.0};  // the cubemap lookup direction: hit - origin
  double fade = 1.0;          // 1 inside the volume, 0 at the fade distance outside and beyond
};

// Box as Mapbase's $envmapparallaxobb1..3 (pixel c22..c24): u_i = dot(rows[i], (p, 1)) maps the box
// onto the unit box [0,1]^3. Rows must be orthogonal (a box, not a parallelepiped).
using ObbRows = std::array<glm::dvec4, 3>;
// A plane as texturepack stores it: (unit normal out of the volume, distance from the sample
// origin), dot(n, p - origin) = w on the plane.
using RelativePlane = glm::dvec4;
// A triangle's vertices relative to the sample origin (texturepack's concave rows).
using RelativeTriangle = std::array<glm::dvec3, 3>;
// An edge of a convex volume: its two end points relative to the sample origin (texturepack's
// convex rows store them after the planes).
using RelativeEdge = std::array<glm::dvec3, 2>;

// The fade for a point `outside` units outside the volume: clamp(1 - outside / distance, 0, 1)
// (dissertation, "Accounting for Volume Edges": "faded to black over a short distance").
double ParallaxFade(double outside, double fade_distance);

// Mode none: the reflection vector (infinite parallax; dissertation, "Cubemaps").
ParallaxResult CorrectNone(glm::dvec3 reflection);

// Mode sphere: the sphere of `radius` around the origin. The position is clamped onto the
// sphere when outside; the far root of |q + t r| = radius is taken in its stable form.
ParallaxResult CorrectSphere(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, double radius,
                             double fade_distance = kParallaxFadeDistance);

// Mode aabb: the world box [box_min, box_max] (dissertation, the Czuba/Lagarde AABB listing:
// per axis the far slab, the nearest of the three), clamped and with parallel axes guarded.
ParallaxResult CorrectAabb(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, glm::dvec3 box_min,
                           glm::dvec3 box_max, double fade_distance = kParallaxFadeDistance);

// Mode obb: the box of `rows` (dissertation, "Implementing Parallax Correction with Object-Aligned
// Bounding Boxes — In the Shader": unit box 0..1; the ray starts at the shaded point, not at the
// cubemap position as that listing's first line has it).
ParallaxResult CorrectObb(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, const ObbRows& rows,
                          double fade_distance = kParallaxFadeDistance);

// The edges of the convex volume bounded by `planes` (relative planes, outward unit normals):
// for each pair of non-parallel planes, their line clipped by every other plane, kept when a
// segment of positive length is left. A closed volume of F faces has at most 3F - 6 of them. An
// open volume's edges stop at `extent` units from the origin on each axis (the default: twice
// Source's map half-size, so every point of a map is nearer to them than their cut ends, and
// their ends stay exact in float and finite in half).
inline constexpr double kParallaxEdgeExtent = 32768.0;
std::vector<RelativeEdge> ConvexEdges(std::span<const RelativePlane> planes, double extent = kParallaxEdgeExtent);

// The nearest point of the convex volume (`planes`, and its `edges` from ConvexEdges) to `q`
// (relative to the origin), and its distance (0 inside). Exact: a point whose nearest point lies
// inside a face is farther outside that face's plane than outside any other (so the face is the
// most violated plane, and its projection is inside the volume); otherwise the nearest point is
// on an edge or a corner, and the nearest point over the edge segments is it.
struct ConvexClamp {
  glm::dvec3 point{0.0};
  double outside = 0.0;
};
ConvexClamp ClampToConvex(glm::dvec3 q, std::span<const RelativePlane> planes, std::span<const RelativeEdge> edges);

// Mode convex: the nearest EXIT plane (dot(n, r) > 0) from the position clamped to the nearest
// point of the volume (ClampToConvex; dissertation, "Convex and Concave Geometry", with the plane
// choice fixed). `planes` and `edges` relative to the origin.
ParallaxResult CorrectConvex(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, std::span<const RelativePlane> planes,
                             std::span<const RelativeEdge> edges, double fade_distance = kParallaxFadeDistance);

// Mode concave: the position clamped to the nearest point of the volume's convex hull
// (`hull_planes`, `hull_edges`; none: not clamped, fade 1), then the nearest hit at
// t > tmin = 1e-3 + 1e-5·|qc|_1 among `triangles` (relative to the origin), Moller-Trumbore with
// edge-inclusive barycentrics, skipping triangles the ray runs along (kParallaxInPlane); no hit:
// a far point along the ray. The fade is the hull's: a point in a notch of the volume (inside the
// hull) keeps full strength.
ParallaxResult CorrectConcave(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin, std::span<const RelativeTriangle> triangles,
                              std::span<const RelativePlane> hull_planes = {}, std::span<const RelativeEdge> hull_edges = {},
                              double fade_distance = kParallaxFadeDistance);

// The dissertation's convex prototype ("Convex and Concave Geometry" listing), line for line:
// a plane is intersected when dot(ray, normal) >= 1e-7 (IntersectRayPlane), at s = dot(n, n·d -
// position) / dot(ray, n) — s may be NEGATIVE — and the hit nearest to the position by
// length(hit - position), i.e. |s|, wins; with no hit the "intersection" stays (0,0,0). So a
// plane BEHIND the point (s < 0) beats the real exit whenever it is nearer: any point outside a
// plane the ray moves along, and, if the planes' normals point into the volume, every point (the
// facing test then keeps only entry planes, all behind it). Planes here are in the same space as
// `position` (pass world planes and positions, or both relative to the origin). Contrast only.
ParallaxResult CorrectConvexPrototype(glm::dvec3 position, glm::dvec3 reflection, glm::dvec3 origin,
                                      std::span<const glm::dvec4> planes);

// ---- Exact intersections (ground truth) ----

// The part of the line start + t·dir (t any sign) inside a volume, [enter, exit]; nullopt when
// the line misses it. Computed analytically in double without epsilons: a direction parallel to a
// face is inside or outside that slab for every t.
struct RayInterval {
  double enter = 0.0;
  double exit = 0.0;
};

// Convex volume of outward planes (n, d) with dot(n, p) = d on the plane (Cyrus–Beck clipping).
std::optional<RayInterval> IntersectLineConvex(glm::dvec3 start, glm::dvec3 dir, std::span<const glm::dvec4> planes);
// Box of world->unit rows (slabs 0 <= u_i <= 1).
std::optional<RayInterval> IntersectLineObb(glm::dvec3 start, glm::dvec3 dir, const ObbRows& rows);
// Sphere of `radius` around `center` (both roots of the quadratic).
std::optional<RayInterval> IntersectLineSphere(glm::dvec3 start, glm::dvec3 dir, glm::dvec3 center, double radius);
// Nearest t > tmin where the ray hits a triangle (edges inclusive, exact barycentrics).
std::optional<double> IntersectRayTriangles(glm::dvec3 start, glm::dvec3 dir, std::span<const RelativeTriangle> triangles,
                                            double tmin);

// The six outward planes (world (n, d)) of the box [lo, hi]; the rows of the same box as an OBB.
std::array<glm::dvec4, 6> BoxPlanes(glm::dvec3 lo, glm::dvec3 hi);
ObbRows BoxRows(glm::dvec3 lo, glm::dvec3 hi);
// World planes (n, d) → relative planes (unit n, d - n·origin), as texturepack packs them.
RelativePlane ToRelativePlane(glm::dvec4 world_plane, glm::dvec3 origin);

// The angle in radians between two directions (0 when either is zero), accurate near 0 and pi
// (atan2 of |a×b| and a·b).
double AngleBetween(glm::dvec3 a, glm::dvec3 b);

}  // namespace p9
