// ITexture: Source 2013's public/materialsystem/itexture.h, the methods that apply to a
// headless GL device. Textures are owned by the material system and reference counted; the
// implementation is CTexture (materialsystem/src/texture.h).
#pragma once

#include <cstdint>
#include <string>

#include "shaderapi/image.h"
#include "shaderapi/types.h"

namespace p9 {

class ITexture;

// Source: ITextureRegenerator — fills a procedural texture's bits when it is (re)downloaded.
class ITextureRegenerator {
 public:
  virtual ~ITextureRegenerator() = default;
  virtual void RegenerateTextureBits(ITexture* texture, Image& bits) = 0;
  virtual void Release() {}
};

class ITexture {
 public:
  virtual const char* GetName() const = 0;
  // Size of the texture as authored (Source: the size texture coordinates map to) ...
  virtual int GetMappingWidth() const = 0;
  virtual int GetMappingHeight() const = 0;
  // ... and as uploaded (equal here: parallax9 applies no picmip / mat_picmip LOD).
  virtual int GetActualWidth() const = 0;
  virtual int GetActualHeight() const = 0;
  virtual int GetNumAnimationFrames() const = 0;
  // Source: true when the VTF has TEXTUREFLAGS_ONEBITALPHA or TEXTUREFLAGS_EIGHTBITALPHA.
  virtual bool IsTranslucent() const = 0;
  virtual bool IsMipmapped() const = 0;
  virtual std::uint32_t GetFlags() const = 0;
  virtual bool IsCubeMap() const = 0;
  virtual bool IsRenderTarget() const = 0;
  // True for the pink/black checker that stands in for a missing texture.
  virtual bool IsError() const = 0;
  virtual bool IsNormalMap() const = 0;
  virtual bool IsProcedural() const = 0;
  virtual bool IsVolumeTexture() const { return false; }
  // Writes face 0, mip 0 of frame 0 (PNG, TGA, JPEG, HDR or EXR by extension). Render targets
  // are read back from the device; DXT textures are decoded on the CPU. False for depth targets.
  [[nodiscard]] virtual bool SaveToFile(const char* file_name) = 0;
  virtual void IncrementReferenceCount() = 0;
  // Source keeps unreferenced textures cached until the material system uncaches them
  // (IMaterialSystem::UncacheUnusedTextures), and so does parallax9.
  virtual void DecrementReferenceCount() = 0;
  virtual int GetReferenceCount() const = 0;
  // Source: SetTextureRegenerator + Download(): procedural textures regenerate their bits.
  virtual void SetTextureRegenerator(ITextureRegenerator* regenerator) = 0;
  virtual void Download() = 0;
  // The device texture of an animation frame (Source: CTexture::GetTextureHandle(frame)).
  virtual ShaderAPITextureHandle_t GetTextureHandle(int frame = 0) const = 0;
  // The depth texture created with a render target (INVALID_SHADERAPI_TEXTURE_HANDLE if none).
  virtual ShaderAPITextureHandle_t GetDepthTextureHandle() const = 0;

 protected:
  virtual ~ITexture() = default;  // lifetime belongs to the material system, as in Source
};

}  // namespace p9
