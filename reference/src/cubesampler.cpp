// The CPU cube lookup: the D3D9/GL face table (docs/architecture.md "Conventions"), bilinear within
// a face.
#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>

#include "reference/reference.h"

namespace p9 {

void CubeImage::FaceCoords(const glm::dvec3& d, int& face, double& s, double& t) {
  const glm::dvec3 a = glm::abs(d);
  double sc = 0, tc = 0, ma = 0;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0 ? 0 : 1, ma = a.x, sc = d.x > 0 ? -d.z : d.z, tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y > 0 ? 2 : 3, ma = a.y, sc = d.x, tc = d.y > 0 ? d.z : -d.z;
  } else {
    face = d.z > 0 ? 4 : 5, ma = a.z, sc = d.z > 0 ? d.x : -d.x, tc = -d.y;
  }
  s = sc / ma;
  t = tc / ma;
}

CubeImage CubeImage::HalfSize() const {
  const int n = std::max(1, size_ / 2);
  Image strip(n, 6 * n);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int x0 = std::min(2 * x, size_ - 1), x1 = std::min(2 * x + 1, size_ - 1);
        const int y0 = std::min(2 * y, size_ - 1), y1 = std::min(2 * y + 1, size_ - 1);
        const glm::vec3 c = 0.25f * (Texel(face, x0, y0) + Texel(face, x1, y0) + Texel(face, x0, y1) + Texel(face, x1, y1));
        float* p = strip.At(x, face * n + y);
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
      }
  return CubeImage(std::move(strip), n);
}

std::optional<CubeImage> CubeImage::FromStrip(Image strip, std::string* error) {
  const int n = strip.width;
  if (n < 1 || strip.height != 6 * n ||
      strip.pixels.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(strip.height) * 4) {
    if (error != nullptr)
      *error = "a cube strip must be N wide and 6N high, this image is " + std::to_string(strip.width) + "x" + std::to_string(strip.height);
    return std::nullopt;
  }
  return CubeImage(std::move(strip), n);
}

std::optional<CubeImage> CubeImage::Read(const std::filesystem::path& path, std::string* error) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    if (error != nullptr) *error = "cannot read " + path.string() + ": " + OIIO::geterror();
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = in->spec();
  Image strip(spec.width, spec.height);
  std::vector<float> data(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                          static_cast<std::size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data())) {
    if (error != nullptr) *error = "cannot read " + path.string() + ": " + in->geterror();
    return std::nullopt;
  }
  const std::size_t channels = static_cast<std::size_t>(spec.nchannels);
  for (std::size_t i = 0; i < strip.pixels.size() / 4; ++i)
    for (std::size_t c = 0; c < 4; ++c) strip.pixels[i * 4 + c] = c < channels ? data[i * channels + c] : (c == 3 ? 1.0f : 0.0f);
  std::string why;
  auto cube = FromStrip(std::move(strip), &why);
  if (!cube && error != nullptr) *error = path.string() + ": " + why;
  return cube;
}

glm::vec3 CubeImage::Texel(int face, int x, int y) const {
  const float* p = strip_.At(x, face * size_ + y);
  return {p[0], p[1], p[2]};
}

void CubeImage::FaceTexel(const glm::dvec3& dir, int size, int& face, int& x, int& y) {
  double s = 0, t = 0;
  FaceCoords(dir, face, s, t);
  x = std::clamp(static_cast<int>((s + 1) * 0.5 * size), 0, size - 1);
  y = std::clamp(static_cast<int>((t + 1) * 0.5 * size), 0, size - 1);
}

glm::vec3 CubeImage::Sample(const glm::dvec3& dir) const {
  int face = 0;
  double s = 0, t = 0;
  FaceCoords(dir, face, s, t);
  const double u = (s + 1) * 0.5 * size_ - 0.5, v = (t + 1) * 0.5 * size_ - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const float au = static_cast<float>(u - fu), av = static_cast<float>(v - fv);
  const int x0 = std::clamp(static_cast<int>(fu), 0, size_ - 1), x1 = std::clamp(static_cast<int>(fu) + 1, 0, size_ - 1);
  const int y0 = std::clamp(static_cast<int>(fv), 0, size_ - 1), y1 = std::clamp(static_cast<int>(fv) + 1, 0, size_ - 1);
  const glm::vec3 top = Texel(face, x0, y0) * (1 - au) + Texel(face, x1, y0) * au;
  const glm::vec3 bottom = Texel(face, x0, y1) * (1 - au) + Texel(face, x1, y1) * au;
  return top * (1 - av) + bottom * av;
}

}  // namespace p9
