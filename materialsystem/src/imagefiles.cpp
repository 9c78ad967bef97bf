#include "imagefiles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace p9 {
std::string ReadImage(const std::string& path, ImageFile& out) {
  ImageFileInfo info;
  if (std::string error = ReadImageFile(path, out.image, &info); !error.empty()) return error;
  out.is_float = info.is_float;
  out.envmap = std::move(info.textureformat);
  return {};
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
