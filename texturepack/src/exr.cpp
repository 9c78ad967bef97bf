#include "texturepack/exr.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "text.h"
#include "tier1/atomicfile.h"

namespace p9 {
namespace {

using texturepack_detail::Cat;

constexpr const char* kChannels[4] = {"R", "G", "B", "A"};
constexpr const char* kVersion = "p9GeometryVersion";
constexpr const char* kRows = "p9GeometryRows";
constexpr const char* kWidth = "p9GeometryWidth";
constexpr const char* kTexelsPerPlane = "p9GeometryTexelsPerPlane";
constexpr const char* kTexelsPerTriangle = "p9GeometryTexelsPerTriangle";
constexpr const char* kPrecision = "p9GeometryPrecision";
// Larger than any texture the packer's limits allow by default (4096) and than GL implementations
// here create (llvmpipe: 16384).
constexpr int kMaxFileDimension = 16384;

Imf::PixelType ChannelType(GeometryPrecision precision) {
  return precision == GeometryPrecision::kRGBA16F ? Imf::HALF : Imf::FLOAT;
}

// Interleaved RGBA of the storage type: float as is, or each (already half-exact) value as half.
struct PixelBuffer {
  std::vector<float> floats;
  std::vector<Imath::half> halves;
  char* Base() { return halves.empty() ? reinterpret_cast<char*>(floats.data()) : reinterpret_cast<char*>(halves.data()); }
  std::size_t ValueSize() const { return halves.empty() ? sizeof(float) : sizeof(Imath::half); }
};

Imf::FrameBuffer MakeFrameBuffer(PixelBuffer& buffer, Imf::PixelType type, int width, const Imath::Box2i& window) {
  const std::size_t x_stride = 4 * buffer.ValueSize();
  const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
  // OpenEXR addresses the slice by absolute pixel coordinates; move the base so the data
  // window's corner lands on element 0.
  char* base = buffer.Base() - static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(x_stride) -
               static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(y_stride);
  Imf::FrameBuffer frame;
  for (int c = 0; c < 4; ++c) frame.insert(kChannels[c], Imf::Slice(type, base + static_cast<std::size_t>(c) * buffer.ValueSize(), x_stride, y_stride));
  return frame;
}

// The value of an int attribute, or an error naming it.
const int* IntAttribute(const Imf::Header& header, const char* name, const std::string& path, std::string& error) {
  if (const auto* a = header.findTypedAttribute<Imf::IntAttribute>(name)) return &a->value();
  if (header.find(name) != header.end())
    error = Cat(path, ": attribute ", name, " has type ", header[name].typeName(), ", expected int");
  else
    error = Cat(path, ": missing attribute ", name, " (not a parallax9 geometry texture?)");
  return nullptr;
}

GeometryReadResult Fail(std::string message) {
  GeometryReadResult result;
  result.error = std::move(message);
  return result;
}

// OpenEXR 3.1 trusts the header: an attribute's stated size is allocated before it is read, and
// the line offset table is sized by the data window, so a corrupt few-hundred-byte file can make
// it allocate gigabytes. This walks the (single-part) header first and refuses attribute sizes
// past the end of the file and data windows larger than kMaxFileDimension. Empty when it is fine.
std::string CheckHeaderBeforeOpenExr(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};  // OpenEXR reports the open error in its own words
  std::error_code ec;
  const auto file_size = static_cast<std::int64_t>(std::filesystem::file_size(path, ec));
  if (ec) return {};
  auto read_i32 = [&in](std::int32_t& value) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
    value = static_cast<std::int32_t>(static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
                                      static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24);
    return true;
  };
  auto read_name = [&in](std::string& name) {
    name.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (name.size() >= 255) return false;  // OpenEXR's longest names are 255 bytes
      name += c;
    }
    return false;
  };
  std::int32_t magic = 0, version = 0;
  if (!read_i32(magic) || magic != 20000630 || !read_i32(version)) return {};  // not EXR: OpenEXR says so
  if (version & 0x1800) return Cat(path, ": multi-part or deep EXR files are not geometry textures");
  std::string name, type;
  for (;;) {
    if (!read_name(name)) return Cat(path, ": truncated or corrupt EXR header");
    if (name.empty()) return {};
    std::int32_t size = 0;
    if (!read_name(type) || !read_i32(size)) return Cat(path, ": truncated or corrupt EXR header (attribute ", name, ")");
    const std::int64_t at = static_cast<std::int64_t>(in.tellg());
    if (size < 0 || size > file_size - at)
      return Cat(path, ": EXR attribute ", name, " claims ", size, " bytes, past the end of the ", file_size, "-byte file");
    if (name == "dataWindow" && type == "box2i" && size == 16) {
      std::int32_t box[4];
      for (std::int32_t& v : box)
        if (!read_i32(v)) return Cat(path, ": truncated EXR header");
      const std::int64_t w = std::int64_t{box[2]} - box[0] + 1, h = std::int64_t{box[3]} - box[1] + 1;
      if (w < 1 || h < 1 || w > kMaxFileDimension || h > kMaxFileDimension)
        return Cat(path, ": ", w, " x ", h, " texels; a geometry texture file is at most ", kMaxFileDimension,
                   " in each dimension");
    } else {
      in.seekg(size, std::ios::cur);
    }
  }
}

GeometryReadResult ReadLayoutAndPixels(const std::string& path) {
  if (std::string error = CheckHeaderBeforeOpenExr(path); !error.empty()) return Fail(error);
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  std::string error;
  const int* version = IntAttribute(header, kVersion, path, error);
  if (!version) return Fail(error);
  if (*version != kGeometryLayoutVersion)
    return Fail(Cat(path, ": attribute ", kVersion, " is ", *version, "; this build reads version ", kGeometryLayoutVersion));
  const int* rows = IntAttribute(header, kRows, path, error);
  const int* width = rows ? IntAttribute(header, kWidth, path, error) : nullptr;
  const int* per_plane = width ? IntAttribute(header, kTexelsPerPlane, path, error) : nullptr;
  const int* per_triangle = per_plane ? IntAttribute(header, kTexelsPerTriangle, path, error) : nullptr;
  if (!per_triangle) return Fail(error);
  if (*per_plane != kGeometryTexelsPerPlane || *per_triangle != kGeometryTexelsPerTriangle)
    return Fail(Cat(path, ": attributes ", kTexelsPerPlane, " = ", *per_plane, " and ", kTexelsPerTriangle, " = ", *per_triangle,
                    " do not match layout version ", kGeometryLayoutVersion, " (", kGeometryTexelsPerPlane, " and ", kGeometryTexelsPerTriangle, ")"));
  const auto* precision_name = header.findTypedAttribute<Imf::StringAttribute>(kPrecision);
  if (!precision_name) return Fail(Cat(path, ": missing string attribute ", kPrecision));
  GeometryTexture texture;
  if (precision_name->value() == GeometryPrecisionName(GeometryPrecision::kRGBA32F))
    texture.precision = GeometryPrecision::kRGBA32F;
  else if (precision_name->value() == GeometryPrecisionName(GeometryPrecision::kRGBA16F))
    texture.precision = GeometryPrecision::kRGBA16F;
  else
    return Fail(Cat(path, ": attribute ", kPrecision, " is \"", precision_name->value(), "\", expected \"rgba32f\" or \"rgba16f\""));

  const Imath::Box2i window = header.dataWindow();
  const long window_width = static_cast<long>(window.max.x) - window.min.x + 1;
  const long window_rows = static_cast<long>(window.max.y) - window.min.y + 1;
  if (*width < 1 || *rows < 1 || window_width != *width || window_rows != *rows)
    return Fail(Cat(path, ": attributes ", kWidth, " = ", *width, " and ", kRows, " = ", *rows, " do not match the data window (", window_width, " x ",
                    window_rows, ")"));
  // Before allocating: a corrupt header must not ask for gigabytes (or overflow the size).
  if (*width > kMaxFileDimension || *rows > kMaxFileDimension)
    return Fail(Cat(path, ": ", *width, " x ", *rows, " texels; a geometry texture file is at most ", kMaxFileDimension, " in each dimension"));
  const Imf::PixelType type = ChannelType(texture.precision);
  for (const char* name : kChannels) {
    const Imf::Channel* channel = header.channels().findChannel(name);
    if (!channel) return Fail(Cat(path, ": missing channel ", name));
    if (channel->type != type)
      return Fail(Cat(path, ": channel ", name, " is not ", type == Imf::HALF ? "HALF" : "FLOAT", " as ", kPrecision, " \"", precision_name->value(),
                      "\" requires"));
    if (channel->xSampling != 1 || channel->ySampling != 1) return Fail(Cat(path, ": channel ", name, " is subsampled"));
  }

  texture.width = *width;
  texture.rows = *rows;
  const std::size_t values = static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.rows) * 4;
  PixelBuffer buffer;
  if (type == Imf::HALF)
    buffer.halves.resize(values);
  else
    buffer.floats.resize(values);
  file.setFrameBuffer(MakeFrameBuffer(buffer, type, texture.width, window));
  file.readPixels(window.min.y, window.max.y);
  if (type == Imf::HALF)
    texture.texels.assign(buffer.halves.begin(), buffer.halves.end());
  else
    texture.texels = std::move(buffer.floats);
  if (std::string invalid = ValidateGeometryTexture(texture); !invalid.empty()) return Fail(Cat(path, ": ", invalid));
  GeometryReadResult result;
  result.texture = std::move(texture);
  return result;
}

}  // namespace

std::string WriteGeometryExr(const std::string& path, const GeometryTexture& texture) {
  // tier1's one atomic writer: Commit flushes the staged temporary (fsync, with its folder) and
  // renames it over `path`; on any failure the destructor removes it.
  StagedFiles staged;
  if (std::string error = WriteGeometryExr(staged, path, texture); !error.empty()) return error;
  if (std::string error = staged.Commit(); !error.empty()) return Cat(path, ": cannot write geometry texture: ", error);
  return {};
}

std::string WriteGeometryExr(StagedFiles& staged, const std::string& path, const GeometryTexture& texture) {
  if (texture.width < 1 || texture.rows < 1 || texture.texels.size() != static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.rows) * 4)
    return Cat(path, ": texture is ", texture.width, " x ", texture.rows, " with ", texture.texels.size(), " values; not written");
  const std::string temporary = staged.StagePath(path).string();
  try {
    Imf::Header header(texture.width, texture.rows);
    header.compression() = Imf::ZIP_COMPRESSION;  // lossless, so the round trip is bit-exact
    const Imf::PixelType type = ChannelType(texture.precision);
    for (const char* name : kChannels) header.channels().insert(name, Imf::Channel(type));
    header.insert(kVersion, Imf::IntAttribute(kGeometryLayoutVersion));
    header.insert(kRows, Imf::IntAttribute(texture.rows));
    header.insert(kWidth, Imf::IntAttribute(texture.width));
    header.insert(kTexelsPerPlane, Imf::IntAttribute(kGeometryTexelsPerPlane));
    header.insert(kTexelsPerTriangle, Imf::IntAttribute(kGeometryTexelsPerTriangle));
    header.insert(kPrecision, Imf::StringAttribute(std::string(GeometryPrecisionName(texture.precision))));

    PixelBuffer buffer;
    if (type == Imf::HALF)
      buffer.halves.assign(texture.texels.begin(), texture.texels.end());
    else
      buffer.floats = texture.texels;
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) return Cat(path, ": cannot write geometry texture: cannot create ", temporary);
    {
      Imf::StdOFStream out(stream, temporary.c_str());
      Imf::OutputFile file(out, header);
      file.setFrameBuffer(MakeFrameBuffer(buffer, type, texture.width, header.dataWindow()));
      file.writePixels(texture.rows);
    }  // OutputFile's destructor writes the line-offset table and swallows a failure: the stream keeps it
    errno = 0;
    stream.close();
    if (stream.fail())
      return Cat(path, ": cannot write geometry texture: writing ", temporary, " failed", errno != 0 ? Cat(": ", std::strerror(errno)) : "");
  } catch (const std::exception& e) {
    return Cat(path, ": cannot write geometry texture: ", e.what());
  }
  return {};
}

GeometryReadResult ReadGeometryExr(const std::string& path) {
  try {
    return ReadLayoutAndPixels(path);
  } catch (const std::exception& e) {
    // OpenEXR reports unreadable, truncated and non-EXR files by throwing (Iex::BaseExc).
    return Fail(Cat(path, ": cannot read geometry texture: ", e.what()));
  }
}

std::string ValidateGeometryTexture(const GeometryTexture& texture) {
  for (float value : texture.texels)
    if (!std::isfinite(value)) return "a texel value is not finite";
  for (int r = 0; r < texture.rows; ++r) {
    const float* h = texture.Texel(r, P9_GEOMETRY_HEADER_TEXEL);
    if (h[1] != static_cast<float>(P9_GEOMETRY_MODE_CONVEX) && h[1] != static_cast<float>(P9_GEOMETRY_MODE_CONCAVE))
      return Cat("row ", r, ": header mode ", h[1], " is neither convex (", P9_GEOMETRY_MODE_CONVEX, ") nor concave (", P9_GEOMETRY_MODE_CONCAVE, ")");
    const int per_item = h[1] == static_cast<float>(P9_GEOMETRY_MODE_CONVEX) ? kGeometryTexelsPerPlane : kGeometryTexelsPerTriangle;
    if (!(h[0] >= 0.0f) || h[0] != std::floor(h[0]) || h[0] > static_cast<float>((texture.width - 1) / per_item))
      return Cat("row ", r, ": header count ", h[0], " does not fit a row of ", texture.width, " texels");
    if (!(h[2] >= 0.0f) || h[2] != std::floor(h[2])) return Cat("row ", r, ": header flags ", h[2], " are not a non-negative integer");
    // Edges follow a convex row's planes; a concave row has none.
    const bool convex = per_item == kGeometryTexelsPerPlane;
    if (!(h[3] >= 0.0f) || h[3] != std::floor(h[3]) || (!convex && h[3] != 0.0f) ||
        h[0] * static_cast<float>(per_item) + h[3] * static_cast<float>(kGeometryTexelsPerEdge) > static_cast<float>(texture.width - 1))
      return Cat("row ", r, ": header edge count ", h[3], " does not fit a ", convex ? "convex" : "concave", " row of ", h[0], " items in ", texture.width,
                 " texels");
  }
  return {};
}

}  // namespace p9
