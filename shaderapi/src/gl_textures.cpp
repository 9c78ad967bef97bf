// Textures, samplers, render targets and readback of CShaderAPIOSMesa.
#include <cmath>

#include "osmesa_device.h"

namespace p9 {
namespace {

struct GlFormat {
  GLenum internal_format;
  GLenum format;
  GLenum type;
};

// Exhaustive switch without default: a new ImageFormat must be mapped here.
GlFormat ToGl(ImageFormat format) {
  switch (format) {
    // RGBA8 is stored as sRGB so D3DSAMP_SRGBTEXTURE can be a per-sampler choice
    // (GL_EXT_texture_sRGB_decode); with decoding skipped it reads exactly like GL_RGBA8.
    case ImageFormat::kRGBA8: return {GL_SRGB8_ALPHA8, GL_RGBA, GL_FLOAT};
    case ImageFormat::kRGBA16F: return {GL_RGBA16F, GL_RGBA, GL_FLOAT};
    case ImageFormat::kRGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
    case ImageFormat::kDepth24: return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT};
  }
  return {GL_RGBA8, GL_RGBA, GL_FLOAT};
}

GLint ToGl(TextureAddress address) {
  switch (address) {
    case TextureAddress::kWrap: return GL_REPEAT;
    case TextureAddress::kMirror: return GL_MIRRORED_REPEAT;
    case TextureAddress::kClamp: return GL_CLAMP_TO_EDGE;
    case TextureAddress::kBorder: return GL_CLAMP_TO_BORDER;
  }
  return GL_REPEAT;
}

// D3D9 splits min and mip filters; GL combines them into one enum.
GLint MinFilter(TextureFilter min, TextureFilter mip) {
  const bool linear = min != TextureFilter::kPoint && min != TextureFilter::kNone;
  switch (mip) {
    case TextureFilter::kNone: return linear ? GL_LINEAR : GL_NEAREST;
    case TextureFilter::kPoint: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case TextureFilter::kLinear:
    case TextureFilter::kAnisotropic: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

// The sRGB variant of an S3TC format (GL_EXT_texture_sRGB); other formats are kept.
GLenum SrgbStorage(GLenum format) {
  switch (format) {
    case 0x83F0: return 0x8C4C;  // COMPRESSED_RGB_S3TC_DXT1 -> COMPRESSED_SRGB_S3TC_DXT1
    case 0x83F1: return 0x8C4D;  // RGBA DXT1 -> SRGB_ALPHA DXT1
    case 0x83F2: return 0x8C4E;  // DXT3
    case 0x83F3: return 0x8C4F;  // DXT5
    default: return format;
  }
}

int FullMipCount(int width, int height) {
  int levels = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

}  // namespace

GlTexture* CShaderAPIOSMesa::FindTexture(ShaderAPITextureHandle_t texture, const char* what) {
  auto it = textures_.find(texture);
  if (it != textures_.end()) return &it->second;
  Error(std::string(what) + ": unknown texture handle " + std::to_string(texture));
  return nullptr;
}

ShaderAPITextureHandle_t CShaderAPIOSMesa::CreateTexture(const TextureDesc& desc) {
  if (desc.width <= 0 || desc.height <= 0 || desc.width > 16384 || desc.height > 16384 ||
      (desc.type == TextureType::kCube && desc.width != desc.height)) {
    Error("CreateTexture '" + desc.name + "': invalid size " + std::to_string(desc.width) + "x" + std::to_string(desc.height));
    return INVALID_SHADERAPI_TEXTURE_HANDLE;
  }
  GlTexture texture;
  texture.desc = desc;
  texture.levels = desc.mip_levels <= 0 ? FullMipCount(desc.width, desc.height) : desc.mip_levels;
  texture.internal_format = ToGl(desc.format).internal_format;
  gl_.CreateTextures(desc.type == TextureType::kCube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, 1, &texture.id);
  gl_.TextureStorage2D(texture.id, texture.levels, texture.internal_format, desc.width, desc.height);
  if (desc.format == ImageFormat::kDepth24) gl_.TextureParameteri(texture.id, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  if (gl_.GetError() != GL_NO_ERROR) {
    gl_.DeleteTextures(1, &texture.id);
    Error("CreateTexture '" + desc.name + "': GL rejected the storage");
    return INVALID_SHADERAPI_TEXTURE_HANDLE;
  }
  const ShaderAPITextureHandle_t handle = next_handle_++;
  textures_.emplace(handle, std::move(texture));
  return handle;
}

void CShaderAPIOSMesa::UploadTexture(ShaderAPITextureHandle_t handle, int face, int mip, const Image& image) {
  GlTexture* texture = FindTexture(handle, "UploadTexture");
  if (texture == nullptr) return;
  const int faces = texture->desc.type == TextureType::kCube ? 6 : 1;
  const int expected_w = std::max(1, texture->desc.width >> mip);
  const int expected_h = std::max(1, texture->desc.height >> mip);
  if (face < 0 || face >= faces || mip < 0 || mip >= texture->levels || image.width != expected_w ||
      image.height != expected_h || image.pixels.size() != static_cast<std::size_t>(expected_w * expected_h * 4)) {
    Error("UploadTexture '" + texture->desc.name + "': face " + std::to_string(face) + " mip " + std::to_string(mip) +
          " with a " + std::to_string(image.width) + "x" + std::to_string(image.height) + " image does not fit");
    return;
  }
  const GlFormat format = ToGl(texture->desc.format);
  // RGBA8 storage is sRGB-encoded (see ToGl): upload bytes, which GL stores unconverted, so a
  // non-decoding read returns exactly the given values.
  std::vector<unsigned char> bytes;
  GLenum type = format.type;
  const void* data = image.pixels.data();
  if (texture->desc.format == ImageFormat::kRGBA8) {
    bytes.resize(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
      bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f));
    type = GL_UNSIGNED_BYTE;
    data = bytes.data();
  }
  if (faces == 6)
    gl_.TextureSubImage3D(texture->id, mip, 0, 0, face, expected_w, expected_h, 1, format.format, type, data);
  else
    gl_.TextureSubImage2D(texture->id, mip, 0, 0, expected_w, expected_h, format.format, type, data);
}

void CShaderAPIOSMesa::UploadCompressedTexture(ShaderAPITextureHandle_t handle, int face, int mip, std::uint32_t gl_internal_format,
                                               std::span<const std::byte> blocks, int width, int height) {
  GlTexture* texture = FindTexture(handle, "UploadCompressedTexture");
  if (texture == nullptr) return;
  // S3TC is stored as its sRGB variant, as RGBA8 is (see ToGl), so D3DSAMP_SRGBTEXTURE decides
  // whether a read decodes it; the blocks are the same bytes either way.
  gl_internal_format = SrgbStorage(gl_internal_format);
  if (gl_internal_format != texture->internal_format) {
    // Compressed storage must be allocated with its own format: recreate the texture once.
    gl_.DeleteTextures(1, &texture->id);
    applied_units_.fill(kUnknownTexture);
    gl_.CreateTextures(texture->desc.type == TextureType::kCube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, 1, &texture->id);
    texture->internal_format = gl_internal_format;
    gl_.TextureStorage2D(texture->id, texture->levels, gl_internal_format, texture->desc.width, texture->desc.height);
  }
  const auto size = static_cast<GLsizei>(blocks.size());
  if (texture->desc.type == TextureType::kCube)
    gl_.CompressedTextureSubImage3D(texture->id, mip, 0, 0, face, width, height, 1, gl_internal_format, size, blocks.data());
  else
    gl_.CompressedTextureSubImage2D(texture->id, mip, 0, 0, width, height, gl_internal_format, size, blocks.data());
  if (gl_.GetError() != GL_NO_ERROR) Error("UploadCompressedTexture '" + texture->desc.name + "': GL rejected the blocks");
}

void CShaderAPIOSMesa::DeleteTexture(ShaderAPITextureHandle_t handle) {
  GlTexture* texture = FindTexture(handle, "DeleteTexture");
  if (texture == nullptr) return;
  gl_.DeleteTextures(1, &texture->id);
  applied_units_.fill(kUnknownTexture);  // GL unbound the name and may hand it out again
  for (auto it = framebuffers_.begin(); it != framebuffers_.end();) {
    if (std::get<0>(it->first) == handle || std::get<2>(it->first) == handle) {
      gl_.DeleteFramebuffers(1, &it->second);
      it = framebuffers_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& bound : bound_textures_)
    if (bound == handle) bound = INVALID_SHADERAPI_TEXTURE_HANDLE;
  textures_.erase(handle);
}

void CShaderAPIOSMesa::BindTexture(Sampler_t stage, ShaderAPITextureHandle_t texture) {
  if (stage < 0 || stage >= kPixelSamplers) {
    Error("BindTexture: sampler " + std::to_string(static_cast<int>(stage)) + " is outside s0..s15");
    return;
  }
  bound_textures_[static_cast<std::size_t>(stage)] = texture;
}

void CShaderAPIOSMesa::BindVertexTexture(VertexTextureSampler_t stage, ShaderAPITextureHandle_t texture) {
  if (stage < 0 || stage >= kVertexSamplers) {
    Error("BindVertexTexture: vertex sampler " + std::to_string(static_cast<int>(stage)) + " is outside 0..3");
    return;
  }
  bound_textures_[static_cast<std::size_t>(kVertexSamplerUnitBase + stage)] = texture;
}

void CShaderAPIOSMesa::SetSamplerState(Sampler_t stage, const SamplerState& state) {
  if (stage < 0 || stage >= kPixelSamplers) {
    Error("SetSamplerState: sampler " + std::to_string(static_cast<int>(stage)) + " is outside s0..s15");
    return;
  }
  const auto s = static_cast<std::size_t>(stage);
  if (sampler_states_[s] == state) return;
  sampler_states_[s] = state;
  sampler_dirty_[s] = true;
}

void CShaderAPIOSMesa::ApplySamplers() {
  for (std::size_t s = 0; s < sampler_states_.size(); ++s) {
    if (sampler_dirty_[s]) {
      const SamplerState& st = sampler_states_[s];
      const GLuint id = sampler_objects_[s];
      gl_.SamplerParameteri(id, GL_TEXTURE_MIN_FILTER, MinFilter(st.min_filter, st.mip_filter));
      gl_.SamplerParameteri(id, GL_TEXTURE_MAG_FILTER, st.mag_filter == TextureFilter::kPoint ? GL_NEAREST : GL_LINEAR);
      gl_.SamplerParameteri(id, GL_TEXTURE_WRAP_S, ToGl(st.address_u));
      gl_.SamplerParameteri(id, GL_TEXTURE_WRAP_T, ToGl(st.address_v));
      gl_.SamplerParameteri(id, GL_TEXTURE_WRAP_R, ToGl(st.address_w));
      gl_.SamplerParameterfv(id, GL_TEXTURE_BORDER_COLOR, st.border_color.data());
      gl_.SamplerParameteri(id, GL_TEXTURE_SRGB_DECODE_EXT, st.srgb_read ? GL_DECODE_EXT : GL_SKIP_DECODE_EXT);
      gl_.SamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, st.min_filter == TextureFilter::kAnisotropic ? st.max_anisotropy : 1.0f);
      sampler_dirty_[s] = false;
    }
  }
  // Only units whose GL texture changed are rebound (redundant-state filtering, as for shadow
  // state); sampler objects are bound once at creation.
  for (std::size_t unit = 0; unit < bound_textures_.size(); ++unit) {
    auto it = textures_.find(bound_textures_[unit]);
    const GLuint id = it == textures_.end() ? 0 : it->second.id;
    if (applied_units_[unit] == id) continue;
    gl_.BindTextureUnit(static_cast<GLuint>(unit), id);
    applied_units_[unit] = id;
    ++stats_.texture_binds;
  }
}

GLuint CShaderAPIOSMesa::FramebufferFor(ShaderAPITextureHandle_t color, int face, ShaderAPITextureHandle_t depth) {
  const auto key = std::make_tuple(color, face, depth);
  if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return it->second;
  GlTexture* color_texture = FindTexture(color, "SetRenderTarget");
  if (color_texture == nullptr) return 0;
  GLuint fbo = 0;
  gl_.CreateFramebuffers(1, &fbo);
  if (color_texture->desc.type == TextureType::kCube)
    gl_.NamedFramebufferTextureLayer(fbo, GL_COLOR_ATTACHMENT0, color_texture->id, 0, face);
  else
    gl_.NamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color_texture->id, 0);
  if (depth != INVALID_SHADERAPI_TEXTURE_HANDLE) {
    if (GlTexture* depth_texture = FindTexture(depth, "SetRenderTarget (depth)"))
      gl_.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth_texture->id, 0);
  }
  if (gl_.CheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    Error("SetRenderTarget: '" + color_texture->desc.name + "' cannot be rendered to (incomplete framebuffer)");
    gl_.DeleteFramebuffers(1, &fbo);
    return 0;
  }
  framebuffers_.emplace(key, fbo);
  return fbo;
}

void CShaderAPIOSMesa::SetRenderTarget(ShaderAPITextureHandle_t color, int face, ShaderAPITextureHandle_t depth) {
  if (color == INVALID_SHADERAPI_TEXTURE_HANDLE) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.Viewport(0, 0, default_width_, default_height_);
    return;
  }
  GlTexture* texture = FindTexture(color, "SetRenderTarget");
  if (texture == nullptr) return;
  if (!texture->desc.render_target || face < 0 || face >= (texture->desc.type == TextureType::kCube ? 6 : 1)) {
    Error("SetRenderTarget: '" + texture->desc.name + "' face " + std::to_string(face) + " is not a render target");
    return;
  }
  const GLuint fbo = FramebufferFor(color, face, depth);
  if (fbo == 0) return;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl_.Viewport(0, 0, texture->desc.width, texture->desc.height);
}

void CShaderAPIOSMesa::SetViewport(int x, int y, int width, int height) { gl_.Viewport(x, y, width, height); }

void CShaderAPIOSMesa::ClearBuffers(bool color, bool depth, const float rgba[4], float z) {
  GLbitfield mask = 0;
  if (color) {
    gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl_.ClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    mask |= GL_COLOR_BUFFER_BIT;
  }
  if (depth) {
    gl_.DepthMask(GL_TRUE);
    gl_.ClearDepth(z);
    mask |= GL_DEPTH_BUFFER_BIT;
  }
  gl_.Clear(mask);
  shadow_applied_once_ = false;  // the masks were touched; re-apply the shadow state next draw
}

Image CShaderAPIOSMesa::ReadRenderTarget(ShaderAPITextureHandle_t handle, int face) {
  if (handle == INVALID_SHADERAPI_TEXTURE_HANDLE) {
    Image image(default_width_, default_height_);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, default_width_, default_height_, GL_RGBA, GL_FLOAT, image.pixels.data());
    return image;
  }
  GlTexture* texture = FindTexture(handle, "ReadRenderTarget");
  if (texture == nullptr) return {};
  const int faces = texture->desc.type == TextureType::kCube ? 6 : 1;
  if (face < 0 || face >= faces || texture->desc.format == ImageFormat::kDepth24) {
    Error("ReadRenderTarget: '" + texture->desc.name + "' face " + std::to_string(face) + " cannot be read back");
    return {};
  }
  Image image(texture->desc.width, texture->desc.height);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  const auto bytes = static_cast<GLsizei>(image.pixels.size() * sizeof(float));
  gl_.GetTextureSubImage(texture->id, 0, 0, 0, face, image.width, image.height, 1, GL_RGBA, GL_FLOAT, bytes, image.pixels.data());
  return image;
}

}  // namespace p9
