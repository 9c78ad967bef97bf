// CMaterialSystem: the texture cache (Source: CTextureManager in texturemanager.cpp).
#include "materialsystem/imaterialsystem.h"

#include <cstdio>
#include <map>
#include <set>

#include "cmaterialsystem.h"
#include "texture.h"
#include "textureloader.h"
#include "texturesearch.h"

namespace p9 {
namespace {

constexpr int kErrorTextureSize = 32;
constexpr int kErrorCheckSize = 4;

// Pink (255, 0, 255) and black checks, as Source's error texture; `faces` 6 makes a cube.
TextureBits ErrorTextureBits(int faces = 1) {
  Image image(kErrorTextureSize, kErrorTextureSize);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool pink = ((x / kErrorCheckSize + y / kErrorCheckSize) & 1) == 0;
      float* p = image.At(x, y);
      p[0] = p[2] = pink ? 1.0f : 0.0f;
      p[1] = 0.0f;
      p[3] = 1.0f;
    }
  return BitsFromImages(std::vector<Image>(static_cast<std::size_t>(faces), image), true, ImageFormat::kRGBA8);
}

}  // namespace

void CMaterialSystem::Warning(const std::string& message) {
  ++warnings_;
  if (warning_handler_)
    warning_handler_(message);
  else
    std::fprintf(stderr, "materialsystem: warning: %s\n", message.c_str());
}

ITexture* CMaterialSystem::Existing(const std::string& key, std::string_view name, bool (ITexture::*same_kind)() const) {
  const auto it = textures_.find(key);
  if (it == textures_.end()) return nullptr;
  if (!(it->second.get()->*same_kind)())
    Warning("texture '" + std::string(name) + "' already exists as another kind of texture; returning it unchanged");
  return it->second.get();
}

ITexture* CMaterialSystem::FindTexture(std::string_view name, std::string_view group, bool complain, int additional_creation_flags) {
  const auto flags = static_cast<std::uint32_t>(additional_creation_flags);
  const bool parallax = (flags & TEXTUREFLAGS_PARALLAX_CUBEMAP) != 0;
  const std::string normalized = NormalizeTextureName(name);
  const std::string key = ToLower(normalized) + (parallax ? kParallaxSuffix : "");
  if (const auto it = textures_.find(key); it != textures_.end()) return it->second.get();
  LoadResult loaded = p9::LoadTexture(filesystem_, normalized, flags);  // the loader, not IShaderInit::LoadTexture
  if (loaded.status != LoadStatus::kOk) {
    if (complain && warned_.insert(key).second)
      Warning(loaded.status == LoadStatus::kError
                  ? "texture '" + std::string(name) + "' (" + std::string(group) + "): " + loaded.error + "; using the error texture"
                  : "texture '" + std::string(name) + "' (" + std::string(group) + ") not found in any search path; using the error texture");
    if (!parallax) return GetErrorTexture();
    // The cubemap's parallax data must reach the shader even before its faces are built (map load
    // runs before buildcubemaps): an error-checker cube that still carries ICubemapTexture.
    auto cubemap = std::make_unique<CCubemapTexture>(api_, normalized, CTexture::Kind::kError, flags | TEXTUREFLAGS_ENVMAP,
                                                     ErrorTextureBits(6));
    return textures_.emplace(key, std::move(cubemap)).first->second.get();
  }
  std::unique_ptr<CTexture> texture;
  if (parallax)
    texture = std::make_unique<CCubemapTexture>(api_, normalized, CTexture::Kind::kFile, flags, std::move(loaded.bits));
  else
    texture = std::make_unique<CTexture>(api_, normalized, CTexture::Kind::kFile, flags, std::move(loaded.bits));
  return textures_.emplace(key, std::move(texture)).first->second.get();
}

bool CMaterialSystem::ReloadTexture(ITexture* texture) {
  auto* ctexture = dynamic_cast<CTexture*>(texture);
  if (ctexture == nullptr || texture->IsRenderTarget() || texture->IsProcedural() || texture == error_texture_.get()) return false;
  LoadResult loaded = p9::LoadTexture(filesystem_, texture->GetName(), texture->GetFlags() & ~TEXTUREFLAGS_EIGHTBITALPHA);
  if (loaded.status != LoadStatus::kOk) {
    Warning("texture '" + std::string(texture->GetName()) + "' could not be reloaded: " +
            (loaded.status == LoadStatus::kError ? loaded.error : std::string("not found in any search path")));
    return false;
  }
  ctexture->Replace(CTexture::Kind::kFile, texture->GetFlags() & ~TEXTUREFLAGS_EIGHTBITALPHA, std::move(loaded.bits));
  return true;
}

ITexture* CMaterialSystem::CreateProceduralTexture(std::string_view name, std::string_view /*group*/, int width, int height,
                                                   ImageFormat format, int flags) {
  const auto texture_flags = static_cast<std::uint32_t>(flags) | TEXTUREFLAGS_PROCEDURAL;
  const std::string key = ToLower(NormalizeTextureName(name));
  if (ITexture* existing = Existing(key, name, &ITexture::IsProcedural)) return existing;
  const int faces = (texture_flags & TEXTUREFLAGS_ENVMAP) != 0 ? 6 : 1;
  TextureBits bits = BitsFromImages(std::vector<Image>(static_cast<std::size_t>(faces), Image(width, height)),
                                    (texture_flags & TEXTUREFLAGS_NOMIP) != 0, format);
  auto texture = std::make_unique<CTexture>(api_, std::string(name), CTexture::Kind::kProcedural, texture_flags, std::move(bits));
  auto& slot = textures_[key];
  slot = std::move(texture);
  return slot.get();
}

ITexture* CMaterialSystem::CreateNamedRenderTargetTextureEx(std::string_view name, int width, int height, RenderTargetSizeMode_t /*size_mode*/,
                                                            ImageFormat format, MaterialRenderTargetDepth_t depth,
                                                            std::uint32_t texture_flags, std::uint32_t render_target_flags) {
  const std::string key = ToLower(NormalizeTextureName(name));
  if (ITexture* existing = Existing(key, name, &ITexture::IsRenderTarget)) return existing;
  if ((render_target_flags & CREATERENDERTARGETFLAGS_HDR) != 0 && format == ImageFormat::kRGBA8) format = ImageFormat::kRGBA16F;
  if (depth == MATERIAL_RT_DEPTH_ONLY) format = ImageFormat::kDepth24;
  const TextureType type = (texture_flags & TEXTUREFLAGS_ENVMAP) != 0 ? TextureType::kCube : TextureType::k2D;
  const bool separate_depth = depth == MATERIAL_RT_DEPTH_SHARED || depth == MATERIAL_RT_DEPTH_SEPARATE;
  auto texture = std::make_unique<CTexture>(api_, std::string(name), type, format, width, height, texture_flags, separate_depth);
  auto& slot = textures_[key];
  slot = std::move(texture);
  return slot.get();
}

ITexture* CMaterialSystem::GetErrorTexture() {
  if (!error_texture_)
    error_texture_ = std::make_unique<CTexture>(api_, "error", CTexture::Kind::kError, TEXTUREFLAGS_NOMIP | TEXTUREFLAGS_SINGLECOPY,
                                                ErrorTextureBits());
  return error_texture_.get();
}

int CMaterialSystem::UncacheUnusedTextures() {
  return static_cast<int>(std::erase_if(textures_, [](const auto& entry) { return entry.second->GetReferenceCount() == 0; }));
}

std::unique_ptr<IMaterialSystem> CreateMaterialSystem(IShaderAPI& api) { return std::make_unique<CMaterialSystem>(api); }

}  // namespace p9
