// Image files for shaderapi images (OpenImageIO), the one reader and writer of them: textures,
// renders, golden images and baked cubemaps all go through here (Source: bitmap's ImageLoader). Writes go through tier1's StagedFiles: the file
// is written to a temporary beside its target and renamed over it (after a flush) at Commit, so a
// failed or interrupted write never leaves a half-written image.
#pragma once

#include <filesystem>
#include <string>

#include "bitmap/image.h"
#include "tier1/atomicfile.h"

namespace p9 {

// Writes by the extension of `path` (case-insensitive): PNG or TGA (8-bit RGBA), JPEG (8-bit RGB),
// values clamped to 0..1 and rounded, no transfer curve applied; EXR (RGBA, zip; `options.exr`) or
// Radiance HDR (float RGB). The file goes to files.StagePath(path): it replaces `path` when
// `files` is committed, together with whatever else is staged there. Returns an empty string on
// success, else an error naming `path`.
// An EXR's channels: half float (the default: renders to look at) or 32-bit float, which reads
// back bit for bit (a sweep's shard images, which the merged contact sheet is drawn from).
enum class ExrPixels { kHalf, kFloat };
struct ImageWriteOptions {
  ExrPixels exr = ExrPixels::kHalf;
  // OpenImageIO's attribute of that name when given (an EXR cube strip is "CubeFace Environment").
  std::string textureformat;
};
[[nodiscard]] std::string StageImageFile(StagedFiles& files, const std::filesystem::path& path, const Image& image,
                                         const ImageWriteOptions& options = {});

// StageImageFile and Commit for one image. Empty string on success, else an error naming the path.
[[nodiscard]] std::string WriteImageFile(const std::string& path, const Image& image);

// A linear render as Source's LDR output shows it (docs/output.md): each colour channel times
// `tonemap_scale`, clamped to 0..1, then sRGB-encoded (IEC 61966-2-1: 12.92 v below 0.0031308, else
// 1.055 v^(1/2.4) - 0.055); alpha is clamped, not encoded. The PNG a render writes holds this image
// (StageImageFile then rounds v * 255); the EXR holds the linear image itself.
Image DisplayEncode(const Image& linear, float tonemap_scale = 1.0f);
// The sRGB transfer function of one value in 0..1, and its inverse (the decode of an sRGB texture).
float LinearToSrgb(float linear);
float SrgbToLinear(float encoded);

// What a file says about its pixels besides their values.
struct ImageFileInfo {
  bool is_float = false;      // HDR/EXR/half data (a texture uploads it as RGBA16F)
  std::string textureformat;  // OpenImageIO's "LatLong Environment", "CubeFace Environment" or ""
};

// Reads any format OpenImageIO reads into RGBA floats, top row first. One or two channels are grey
// (and alpha): grey goes to red, green and blue, as Source's I8/IA88 formats sample; three
// channels get alpha 1; channels past four are not read. Sizes over 16384 wide, 98304 high (a
// 16384 cube strip) or 2^27 texels (2 GiB of floats) are refused before anything is allocated.
// Empty string on success, else an error naming the path.
[[nodiscard]] std::string ReadImageFile(const std::string& path, Image& image, ImageFileInfo* info = nullptr);

struct ImageDifference {
  double max_error = 0;   // largest per-channel absolute difference
  double rms_error = 0;
  int failing_pixels = 0;  // pixels with any channel over the tolerance
  bool size_mismatch = false;
};

// Per-channel comparison through OpenImageIO's ImageBufAlgo::compare.
ImageDifference CompareImages(const Image& actual, const Image& expected, float tolerance);

// |actual - expected| scaled by `gain`, for diff images.
Image DifferenceImage(const Image& actual, const Image& expected, float gain = 8.0f);

}  // namespace p9
