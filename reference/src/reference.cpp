// The reference view: raster G-buffers, one Embree ray per reflective pixel, the pixel's own cubemap
// looked up along the exact direction from its sample origin to the hit.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "reference/reference.h"

namespace p9 {

ReferenceTracer::ReferenceTracer(Renderer& renderer, const std::filesystem::path& cube_dir) : renderer_(renderer) {
  tracer_ = std::make_unique<RayTracer>(renderer.GetScene().Triangles());
  const std::filesystem::path dir = cube_dir.empty() ? renderer.CompiledDir() / "cubemaps" : cube_dir;
  for (const LoadedCubemap& c : renderer.GetScene().Compiled().cubemaps) {
    std::string e;
    cubes_.push_back(CubeImage::Read(dir / (c.vpd.name + ".exr"), &e));
    if (!cubes_.back() && error_.empty()) error_ = e;
  }
}

ReferenceTracer::~ReferenceTracer() = default;

bool ReferenceTracer::Sees(const glm::dvec3& origin, const glm::dvec3& hit) const {
  const glm::dvec3 d = hit - origin;
  const double length = glm::length(d);
  // Half a unit short of the hit, so the hit's own triangle does not count as in the way.
  return length < 1.0 || !tracer_->Intersect(origin, d / length, 0.0, length - 0.5);
}

int ReferenceTracer::SampleThatSees(int own, const glm::dvec3& hit, ReferenceView& out) const {
  const auto& cubemaps = renderer_.GetScene().Compiled().cubemaps;
  if (Sees(glm::dvec3(cubemaps[static_cast<std::size_t>(own)].vpd.origin), hit)) return own;
  int nearest = -1;
  double nearest_distance = 0;
  for (std::size_t i = 0; i < cubemaps.size(); ++i) {
    const glm::dvec3 origin(cubemaps[i].vpd.origin);
    const double distance = glm::length(hit - origin);
    if (static_cast<int>(i) == own || !cubes_[i] || (nearest >= 0 && distance >= nearest_distance) || !Sees(origin, hit)) continue;
    nearest = static_cast<int>(i), nearest_distance = distance;
  }
  if (nearest < 0) {
    ++out.unseen_hits;
    return own;
  }
  ++out.reassigned;
  return nearest;
}

ReferenceView ReferenceTracer::Trace(const Camera& camera) {
  ReferenceView out;
  if (!error_.empty()) {
    out.error = error_;
    return out;
  }
  const Image position = renderer_.Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const Image normal = renderer_.Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldNormal).image;
  const Image origin = renderer_.Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
  const auto& cubemaps = renderer_.GetScene().Compiled().cubemaps;
  std::vector<glm::vec3> origins;
  for (const LoadedCubemap& c : cubemaps) origins.push_back(glm::vec3(c.vpd.origin));
  const glm::dvec3 eye = camera.origin;
  out.reflection = Image(camera.width, camera.height);
  out.mask = Image(camera.width, camera.height);
  ReflectionHits& hits = out.hits;
  hits.width = camera.width, hits.height = camera.height;
  hits.state.assign(static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height), ReflectionHits::kNone);
  hits.point.assign(hits.state.size(), glm::dvec3(0.0));
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f) continue;
      ++out.reflective_pixels;
      std::fill_n(out.mask.At(x, y), 4, 1.0f);
      // Which cubemap: the sample whose (float) origin the shader was given.
      const float* o = origin.At(x, y);
      const glm::vec3 sample_origin(o[0], o[1], o[2]);
      int best = -1;
      float best_distance = 0.5f;
      for (std::size_t i = 0; i < origins.size(); ++i) {
        const float distance = glm::length(origins[i] - sample_origin);
        if (distance < best_distance) best = static_cast<int>(i), best_distance = distance;
      }
      if (best < 0) {
        ++out.unmatched_origin;
        continue;
      }
      const glm::dvec3 P(p[0], p[1], p[2]);
      const float* n = normal.At(x, y);
      const glm::dvec3 N = glm::normalize(glm::dvec3(n[0], n[1], n[2]));
      const glm::dvec3 R = glm::normalize(glm::reflect(P - eye, N));
      // Start just off the surface so the ray does not hit the pixel's own triangle.
      const glm::dvec3 start = P + N * 0.01;
      const std::optional<double> t = tracer_->Intersect(start, R, 0.01);
      glm::dvec3 direction = R;
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x);
      hits.state[at] = t ? ReflectionHits::kHit : ReflectionHits::kEscaped;
      hits.point[at] = t ? start + R * *t : R;
      if (t) {
        const glm::dvec3 hit = start + R * *t;
        best = SampleThatSees(best, hit, out);
        direction = hit - glm::dvec3(cubemaps[static_cast<std::size_t>(best)].vpd.origin);
        if (glm::length(direction) < 1e-6) direction = R;
      } else {
        ++out.escaped_rays;
      }
      const glm::vec3 c = cubes_[static_cast<std::size_t>(best)]->Sample(direction);
      float* r = out.reflection.At(x, y);
      r[0] = c.r, r[1] = c.g, r[2] = c.b, r[3] = 1.0f;
    }
  }
  return out;
}

ReferenceView ReferenceReflection(Renderer& renderer, const Camera& camera) {
  ReferenceTracer tracer(renderer);
  return tracer.Trace(camera);
}

namespace {

// RGB of `image` where the mask is set, zero elsewhere, as a 3-channel float ImageBuf.
OIIO::ImageBuf MaskedRgb(const Image& image, const Image& mask) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  std::vector<float> rgb(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3, 0.0f);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (mask.At(x, y)[0] > 0.5f)
        for (std::size_t c = 0; c < 3; ++c)
          rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 3 + c] = image.At(x, y)[c];
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, rgb.data());
  return buf;
}

}  // namespace

ReflectionError CompareReflection(const Image& raster, const Image& reference, const Image& mask) {
  ReflectionError e;
  if (raster.width != reference.width || raster.height != reference.height || mask.width != raster.width || mask.height != raster.height)
    return e;
  for (std::size_t i = 0; i < mask.pixels.size(); i += 4)
    if (mask.pixels[i] > 0.5f) ++e.pixels;
  if (e.pixels == 0) return e;
  const auto result = OIIO::ImageBufAlgo::compare(MaskedRgb(raster, mask), MaskedRgb(reference, mask), 1e30f, 1e30f);
  // compare's RMS is over every pixel; the zeroed ones add nothing to the sum of squares.
  const double all = static_cast<double>(raster.width) * static_cast<double>(raster.height);
  e.rmse = result.rms_error * std::sqrt(all / e.pixels);
  e.max_error = result.maxerror;
  e.psnr_db = e.rmse > 1e-10 ? 20.0 * std::log10(1.0 / e.rmse) : 200.0;
  return e;
}

std::array<float, 3> ErrorHeatColour(float error, float full_scale) {
  const float v = std::clamp(error / full_scale, 0.0f, 1.0f) * 3.0f;  // 0..1 red, 1..2 yellow, 2..3 white
  return {std::min(v, 1.0f), std::clamp(v - 1.0f, 0.0f, 1.0f), std::clamp(v - 2.0f, 0.0f, 1.0f)};
}

Image ErrorHeatMap(const Image& raster, const Image& reference, const Image& mask, float full_scale) {
  Image out(raster.width, raster.height);
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      float* o = out.At(x, y);
      o[3] = 1.0f;
      if (mask.At(x, y)[0] < 0.5f) {
        o[0] = o[1] = o[2] = kErrorHeatNotReflective;
        continue;
      }
      float d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(raster.At(x, y)[c] - reference.At(x, y)[c]));
      const std::array<float, 3> colour = ErrorHeatColour(d, full_scale);
      std::copy(colour.begin(), colour.end(), o);
    }
  }
  return out;
}

}  // namespace p9
