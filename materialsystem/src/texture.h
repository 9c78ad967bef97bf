// CTexture (Source: materialsystem/ctexture.cpp) and CCubemapTexture, owned by CMaterialSystem.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "materialsystem/icubemaptexture.h"
#include "materialsystem/itexture.h"
#include "materialsystem/vtf.h"
#include "shaderapi/ishaderapi.h"

namespace p9 {

// Pixels of a texture as loaded: surfaces[(frame * mips + mip) * faces + face], mip 0 largest.
struct TextureBits {
  int width = 1;
  int height = 1;
  int faces = 1;  // 1 or 6 (D3DCUBEMAP_FACES order)
  int mips = 1;
  int frames = 1;
  std::uint32_t flags = 0;  // TEXTUREFLAGS_* from the file
  ImageFormat format = ImageFormat::kRGBA8;
  std::uint32_t gl_compressed = 0;  // S3TC internal format, 0 = uncompressed
  std::vector<VtfSurface> surfaces;

  VtfSurface& Surface(int frame, int mip, int face) { return surfaces[static_cast<std::size_t>((frame * mips + mip) * faces + face)]; }
};

TextureBits BitsFromVtf(VtfFile&& vtf);
// One frame, one face, `images.size()` faces of mip 0 plus a box-filtered chain unless `no_mip`.
TextureBits BitsFromImages(std::vector<Image> images, bool no_mip, ImageFormat format);

class CTexture : public ITexture {
 public:
  enum class Kind : std::uint8_t { kFile, kError, kProcedural, kRenderTarget };
  CTexture(IShaderAPI& api, std::string name, Kind kind, std::uint32_t flags, TextureBits bits);
  // A render target (Source: CTexture::InitRenderTarget); `depth` adds a depth texture.
  CTexture(IShaderAPI& api, std::string name, TextureType type, ImageFormat format, int width, int height,
           std::uint32_t flags, bool depth);
  ~CTexture() override;
  CTexture(const CTexture&) = delete;
  CTexture& operator=(const CTexture&) = delete;

  const char* GetName() const override { return name_.c_str(); }
  int GetMappingWidth() const override { return bits_.width; }
  int GetMappingHeight() const override { return bits_.height; }
  int GetActualWidth() const override { return bits_.width; }
  int GetActualHeight() const override { return bits_.height; }
  int GetNumAnimationFrames() const override { return bits_.frames; }
  bool IsTranslucent() const override;
  bool IsMipmapped() const override { return bits_.mips > 1; }
  std::uint32_t GetFlags() const override { return flags_; }
  bool IsCubeMap() const override { return bits_.faces == 6; }
  bool IsRenderTarget() const override { return kind_ == Kind::kRenderTarget; }
  bool IsError() const override { return kind_ == Kind::kError; }
  bool IsNormalMap() const override;
  bool IsProcedural() const override { return kind_ == Kind::kProcedural; }
  [[nodiscard]] bool SaveToFile(const char* file_name) override;
  void IncrementReferenceCount() override { ++references_; }
  void DecrementReferenceCount() override;
  int GetReferenceCount() const override { return references_; }
  void SetTextureRegenerator(ITextureRegenerator* regenerator) override;
  void Download() override;
  ShaderAPITextureHandle_t GetTextureHandle(int frame = 0) const override;
  ShaderAPITextureHandle_t GetDepthTextureHandle() const override { return depth_; }

  // New contents for a file texture under the same name (Source: ITexture::Download after the
  // file changed): device textures are recreated, pointers to this texture stay valid.
  void Replace(Kind kind, std::uint32_t flags, TextureBits bits);

 private:
  void CreateHandlesAndUpload();
  void Upload();

  IShaderAPI& api_;
  std::string name_;
  Kind kind_;
  std::uint32_t flags_;
  TextureBits bits_;
  std::vector<ShaderAPITextureHandle_t> handles_;  // one per animation frame
  ShaderAPITextureHandle_t depth_ = INVALID_SHADERAPI_TEXTURE_HANDLE;
  ITextureRegenerator* regenerator_ = nullptr;
  int references_ = 0;
};

class CCubemapTexture final : public CTexture, public ICubemapTexture {
 public:
  using CTexture::CTexture;
  const CubemapParallaxParams& GetParallaxParams() const override { return params_; }
  void SetParallaxParams(const CubemapParallaxParams& params) override { params_ = params, has_params_ = true; }
  bool HasParallaxParams() const override { return has_params_; }
  glm::vec3 GetSampleOrigin() const override { return params_.origin; }
  ParallaxMode GetParallaxMode() const override { return params_.mode; }
  bool AppliesTo(std::uint32_t geometry) const override { return (params_.apply_to & geometry) != 0; }
  bool IsPointInPriorityVolume(const glm::vec3& point) const override;
  bool MayApplyAt(const glm::vec3& point) const override { return !params_.require_inside || IsPointInPriorityVolume(point); }
  ITexture* GetTexture() override { return this; }
  ITexture* GetGeometryTexture() const override { return geometry_; }
  void SetGeometryTexture(ITexture* texture) override { geometry_ = texture; }

 private:
  CubemapParallaxParams params_;
  bool has_params_ = false;
  ITexture* geometry_ = nullptr;  // owned by the material system
};

}  // namespace p9
