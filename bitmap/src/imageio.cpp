#include "bitmap/imageio.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace p9 {
namespace {

OIIO::ImageBuf ToBuf(const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return buf;
}

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::string StageImageFile(StagedFiles& files, const std::filesystem::path& path, const Image& image, ExrPixels exr) {
  const std::string ext = Extension(path.string());
  if (ext != ".png" && ext != ".exr") return path.string() + ": unsupported image extension '" + ext + "' (use .png or .exr)";
  if (image.width <= 0 || image.height <= 0) return path.string() + ": refusing to write an empty image";
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    return path.string() + ": image of " + std::to_string(image.width) + "x" + std::to_string(image.height) + " has " +
           std::to_string(image.pixels.size()) + " floats, not 4 per pixel";
  // The temporary keeps the extension, so OpenImageIO picks the format from it.
  const std::string temp = files.StagePath(path).string();
  OIIO::ImageSpec spec(image.width, image.height, 4,
                       ext == ".png" ? OIIO::TypeDesc::UINT8 : exr == ExrPixels::kFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
  if (ext == ".exr") spec.attribute("compression", "zip");
  auto out = OIIO::ImageOutput::create(temp);
  if (!out || !out->open(temp, spec)) return path.string() + ": cannot open for writing: " + OIIO::geterror();
  bool ok = true;
  if (ext == ".png") {
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
      bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f));
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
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

std::string ReadImageFile(const std::string& path, Image& image) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return path + ": cannot read image: " + OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = spec.nchannels;
  std::vector<float> raw(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data())) return path + ": " + in->geterror();
  image = Image(spec.width, spec.height);
  for (std::size_t p = 0; p < static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height); ++p) {
    for (std::size_t c = 0; c < 4; ++c) {
      const bool have = c < static_cast<std::size_t>(channels);
      image.pixels[p * 4 + c] = have ? raw[p * static_cast<std::size_t>(channels) + c] : (c == 3 ? 1.0f : 0.0f);
    }
  }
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
