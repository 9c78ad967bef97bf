#include "imagefiles.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace p9 {
namespace {

// Images are held as RGBA float (16 bytes a texel): 2^27 texels is 2 GiB, enough for a 4096-texel
// cube as a 4096 x 24576 strip, and the check comes before anything is allocated, so a 70-byte
// header claiming 16384 x 98304 is refused rather than thrown as std::bad_alloc.
constexpr std::size_t kMaxImageTexels = std::size_t{1} << 27;

}  // namespace

std::string ReadImage(const std::string& path, ImageFile& out) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) return path + ": " + OIIO::geterror();
  const OIIO::ImageSpec& spec = input->spec();
  const int channels = std::min(spec.nchannels, 4);  // RGBA; further channels are not read
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384 * 6 || channels < 1)
    return path + ": bad image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height);
  const std::size_t texels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  if (texels > kMaxImageTexels)
    return path + ": image " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " is too large to load (over " +
           std::to_string(kMaxImageTexels) + " texels)";
  std::vector<float> raw(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data())) return path + ": " + input->geterror();
  out.image = Image(spec.width, spec.height);
  const auto n = static_cast<std::size_t>(channels);
  for (std::size_t i = 0; i < static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height); ++i) {
    const float* src = &raw[i * n];
    float* dst = &out.image.pixels[i * 4];
    const bool grey = channels <= 2;
    dst[0] = src[0];
    dst[1] = grey ? src[0] : src[1];
    dst[2] = grey ? src[0] : src[2];
    dst[3] = channels == 2 ? src[1] : channels >= 4 ? src[3] : 1.0f;
  }
  out.is_float = spec.format.is_floating_point();
  out.envmap = spec.get_string_attribute("textureformat");
  return "";
}

std::string WriteImage(const std::string& path, const Image& image) {
  auto output = OIIO::ImageOutput::create(path);
  if (!output) return path + ": " + OIIO::geterror();
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  const bool is_float = ext == "exr" || ext == "hdr";
  const int channels = ext == "hdr" || ext == "jpg" || ext == "jpeg" ? 3 : 4;  // formats without alpha
  std::vector<float> pixels;
  pixels.reserve(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    if (i % 4 < static_cast<std::size_t>(channels)) pixels.push_back(image.pixels[i]);
  OIIO::ImageSpec spec(image.width, image.height, channels, is_float ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (!output->open(path, spec)) return path + ": " + output->geterror();
  if (!output->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !output->close()) return path + ": " + output->geterror();
  return "";
}

std::array<float, 3> CubeTexelDirection(int face, int x, int y, int size) {
  const float s = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(size) - 1.0f;
  const float t = 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(size) - 1.0f;
  switch (face) {
    case 0: return {1, -t, -s};
    case 1: return {-1, -t, s};
    case 2: return {s, 1, t};
    case 3: return {s, -1, -t};
    case 4: return {s, -t, 1};
    default: return {-s, -t, -1};
  }
}

namespace {

void SampleBilinear(const Image& image, float u, float v, float* rgba) {
  const float fx = u * static_cast<float>(image.width) - 0.5f, fy = v * static_cast<float>(image.height) - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  const auto texel = [&](int x, int y) {
    x = ((x % image.width) + image.width) % image.width;  // longitude wraps
    y = std::clamp(y, 0, image.height - 1);
    return image.At(x, y);
  };
  for (int c = 0; c < 4; ++c) {
    const float top = texel(x0, y0)[c] * (1 - ax) + texel(x0 + 1, y0)[c] * ax;
    const float bottom = texel(x0, y0 + 1)[c] * (1 - ax) + texel(x0 + 1, y0 + 1)[c] * ax;
    rgba[c] = top * (1 - ay) + bottom * ay;
  }
}

}  // namespace

CubeFaces CubeFromLatLong(const Image& latlong, int face_size) {
  CubeFaces faces;
  constexpr float kPi = std::numbers::pi_v<float>;
  for (int face = 0; face < 6; ++face) {
    faces[static_cast<std::size_t>(face)] = Image(face_size, face_size);
    for (int y = 0; y < face_size; ++y)
      for (int x = 0; x < face_size; ++x) {
        const auto d = CubeTexelDirection(face, x, y, face_size);
        const float length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const float u = 0.5f - std::atan2(d[1], d[0]) / (2 * kPi);
        const float v = std::acos(std::clamp(d[2] / length, -1.0f, 1.0f)) / kPi;
        SampleBilinear(latlong, u, v, faces[static_cast<std::size_t>(face)].At(x, y));
      }
  }
  return faces;
}

CubeFaces CubeFromStrip(const Image& strip) {
  CubeFaces faces;
  const int size = strip.width;
  for (int face = 0; face < 6; ++face) {
    Image& out = faces[static_cast<std::size_t>(face)];
    out = Image(size, size);
    for (int y = 0; y < size; ++y)
      std::copy_n(strip.At(0, face * size + y), static_cast<std::size_t>(size) * 4, out.At(0, y));
  }
  return faces;
}

}  // namespace p9
