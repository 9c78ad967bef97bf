#include "materialsystem/vtf.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "materialsystem/textureflags.h"
#include "dxt.h"

namespace p9 {
namespace {

constexpr std::size_t kHeaderMin = 63;           // 7.0/7.1 fields up to the low-res height
constexpr std::uint32_t kResourceLowRes = 0x01;  // "\x01\0\0"
constexpr std::uint32_t kResourceHighRes = 0x30;  // "\x30\0\0"
constexpr std::uint8_t kResourceNoData = 0x02;    // RSRCF_HAS_NO_DATA_CHUNK

class Reader {
 public:
  explicit Reader(std::span<const std::byte> data) : data_(data) {}
  bool Has(std::size_t offset, std::size_t size) const { return offset <= data_.size() && size <= data_.size() - offset; }
  std::uint32_t U32(std::size_t at) const { return static_cast<std::uint32_t>(U16(at)) | static_cast<std::uint32_t>(U16(at + 2)) << 16; }
  std::uint16_t U16(std::size_t at) const { return static_cast<std::uint16_t>(U8(at) | U8(at + 1) << 8); }
  std::uint8_t U8(std::size_t at) const { return static_cast<std::uint8_t>(data_[at]); }
  float F32(std::size_t at) const {
    const std::uint32_t bits = U32(at);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::span<const std::byte> Bytes(std::size_t at, std::size_t size) const { return data_.subspan(at, size); }
  std::size_t Size() const { return data_.size(); }

 private:
  std::span<const std::byte> data_;
};

float HalfToFloat(std::uint16_t half) {
  const int exponent = (half >> 10) & 0x1F;
  const int mantissa = half & 0x3FF;
  const float sign = (half & 0x8000) != 0 ? -1.0f : 1.0f;
  if (exponent == 0) return sign * std::ldexp(static_cast<float>(mantissa), -24);
  if (exponent == 31) return mantissa != 0 ? NAN : sign * INFINITY;
  return sign * std::ldexp(static_cast<float>(mantissa + 1024), exponent - 25);
}

int BytesPerPixel(VtfImageFormat format) {
  switch (format) {
    case VtfImageFormat::kI8:
    case VtfImageFormat::kA8: return 1;
    case VtfImageFormat::kIA88: return 2;
    case VtfImageFormat::kRGB888:
    case VtfImageFormat::kBGR888: return 3;
    case VtfImageFormat::kRGBA8888:
    case VtfImageFormat::kABGR8888:
    case VtfImageFormat::kARGB8888:
    case VtfImageFormat::kBGRA8888:
    case VtfImageFormat::kBGRX8888: return 4;
    case VtfImageFormat::kRGBA16161616F: return 8;
    default: return 0;
  }
}

// Decodes one pixel of an uncompressed format into RGBA floats (Source's ImageLoader::ConvertImageFormat).
void DecodePixel(VtfImageFormat format, const Reader& in, std::size_t at, float* rgba) {
  const auto c = [&](std::size_t i) { return static_cast<float>(in.U8(at + i)) / 255.0f; };
  switch (format) {
    case VtfImageFormat::kRGBA8888: rgba[0] = c(0), rgba[1] = c(1), rgba[2] = c(2), rgba[3] = c(3); break;
    case VtfImageFormat::kABGR8888: rgba[0] = c(3), rgba[1] = c(2), rgba[2] = c(1), rgba[3] = c(0); break;
    case VtfImageFormat::kARGB8888: rgba[0] = c(1), rgba[1] = c(2), rgba[2] = c(3), rgba[3] = c(0); break;
    case VtfImageFormat::kBGRA8888: rgba[0] = c(2), rgba[1] = c(1), rgba[2] = c(0), rgba[3] = c(3); break;
    case VtfImageFormat::kBGRX8888: rgba[0] = c(2), rgba[1] = c(1), rgba[2] = c(0), rgba[3] = 1; break;
    case VtfImageFormat::kRGB888: rgba[0] = c(0), rgba[1] = c(1), rgba[2] = c(2), rgba[3] = 1; break;
    case VtfImageFormat::kBGR888: rgba[0] = c(2), rgba[1] = c(1), rgba[2] = c(0), rgba[3] = 1; break;
    case VtfImageFormat::kI8: rgba[0] = rgba[1] = rgba[2] = c(0), rgba[3] = 1; break;
    case VtfImageFormat::kIA88: rgba[0] = rgba[1] = rgba[2] = c(0), rgba[3] = c(1); break;
    case VtfImageFormat::kA8: rgba[0] = rgba[1] = rgba[2] = 0, rgba[3] = c(0); break;
    case VtfImageFormat::kRGBA16161616F:
      for (std::size_t i = 0; i < 4; ++i) rgba[i] = HalfToFloat(in.U16(at + 2 * i));
      break;
    default: break;
  }
}

VtfSurface DecodeSurface(VtfImageFormat format, const Reader& in, std::size_t at, int width, int height) {
  VtfSurface surface;
  surface.width = width;
  surface.height = height;
  if (IsCompressed(format)) {
    const auto bytes = in.Bytes(at, VtfImageSize(format, width, height));
    surface.blocks.assign(bytes.begin(), bytes.end());
    return surface;
  }
  surface.image = Image(width, height);
  const auto bpp = static_cast<std::size_t>(BytesPerPixel(format));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto index = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      DecodePixel(format, in, at + index * bpp, surface.image.At(x, y));
    }
  return surface;
}

int MipSize(int size, int mip) { return std::max(1, size >> mip); }

int MaxMipCount(int width, int height) {
  int count = 1;
  while ((std::max(width, height) >> count) > 0) ++count;
  return count;
}

// Source: before 7.5, cubemaps carried a sphere map as a 7th face (CUBEMAP_FACE_SPHEREMAP).
// Files written with first frame 0xFFFF (VTFLib's heuristic) have only six.
int StoredFaceCount(const VtfFile& vtf, std::uint16_t first_frame) {
  if ((vtf.flags & TEXTUREFLAGS_ENVMAP) == 0) return 1;
  if (vtf.version_minor >= 1 && vtf.version_minor <= 4 && first_frame != 0xFFFF) return 7;
  return 6;
}

std::string Fail(const std::string& name, const std::string& what) { return name + ": " + what; }

struct ImageOffsets {
  std::optional<std::size_t> low_res;
  std::optional<std::size_t> high_res;
};

std::string ReadResources(const Reader& in, const std::string& name, std::size_t header_size, ImageOffsets& offsets) {
  if (!in.Has(68, 4)) return Fail(name, "truncated header (resource count at byte 68, file is " + std::to_string(in.Size()) + " bytes)");
  const std::uint32_t count = in.U32(68);
  if (count > 32) return Fail(name, "absurd resource count " + std::to_string(count));
  if (80 + std::size_t{count} * 8 > header_size)
    return Fail(name, "header size " + std::to_string(header_size) + " is too small for " + std::to_string(count) + " resources");
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t at = 80 + i * 8;
    const std::uint32_t tag = std::uint32_t{in.U8(at)} | std::uint32_t{in.U8(at + 1)} << 8 | std::uint32_t{in.U8(at + 2)} << 16;
    const std::uint8_t flags = in.U8(at + 3);
    if ((flags & kResourceNoData) != 0) continue;
    const std::size_t offset = in.U32(at + 4);
    if (offset > in.Size()) return Fail(name, "resource " + std::to_string(i) + " offset " + std::to_string(offset) + " is past the end of the file (" + std::to_string(in.Size()) + " bytes)");
    if (tag == kResourceLowRes) offsets.low_res = offset;
    if (tag == kResourceHighRes) offsets.high_res = offset;
  }
  if (!offsets.high_res) return Fail(name, "no high-res image resource (tag 0x30)");
  return "";
}

std::string ReadHeader(const Reader& in, const std::string& name, VtfFile& vtf, ImageOffsets& offsets) {
  if (!in.Has(0, 4) || in.U32(0) != 0x00465456u) return Fail(name, "bad signature (not \"VTF\\0\")");
  if (!in.Has(0, 16)) return Fail(name, "truncated header (" + std::to_string(in.Size()) + " bytes)");
  const std::uint32_t major = in.U32(4), minor = in.U32(8);
  if (major != 7 || minor > 5) return Fail(name, "unsupported version " + std::to_string(major) + "." + std::to_string(minor) + " (7.0-7.5 are read)");
  vtf.version_major = 7;
  vtf.version_minor = static_cast<int>(minor);
  const std::size_t header_size = in.U32(12);
  const std::size_t needed = minor >= 3 ? 80 : minor == 2 ? 65 : kHeaderMin;
  if (header_size < needed || header_size > in.Size())
    return Fail(name, "bad header size " + std::to_string(header_size) + " (version 7." + std::to_string(minor) + " needs " + std::to_string(needed) + ", file is " + std::to_string(in.Size()) + " bytes)");
  vtf.width = in.U16(16);
  vtf.height = in.U16(18);
  if (vtf.width < 1 || vtf.height < 1 || vtf.width > kVtfMaxDimension || vtf.height > kVtfMaxDimension)
    return Fail(name, "bad dimensions " + std::to_string(vtf.width) + "x" + std::to_string(vtf.height) + " (1..16384)");
  vtf.flags = in.U32(20);
  vtf.frames = in.U16(24);
  const std::uint16_t first_frame = in.U16(26);
  vtf.first_frame = first_frame == 0xFFFF ? 0 : first_frame;
  if (vtf.frames < 1) return Fail(name, "bad frame count 0");
  for (std::size_t i = 0; i < 3; ++i) vtf.reflectivity[i] = in.F32(32 + 4 * i);
  vtf.bumpmap_scale = in.F32(48);
  vtf.format = static_cast<VtfImageFormat>(static_cast<std::int32_t>(in.U32(52)));
  if (VtfImageSize(vtf.format, 1, 1) == 0) return Fail(name, "unsupported image format " + std::to_string(static_cast<int>(vtf.format)));
  vtf.mip_count = in.U8(56);
  if (vtf.mip_count < 1 || vtf.mip_count > MaxMipCount(vtf.width, vtf.height))
    return Fail(name, "mip count " + std::to_string(vtf.mip_count) + " does not match " + std::to_string(vtf.width) + "x" + std::to_string(vtf.height) + " (1.." + std::to_string(MaxMipCount(vtf.width, vtf.height)) + ")");
  const auto low_format = static_cast<VtfImageFormat>(static_cast<std::int32_t>(in.U32(57)));
  const int low_width = in.U8(61), low_height = in.U8(62);
  vtf.depth = minor >= 2 ? in.U16(63) : 1;
  if (vtf.depth == 0) vtf.depth = 1;
  if (vtf.depth != 1) return Fail(name, "volume textures are not supported (depth " + std::to_string(vtf.depth) + ")");
  vtf.face_count = StoredFaceCount(vtf, first_frame);
  vtf.faces = vtf.face_count == 1 ? 1 : 6;
  if (minor >= 3) return ReadResources(in, name, header_size, offsets);
  offsets.high_res = header_size;
  if (low_format != VtfImageFormat::kNone && low_width > 0 && low_height > 0) {
    const std::size_t low_size = VtfImageSize(low_format, low_width, low_height);
    if (low_size == 0) return Fail(name, "unsupported low-res image format " + std::to_string(static_cast<int>(low_format)));
    offsets.high_res = header_size + low_size;
  }
  return "";
}

}  // namespace

bool IsCompressed(VtfImageFormat format) {
  return format == VtfImageFormat::kDXT1 || format == VtfImageFormat::kDXT1_ONEBITALPHA || format == VtfImageFormat::kDXT3 ||
         format == VtfImageFormat::kDXT5;
}

std::size_t VtfImageSize(VtfImageFormat format, int width, int height) {
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  if (IsCompressed(format)) {
    const std::size_t block = format == VtfImageFormat::kDXT3 || format == VtfImageFormat::kDXT5 ? 16 : 8;
    return std::max<std::size_t>(1, (w + 3) / 4) * std::max<std::size_t>(1, (h + 3) / 4) * block;
  }
  return w * h * static_cast<std::size_t>(BytesPerPixel(format));
}

const char* VtfFormatName(VtfImageFormat format) {
  switch (format) {
    case VtfImageFormat::kNone: return "NONE";
    case VtfImageFormat::kRGBA8888: return "RGBA8888";
    case VtfImageFormat::kABGR8888: return "ABGR8888";
    case VtfImageFormat::kRGB888: return "RGB888";
    case VtfImageFormat::kBGR888: return "BGR888";
    case VtfImageFormat::kI8: return "I8";
    case VtfImageFormat::kIA88: return "IA88";
    case VtfImageFormat::kA8: return "A8";
    case VtfImageFormat::kARGB8888: return "ARGB8888";
    case VtfImageFormat::kBGRA8888: return "BGRA8888";
    case VtfImageFormat::kDXT1: return "DXT1";
    case VtfImageFormat::kDXT3: return "DXT3";
    case VtfImageFormat::kDXT5: return "DXT5";
    case VtfImageFormat::kBGRX8888: return "BGRX8888";
    case VtfImageFormat::kDXT1_ONEBITALPHA: return "DXT1_ONEBITALPHA";
    case VtfImageFormat::kRGBA16161616F: return "RGBA16161616F";
  }
  return "unknown";
}

std::uint32_t VtfFile::GlCompressedFormat() const {
  switch (format) {
    case VtfImageFormat::kDXT1: return kGlCompressedRgbDxt1;
    case VtfImageFormat::kDXT1_ONEBITALPHA: return kGlCompressedRgbaDxt1;
    case VtfImageFormat::kDXT3: return kGlCompressedRgbaDxt3;
    case VtfImageFormat::kDXT5: return kGlCompressedRgbaDxt5;
    default: return 0;
  }
}

Image VtfFile::DecodedSurface(int frame, int mip, int face) const {
  const VtfSurface& s = Surface(frame, mip, face);
  return GlCompressedFormat() == 0 ? s.image : DecodeDxt(GlCompressedFormat(), s.blocks, s.width, s.height);
}

std::string ParseVtf(std::span<const std::byte> data, const std::string& name, VtfFile& out) {
  const Reader in(data);
  VtfFile vtf;
  ImageOffsets offsets;
  if (std::string error = ReadHeader(in, name, vtf, offsets); !error.empty()) return error;
  // Sizes first, so a truncated file is reported before anything is decoded.
  std::size_t total = 0;
  for (int mip = 0; mip < vtf.mip_count; ++mip)
    total += VtfImageSize(vtf.format, MipSize(vtf.width, mip), MipSize(vtf.height, mip)) * static_cast<std::size_t>(vtf.frames * vtf.face_count);
  if (!in.Has(*offsets.high_res, total))
    return Fail(name, "truncated image data (" + std::to_string(total) + " bytes at offset " + std::to_string(*offsets.high_res) + ", file is " + std::to_string(in.Size()) + " bytes)");
  vtf.surfaces.resize(static_cast<std::size_t>(vtf.frames * vtf.mip_count * vtf.faces));
  std::size_t at = *offsets.high_res;
  for (int mip = vtf.mip_count - 1; mip >= 0; --mip) {  // smallest mip first in the file
    const int w = MipSize(vtf.width, mip), h = MipSize(vtf.height, mip);
    const std::size_t size = VtfImageSize(vtf.format, w, h);
    for (int frame = 0; frame < vtf.frames; ++frame)
      for (int face = 0; face < vtf.face_count; ++face, at += size)
        if (face < vtf.faces)
          vtf.surfaces[static_cast<std::size_t>((frame * vtf.mip_count + mip) * vtf.faces + face)] = DecodeSurface(vtf.format, in, at, w, h);
  }
  out = std::move(vtf);
  return "";
}

std::string ReadVtfFile(const std::string& path, VtfFile& out) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return path + ": cannot open";
  const std::vector<char> chars((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  return ParseVtf(std::as_bytes(std::span(chars)), path, out);
}

}  // namespace p9
