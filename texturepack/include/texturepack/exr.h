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

class StagedFiles;  // tier1/atomicfile.h

// Writes `texture` to `path` atomically, through tier1's StagedFiles (a temporary file in the same
// folder, flushed with fsync and renamed over `path`; missing parent folders are created). Returns
// an empty string on success, otherwise the error, naming the file; on error `path` is unchanged.
[[nodiscard]] std::string WriteGeometryExr(const std::string& path, const GeometryTexture& texture);
// The same as one file of a set: written to a temporary `staged` makes for `path`, which the
// caller's staged.Commit() flushes and renames with the rest (a compile's outputs). On error the
// caller must not commit (the destructor removes the temporary).
[[nodiscard]] std::string WriteGeometryExr(StagedFiles& staged, const std::string& path, const GeometryTexture& texture);

struct GeometryReadResult {
  std::optional<GeometryTexture> texture;
  std::string error;  // "FILE: ..." naming the attribute, channel or row that is wrong
  bool ok() const { return texture.has_value(); }
};

// Reads a file written by WriteGeometryExr. A file that is not EXR, an EXR without the layout
// attributes or with other channels, more than 16384 texels in either dimension, and rows whose
// headers do not fit are errors; never throws.
[[nodiscard]] GeometryReadResult ReadGeometryExr(const std::string& path);

// Checks that every row header of `texture` is consistent (count fits the width, mode is convex or
// concave, values finite); empty string when it is. Used by ReadGeometryExr.
[[nodiscard]] std::string ValidateGeometryTexture(const GeometryTexture& texture);

}  // namespace p9
