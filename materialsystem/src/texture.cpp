#include "texture.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/geometric.hpp>

#include "dxt.h"
#include "imagefiles.h"
#include "materialsystem/textureflags.h"
#include "tier1/strtools.h"

namespace p9 {

TextureBits BitsFromVtf(VtfFile&& vtf) {
  TextureBits bits;
  bits.width = vtf.width;
  bits.height = vtf.height;
  bits.faces = vtf.faces;
  bits.mips = vtf.mip_count;
  bits.frames = vtf.frames;
  bits.flags = vtf.flags;
  bits.format = vtf.format == VtfImageFormat::kRGBA16161616F ? ImageFormat::kRGBA16F : ImageFormat::kRGBA8;
  bits.gl_compressed = vtf.GlCompressedFormat();
  bits.surfaces = std::move(vtf.surfaces);
  return bits;
}

namespace {

Image HalfSize(const Image& src) {
  Image dst(std::max(1, src.width / 2), std::max(1, src.height / 2));
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x) {
      const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
      const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
      for (int c = 0; c < 4; ++c)
        dst.At(x, y)[c] = 0.25f * (src.At(x0, y0)[c] + src.At(x1, y0)[c] + src.At(x0, y1)[c] + src.At(x1, y1)[c]);
    }
  return dst;
}

bool HasAlpha(const Image& image) {
  for (std::size_t i = 3; i < image.pixels.size(); i += 4)
    if (image.pixels[i] < 1.0f) return true;
  return false;
}

}  // namespace

TextureBits BitsFromImages(std::vector<Image> images, bool no_mip, ImageFormat format) {
  TextureBits bits;
  bits.width = images[0].width;
  bits.height = images[0].height;
  bits.faces = static_cast<int>(images.size());
  bits.format = format;
  bits.mips = 1;
  if (!no_mip)
    while ((std::max(bits.width, bits.height) >> bits.mips) > 0) ++bits.mips;
  bits.surfaces.resize(static_cast<std::size_t>(bits.mips * bits.faces));
  for (int face = 0; face < bits.faces; ++face) {
    if (HasAlpha(images[static_cast<std::size_t>(face)])) bits.flags |= TEXTUREFLAGS_EIGHTBITALPHA;
    for (int mip = 0; mip < bits.mips; ++mip) {
      VtfSurface& surface = bits.Surface(0, mip, face);
      surface.image = mip == 0 ? std::move(images[static_cast<std::size_t>(face)]) : HalfSize(bits.Surface(0, mip - 1, face).image);
      surface.width = surface.image.width;
      surface.height = surface.image.height;
    }
  }
  return bits;
}

CTexture::CTexture(IShaderAPI& api, std::string name, Kind kind, std::uint32_t flags, TextureBits bits)
    : api_(api), name_(std::move(name)), kind_(kind), flags_(flags | bits.flags), bits_(std::move(bits)) {
  CreateHandlesAndUpload();
}

void CTexture::CreateHandlesAndUpload() {
  const TextureType type = bits_.faces == 6 ? TextureType::kCube : TextureType::k2D;
  for (int frame = 0; frame < bits_.frames; ++frame)
    handles_.push_back(api_.CreateTexture({name_, type, bits_.format, bits_.width, bits_.height, bits_.mips, false}));
  Upload();
}

void CTexture::Replace(Kind kind, std::uint32_t flags, TextureBits bits) {
  for (const auto handle : handles_) api_.DeleteTexture(handle);
  handles_.clear();
  kind_ = kind;
  flags_ = flags | bits.flags;
  bits_ = std::move(bits);
  CreateHandlesAndUpload();
}

CTexture::CTexture(IShaderAPI& api, std::string name, TextureType type, ImageFormat format, int width, int height,
                   std::uint32_t flags, bool depth)
    : api_(api), name_(std::move(name)), kind_(Kind::kRenderTarget), flags_(flags | TEXTUREFLAGS_RENDERTARGET) {
  bits_.width = width;
  bits_.height = height;
  bits_.faces = type == TextureType::kCube ? 6 : 1;
  bits_.format = format;
  handles_.push_back(api_.CreateTexture({name_, type, format, width, height, 1, true}));
  if (depth) depth_ = api_.CreateTexture({name_ + "_depth", TextureType::k2D, ImageFormat::kDepth24, width, height, 1, true});
  if (format == ImageFormat::kDepth24) flags_ |= TEXTUREFLAGS_DEPTHRENDERTARGET;
}

CTexture::~CTexture() {
  for (const auto handle : handles_) api_.DeleteTexture(handle);
  if (depth_ != INVALID_SHADERAPI_TEXTURE_HANDLE) api_.DeleteTexture(depth_);
  if (regenerator_ != nullptr) regenerator_->Release();
}

void CTexture::Upload() {
  for (int frame = 0; frame < bits_.frames; ++frame)
    for (int mip = 0; mip < bits_.mips; ++mip)
      for (int face = 0; face < bits_.faces; ++face) {
        const VtfSurface& surface = bits_.Surface(frame, mip, face);
        const auto handle = handles_[static_cast<std::size_t>(frame)];
        if (bits_.gl_compressed != 0)
          api_.UploadCompressedTexture(handle, face, mip, bits_.gl_compressed, surface.blocks, surface.width, surface.height);
        else
          api_.UploadTexture(handle, face, mip, surface.image);
      }
}

bool CTexture::IsTranslucent() const { return (flags_ & (TEXTUREFLAGS_ONEBITALPHA | TEXTUREFLAGS_EIGHTBITALPHA)) != 0; }

bool CTexture::IsNormalMap() const { return (flags_ & (TEXTUREFLAGS_NORMAL | TEXTUREFLAGS_SSBUMP)) != 0; }

bool CTexture::SaveToFile(const char* file_name) {
  Image image;
  if (kind_ == Kind::kRenderTarget) {
    if (bits_.format == ImageFormat::kDepth24) return false;
    image = api_.ReadRenderTarget(handles_[0], 0);
  } else if (bits_.gl_compressed == 0) {
    image = bits_.Surface(0, 0, 0).image;
  } else {
    const VtfSurface& surface = bits_.Surface(0, 0, 0);
    image = DecodeDxt(bits_.gl_compressed, surface.blocks, surface.width, surface.height);
  }
  if (image.width == 0) return false;
  return WriteImageFile(file_name, image).empty();
}

void CTexture::DecrementReferenceCount() {
  if (references_ > 0) --references_;
}

void CTexture::SetTextureRegenerator(ITextureRegenerator* regenerator) {
  if (regenerator_ != nullptr && regenerator_ != regenerator) regenerator_->Release();
  regenerator_ = regenerator;
}

void CTexture::Download() {
  if (kind_ == Kind::kRenderTarget) return;
  if (regenerator_ != nullptr && bits_.gl_compressed == 0)
    for (int face = 0; face < bits_.faces; ++face) {
      regenerator_->RegenerateTextureBits(this, bits_.Surface(0, 0, face).image);
      for (int mip = 1; mip < bits_.mips; ++mip) bits_.Surface(0, mip, face).image = HalfSize(bits_.Surface(0, mip - 1, face).image);
    }
  Upload();
}

ShaderAPITextureHandle_t CTexture::GetTextureHandle(int frame) const {
  if (handles_.empty()) return INVALID_SHADERAPI_TEXTURE_HANDLE;
  const auto count = static_cast<int>(handles_.size());
  return handles_[static_cast<std::size_t>(((frame % count) + count) % count)];
}

glm::vec3 ToUnitBox(const ObbMatrix& matrix, const glm::vec3& point) {
  const glm::vec4 p(point, 1.0f);
  return {glm::dot(matrix[0], p), glm::dot(matrix[1], p), glm::dot(matrix[2], p)};
}

bool CCubemapTexture::IsPointInPriorityVolume(const glm::vec3& point) const {
  switch (params_.influence) {
    case PriorityVolume::kNone: return false;
    case PriorityVolume::kSphere: return glm::length(point - params_.origin) <= params_.influence_radius;
    case PriorityVolume::kObb: {
      const glm::vec3 unit = ToUnitBox(params_.influence_obb, point);
      return glm::all(glm::greaterThanEqual(unit, glm::vec3(0.0f))) && glm::all(glm::lessThanEqual(unit, glm::vec3(1.0f)));
    }
  }
  return false;
}

ICubemapTexture* GetCubemapInterface(ITexture* texture) { return dynamic_cast<ICubemapTexture*>(texture); }

std::string_view ParallaxModeName(ParallaxMode mode) {
  switch (mode) {
    case ParallaxMode::kNone: return "none";
    case ParallaxMode::kSphere: return "sphere";
    case ParallaxMode::kAabb: return "aabb";
    case ParallaxMode::kObb: return "obb";
    case ParallaxMode::kConvex: return "convex";
    case ParallaxMode::kConcave: return "concave";
  }
  return "none";
}

std::optional<ParallaxMode> ParseParallaxMode(std::string_view name) {
  constexpr ParallaxMode kModes[] = {ParallaxMode::kNone, ParallaxMode::kSphere, ParallaxMode::kAabb,
                                     ParallaxMode::kObb,  ParallaxMode::kConvex, ParallaxMode::kConcave};
  for (ParallaxMode m : kModes)
    if (EqualsIgnoreCase(name, ParallaxModeName(m))) return m;
  return std::nullopt;
}

}  // namespace p9
