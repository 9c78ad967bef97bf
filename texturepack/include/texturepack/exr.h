// The geometry texture as an OpenEXR file: RGBA FLOAT channels for kRGBA32F, HALF for kRGBA16F,
// lossless ZIP compression, row 0 at the top of the data window, and the layout in header
// attributes (docs/texturepack.md):
//   p9GeometryVersion (int), p9GeometryRows (int), p9GeometryWidth (int),
//   p9GeometryTexelsPerPlane (int), p9GeometryTexelsPerTriangle (int),
//   p9GeometryPrecision (string "rgba32f" | "rgba16f").
// Writing then reading gives back the same texels bit for bit.
#pragma once

#include <optional>
#include <string>

#include "texturepack/layout.h"

namespace p9 {

// Writes `texture` to `path` atomically (a temporary file in the same directory, then rename).
// Returns an empty string on success, otherwise the error, naming the file.
std::string WriteGeometryExr(const std::string& path, const GeometryTexture& texture);

struct GeometryReadResult {
  std::optional<GeometryTexture> texture;
  std::string error;  // "FILE: ..." naming the attribute, channel or row that is wrong
  bool ok() const { return texture.has_value(); }
};

// Reads a file written by WriteGeometryExr. A file that is not EXR, an EXR without the layout
// attributes or with other channels, more than 16384 texels in either dimension, and rows whose
// headers do not fit are errors; never throws.
GeometryReadResult ReadGeometryExr(const std::string& path);

// Checks that every row header of `texture` is consistent (count fits the width, mode is convex or
// concave, values finite); empty string when it is. Used by ReadGeometryExr.
std::string ValidateGeometryTexture(const GeometryTexture& texture);

}  // namespace p9
