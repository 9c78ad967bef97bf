// Image files as textures (read through bitmap's ReadImageFile), and the cube conversions of
// FindTexture.
#pragma once

#include <array>
#include <string>

#include "bitmap/imageio.h"
#include "shaderapi/image.h"

namespace p9 {

struct ImageFile {
  Image image;             // RGBA floats, top row first; grey/grey+alpha/RGB expanded
  bool is_float = false;   // HDR/EXR/half data (uploaded as RGBA16F)
  std::string envmap;      // OpenImageIO "textureformat": "LatLong Environment", "CubeFace Environment" or ""
};

// bitmap's ReadImageFile with what a texture needs of the file. "" on success, else an error
// naming the path.
[[nodiscard]] std::string ReadImage(const std::string& path, ImageFile& out);

// D3DCUBEMAP_FACES order. Face directions follow the D3D9 / GL cube map face selection table
// (GL 4.5 core, 8.13 "Cube Map Texture Selection"), with Source's world axes as the cube's axes.
using CubeFaces = std::array<Image, 6>;
// An equirectangular map resampled bilinearly into faces of `face_size`: +Z (Source's up) is the
// top row, +X the centre column, +Y a quarter of the width left of it (u = 0.5 - atan2(y, x) / 2pi).
CubeFaces CubeFromLatLong(const Image& latlong, int face_size);
// OpenEXR's cube environment: a vertical strip of six square faces, +X -X +Y -Y +Z -Z.
CubeFaces CubeFromStrip(const Image& strip);
// Direction through the centre of texel (x, y) of `face`, not normalised.
std::array<float, 3> CubeTexelDirection(int face, int x, int y, int size);

}  // namespace p9
