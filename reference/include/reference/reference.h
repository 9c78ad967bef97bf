// The ray-traced reflection reference (issue 7): for every reflective pixel of a raster view, the
// reflected eye ray traced against the scene's real triangles (Embree), and the pixel's own cubemap
// looked up in the exact direction from its sample origin to the hit. The cubemap capture shaded
// that hit exactly as the lookup returns it, so the only difference left between a corrected
// raster reflection and this reference is the parallax approximation (plus cube resolution and
// filtering). docs/accuracy.md "Speed and accuracy" uses it.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/camera.h"
#include "engine/renderer.h"
#include "shaderapi/image.h"

namespace p9 {

// A cube environment as buildcubemaps writes it: a vertical strip of six square faces in
// D3DCUBEMAP_FACES order (+X -X +Y -Y +Z -Z), texels laid out by the D3D9/GL face table
// (docs/architecture.md "Conventions").
class CubeImage {
 public:
  // `strip` must be N wide and 6N high (N >= 1); otherwise nullopt and `error` says why.
  [[nodiscard]] static std::optional<CubeImage> FromStrip(Image strip, std::string* error = nullptr);
  // Reads a strip image file (OpenImageIO).
  [[nodiscard]] static std::optional<CubeImage> Read(const std::filesystem::path& path, std::string* error = nullptr);

  int Size() const { return size_; }
  // Texel (x, y) of `face`, RGB.
  glm::vec3 Texel(int face, int x, int y) const;
  // Bilinear lookup in direction `dir` (need not be unit length, must not be zero): the face and
  // face coordinates by the face table, texel centres at (i + 0.5) / N, clamped at the face edge.
  glm::vec3 Sample(const glm::dvec3& dir) const;
  // Nearest-texel lookup (which face and texel `dir` falls in).
  static void FaceTexel(const glm::dvec3& dir, int size, int& face, int& x, int& y);
  // The face (the major axis) and face coordinates s, t in [-1, 1] of `dir`, by the face table.
  static void FaceCoords(const glm::dvec3& dir, int& face, double& s, double& t);
  // The cube one mip level down: each texel the mean of a 2x2 block (sizes of 1 stay 1).
  CubeImage HalfSize() const;

 private:
  CubeImage(Image strip, int size) : strip_(std::move(strip)), size_(size) {}
  Image strip_;
  int size_ = 0;
};

// Embree 3 over a triangle soup (both faces hit: Embree's default without backface culling).
class RayTracer {
 public:
  explicit RayTracer(const std::vector<std::array<glm::vec3, 3>>& triangles);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Distance along `dir` (unit length) from `origin` to the first triangle with t in (t_near,
  // t_far), or nullopt when the ray escapes.
  std::optional<double> Intersect(const glm::dvec3& origin, const glm::dvec3& dir, double t_near = 0.0,
                                  double t_far = 1e30) const;
  std::size_t TriangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Each reflective pixel's exact reflected ray: its hit (or, when it escapes, the reflection
// direction), per pixel y * width + x; what the oracle (reference/oracle.h) looks up.
struct ReflectionHits {
  enum State : unsigned char { kNone = 0, kHit = 1, kEscaped = 2 };
  int width = 0, height = 0;
  std::vector<unsigned char> state;
  std::vector<glm::dvec3> point;  // kHit: the hit H; kEscaped: the reflection direction R
};

struct ReferenceView {
  Image reflection;       // the reference reflection (RGB, alpha 1) on reflective pixels, 0 elsewhere
  Image mask;             // 1 on reflective pixels (all channels), 0 elsewhere
  int reflective_pixels = 0;
  int escaped_rays = 0;   // reflective pixels whose ray hit nothing (looked up by the reflection direction)
  int unmatched_origin = 0;  // reflective pixels whose sample origin matches no cubemap (left 0)
  int reassigned = 0;     // hits the pixel's own sample cannot see, shaded from the nearest sample that can
  int unseen_hits = 0;    // hits no sample sees (shaded from the pixel's own, as if it did)
  std::string error;      // non-empty: the reference could not be made (a cubemap file unreadable)
  ReflectionHits hits;    // the rays traced
};

// Renders `camera`'s world position, normal and sample-origin buffers (every sample in its own
// mode, at the scene's current Blend(): the draw's sample at K = 1) and traces each reflective
// pixel's reflected ray: reflect(P - eye, N) from P, hit H, then the pixel's cubemap
// (CompiledDir()/cubemaps/<name>.exr) sampled bilinearly along H - origin (along the reflection
// itself when the ray escapes). The capture shaded H only if nothing lies between its origin and
// H: when something does (another room's wall, a prop), the nearest sample that sees H shades it
// instead (`reassigned`), so the reference is what is really at H, whichever sample a draw uses.
ReferenceView ReferenceReflection(Renderer& renderer, const Camera& camera);
// The same with a tracer built once for the scene (Triangles()) and cubemaps read once.
class ReferenceTracer {
 public:
  // Empty `error` on success. The cubemaps are read from `cube_dir` (default:
  // renderer.CompiledDir()/cubemaps): the same samples (files are named by origin) built at another
  // size, so a reference can be shaded from larger cubemaps than the raster view uses.
  explicit ReferenceTracer(Renderer& renderer, const std::filesystem::path& cube_dir = {});
  ~ReferenceTracer();
  const std::string& Error() const { return error_; }
  ReferenceView Trace(const Camera& camera);

 private:
  // Whether nothing lies between `origin` and `hit` (what a capture at `origin` shows there).
  bool Sees(const glm::dvec3& origin, const glm::dvec3& hit) const;
  // `own` when its origin sees `hit`, else the nearest sample that does (counted in `out`).
  int SampleThatSees(int own, const glm::dvec3& hit, ReferenceView& out) const;

  Renderer& renderer_;
  std::unique_ptr<RayTracer> tracer_;
  std::vector<std::optional<CubeImage>> cubes_;
  std::string error_;
};

// Error of a raster reflection (RenderOutput::kReflection) against the reference, over the mask's
// pixels: RGB with non-reflective pixels zeroed in both, compared with OpenImageIO's
// ImageBufAlgo::compare; RMSE is rescaled from all pixels to the reflective ones. PSNR has peak 1.
struct ReflectionError {
  double rmse = 0;
  double psnr_db = 0;   // 20 log10(1 / rmse); capped at 200 for an exact match
  double max_error = 0;
  int pixels = 0;       // reflective pixels compared
};
ReflectionError CompareReflection(const Image& raster, const Image& reference, const Image& mask);

// The heat map's scale: an error (largest channel of |raster - reference|) of 0 is black, rising
// linearly through red (full_scale / 3) and yellow (2 full_scale / 3) to white at full_scale and
// above. Pixels that reflect nothing are kErrorHeatNotReflective.
inline constexpr float kErrorHeatFullScale = 0.25f;
inline constexpr float kErrorHeatNotReflective = 0.08f;  // grey level
std::array<float, 3> ErrorHeatColour(float error, float full_scale = kErrorHeatFullScale);

// |raster - reference| over the mask as a heat map (ErrorHeatColour), non-reflective pixels dark grey.
Image ErrorHeatMap(const Image& raster, const Image& reference, const Image& mask, float full_scale = kErrorHeatFullScale);

}  // namespace p9
