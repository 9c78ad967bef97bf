// VTF (Valve Texture Format) 7.0–7.5 reader, after Source 2013's vtf/vtf.cpp (CVTFTexture::Unserialize).
//
// Layout: a header (signature "VTF\0", version, header size, width, height, flags, frames,
// first frame, reflectivity, bump scale, high-res format, mip count, low-res thumbnail format
// and size, 7.2+ depth, 7.3+ resource directory), the low-res thumbnail (skipped), then the
// high-res image: for each mip from the SMALLEST to the largest, each frame, each face, each
// depth slice. 7.3+ files locate both images through resource entries (tag 0x01 low-res, 0x30
// high-res); other resources (CRC, LOD settings, KeyValues) are skipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shaderapi/image.h"

namespace p9 {

// Source's ImageFormat (public/bitmap/imageformat.h) numbering, as stored in VTF headers.
enum class VtfImageFormat : std::int32_t {
  kNone = -1,
  kRGBA8888 = 0,
  kABGR8888 = 1,
  kRGB888 = 2,
  kBGR888 = 3,
  kI8 = 5,
  kIA88 = 6,
  kA8 = 8,
  kARGB8888 = 11,
  kBGRA8888 = 12,
  kDXT1 = 13,
  kDXT3 = 14,
  kDXT5 = 15,
  kBGRX8888 = 16,
  kDXT1_ONEBITALPHA = 20,
  kRGBA16161616F = 24,
};

// GL_EXT_texture_compression_s3tc internal formats (D3DFMT_DXT1/3/5).
inline constexpr std::uint32_t kGlCompressedRgbDxt1 = 0x83F0;
inline constexpr std::uint32_t kGlCompressedRgbaDxt1 = 0x83F1;
inline constexpr std::uint32_t kGlCompressedRgbaDxt3 = 0x83F2;
inline constexpr std::uint32_t kGlCompressedRgbaDxt5 = 0x83F3;

// Bytes of one width x height image in `format`; 0 for formats this reader does not support.
std::size_t VtfImageSize(VtfImageFormat format, int width, int height);
bool IsCompressed(VtfImageFormat format);
const char* VtfFormatName(VtfImageFormat format);

// One face of one mip of one frame: S3TC blocks kept compressed for UploadCompressedTexture,
// or decoded RGBA float pixels (row 0 at the top, as in the file).
struct VtfSurface {
  int width = 0;
  int height = 0;
  std::vector<std::byte> blocks;  // compressed formats only
  Image image;                    // uncompressed formats only
};

struct VtfFile {
  int version_major = 7;
  int version_minor = 0;
  int width = 0;
  int height = 0;
  std::uint32_t flags = 0;       // TEXTUREFLAGS_*
  int frames = 1;
  int first_frame = 0;
  float reflectivity[3] = {0, 0, 0};
  float bumpmap_scale = 1;
  VtfImageFormat format = VtfImageFormat::kNone;
  int mip_count = 1;
  int face_count = 1;            // faces stored per frame (7 for pre-7.5 cubemaps with a sphere map)
  int depth = 1;
  // surfaces[(frame * mip_count + mip) * faces + face], mip 0 = the largest; the sphere map of
  // 7-face files is dropped, so `faces` is 1 or 6.
  int faces = 1;
  std::vector<VtfSurface> surfaces;

  bool IsCubeMap() const { return faces == 6; }
  const VtfSurface& Surface(int frame, int mip, int face) const {
    return surfaces[static_cast<std::size_t>((frame * mip_count + mip) * faces + face)];
  }
  // GL internal format of a compressed file (0 when uncompressed). DXT1 is RGB, as Source's
  // IMAGE_FORMAT_DXT1 (DXT1_ONEBITALPHA keeps the alpha bit).
  std::uint32_t GlCompressedFormat() const;
  // A surface as RGBA float pixels whatever its format (S3TC blocks decoded), for tools that
  // compare texels (tradeoff's capture comparison).
  Image DecodedSurface(int frame, int mip, int face) const;
};

inline constexpr int kVtfMaxDimension = 16384;

// Parses a whole file. Returns "" on success, else an error "NAME: what (value)" — every
// malformed or truncated header or image is reported, never read past the end.
[[nodiscard]] std::string ParseVtf(std::span<const std::byte> data, const std::string& name, VtfFile& out);
[[nodiscard]] std::string ReadVtfFile(const std::string& path, VtfFile& out);

}  // namespace p9
