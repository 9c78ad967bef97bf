#include "bitmap/imageio.h"
#include "tier1/strtools.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace p9 {
namespace {

// Images are held as RGBA float (16 bytes a texel): 2^27 texels is 2 GiB, enough for a 4096-texel
// cube as a 4096 x 24576 strip, and the check comes before anything is allocated, so a 70-byte
// header claiming 16384 x 98304 is refused rather than thrown as std::bad_alloc.
constexpr std::size_t kMaxImageTexels = std::size_t{1} << 27;

OIIO::ImageBuf ToBuf(const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return buf;
}

std::string Extension(const std::string& path) { return ToLower(std::filesystem::path(path).extension().string()); }

}  // namespace

std::string StageImageFile(StagedFiles& files, const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options) {
  const std::string ext = Extension(path.string());
  const bool is_float = ext == ".exr" || ext == ".hdr";
  const bool eight_bit = ext == ".png" || ext == ".tga" || ext == ".jpg" || ext == ".jpeg";
  if (!is_float && !eight_bit)
    return path.string() + ": unsupported image extension '" + ext + "' (use .png, .tga, .jpg, .exr or .hdr)";
  if (image.width <= 0 || image.height <= 0) return path.string() + ": refusing to write an empty image";
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    return path.string() + ": image of " + std::to_string(image.width) + "x" + std::to_string(image.height) + " has " +
           std::to_string(image.pixels.size()) + " floats, not 4 per pixel";
  const int channels = ext == ".hdr" || ext == ".jpg" || ext == ".jpeg" ? 3 : 4;  // formats without alpha
  // The temporary keeps the extension, so OpenImageIO picks the format from it.
  const std::string temp = files.StagePath(path).string();
  OIIO::ImageSpec spec(image.width, image.height, channels,
                       eight_bit ? OIIO::TypeDesc::UINT8
                       : ext == ".exr" && options.exr == ExrPixels::kHalf ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  if (ext == ".exr") spec.attribute("compression", "zip");
  if (!options.textureformat.empty()) spec.attribute("textureformat", options.textureformat);
  auto out = OIIO::ImageOutput::create(temp);
  if (!out || !out->open(temp, spec)) return path.string() + ": cannot open for writing: " + OIIO::geterror();
  const std::size_t texels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const auto n = static_cast<std::size_t>(channels);
  bool ok = true;
  if (eight_bit) {
    std::vector<unsigned char> bytes(texels * n);
    for (std::size_t i = 0; i < bytes.size(); ++i)
      bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[i / n * 4 + i % n], 0.0f, 1.0f) * 255.0f));
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    // The first `n` of each pixel's four floats, read in place (OpenImageIO's pixel stride).
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data(), static_cast<OIIO::stride_t>(4 * sizeof(float)));
  }
  ok = out->close() && ok;
  if (!ok) {
    // Removed now, so a Commit after this failure fails too instead of installing a partial image.
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    return path.string() + ": write failed: " + out->geterror();
  }
  return {};
}

float LinearToSrgb(float linear) {
  const float v = linear > 0.0f ? std::min(linear, 1.0f) : 0.0f;  // NaN and negatives to 0
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float SrgbToLinear(float encoded) {
  const float v = std::clamp(encoded, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

Image DisplayEncode(const Image& linear, float tonemap_scale) {
  Image out = linear;
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = i % 4 == 3 ? std::clamp(out.pixels[i], 0.0f, 1.0f) : LinearToSrgb(out.pixels[i] * tonemap_scale);
  return out;
}

std::string WriteImageFile(const std::string& path, const Image& image) {
  StagedFiles files;
  if (std::string error = StageImageFile(files, path, image); !error.empty()) return error;
  return files.Commit();
}

std::string ReadImageFile(const std::string& path, Image& image, ImageFileInfo* info) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return path + ": cannot read image: " + OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = std::min(spec.nchannels, 4);  // RGBA; further channels are not read
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384 * 6 || channels < 1)
    return path + ": bad image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height);
  const std::size_t texels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  if (texels > kMaxImageTexels)
    return path + ": image " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " is too large to load (over " +
           std::to_string(kMaxImageTexels) + " texels)";
  const auto n = static_cast<std::size_t>(channels);
  std::vector<float> raw(texels * n);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data())) return path + ": " + in->geterror();
  image = Image(spec.width, spec.height);
  const bool grey = channels <= 2;
  for (std::size_t i = 0; i < texels; ++i) {
    const float* src = &raw[i * n];
    float* dst = &image.pixels[i * 4];
    dst[0] = src[0];
    dst[1] = grey ? src[0] : src[1];
    dst[2] = grey ? src[0] : src[2];
    dst[3] = channels == 2 ? src[1] : channels == 4 ? src[3] : 1.0f;
  }
  if (info) *info = {spec.format.is_floating_point(), spec.get_string_attribute("textureformat")};
  return {};
}

ImageDifference CompareImages(const Image& actual, const Image& expected, float tolerance) {
  ImageDifference diff;
  if (actual.width != expected.width || actual.height != expected.height) {
    diff.size_mismatch = true;
    diff.max_error = 1e30;
    return diff;
  }
  const auto result = OIIO::ImageBufAlgo::compare(ToBuf(actual), ToBuf(expected), tolerance, tolerance);
  diff.max_error = result.maxerror;
  diff.rms_error = result.rms_error;
  diff.failing_pixels = static_cast<int>(result.nfail);
  return diff;
}

Image DifferenceImage(const Image& actual, const Image& expected, float gain) {
  Image out(actual.width, actual.height);
  if (actual.width != expected.width || actual.height != expected.height) return out;
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = (i % 4 == 3) ? 1.0f : std::min(1.0f, std::fabs(actual.pixels[i] - expected.pixels[i]) * gain);
  return out;
}

}  // namespace p9
