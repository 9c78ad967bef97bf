// The oracle (issue 27): the best any parallax correction can do with a view's cubemaps. For every
// reflective pixel, the exact reflected hit H (ReferenceTracer's ray), looked up in the pixel's own
// sample cube along H - origin, as the shader samples it: the cube's box-filtered mip chain (the
// engine's BitsFromImages), trilinear, at the level a 2x2 pixel quad's direction derivatives give
// (GL 4.6 section 8.14, cube maps: rho from the face coordinates' derivatives). Its error against
// the reference is the capture floor; docs/accuracy.md, "The oracle".
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/reference.h"

namespace p9 {

// A cube and its mips (each level the 2x2 box average of the one above, as the engine builds
// them for a loaded EXR).
class CubeMips {
 public:
  explicit CubeMips(const CubeImage& top);
  int Levels() const { return static_cast<int>(levels_.size()); }
  // Trilinear: bilinear in the two levels around `lod` (clamped to [0, Levels() - 1]), mixed.
  glm::vec3 Sample(const glm::dvec3& dir, double lod) const;
  // The level the GPU picks for a pixel whose direction is `dir` and whose quad neighbours along
  // x and y are `dx` and `dy` (directions): log2 of the larger face-coordinate step in texels.
  double Lod(const glm::dvec3& dir, const glm::dvec3& dx, const glm::dvec3& dy) const;

 private:
  std::vector<CubeImage> levels_;
};

// Each sample's cube read from `dir`/<name>.exr, in the scene's sample order; nullopt entries
// (and `error`) for unreadable files.
std::vector<std::optional<CubeMips>> ReadCubeMips(Renderer& renderer, const std::filesystem::path& dir, std::string& error);

struct OracleView {
  Image reflection;                     // on the hits' reflective pixels (alpha 1), 0 elsewhere
  std::vector<glm::dvec3> directions;   // per pixel (y * width + x): the lookup direction, 0 off the mask
  std::vector<float> lods;              // per pixel: the mip level sampled
  int unmatched_origin = 0;             // reflective pixels whose sample origin is no sample's
};

// The oracle of `hits` (ReferenceView::hits) with `cubes`: each pixel's sample is the one whose
// origin is within half a unit of `sample_origin`'s pixel (a RenderOutput::kSampleOrigin render).
OracleView OracleReflection(const ReflectionHits& hits, const Image& sample_origin, const std::vector<glm::vec3>& origins,
                            const std::vector<std::optional<CubeMips>>& cubes);

}  // namespace p9
