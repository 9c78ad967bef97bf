// CPU images: RGBA float pixels, what a device's readback returns, what textures are uploaded
// from and what image files hold. The lowest image type (Source: bitmap's images sit below the
// shader API), header only: shaderapi uses it through `bitmap_headers` without linking bitmap.
#pragma once

#include <cstddef>
#include <vector>

namespace p9 {

// RGBA float pixels, row 0 at the top (D3D9's texture and window origin; see docs/architecture.md
// "Conventions"). Float storage covers RGBA8 (0..1), half and full float targets alike.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // width * height * 4, row-major, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0.0f) {}

  float* At(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
  const float* At(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
};

}  // namespace p9
