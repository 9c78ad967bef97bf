// The device side of the parallax suites that run GLSL one input per pixel (parallax_render_tests,
// parallax_truth_tests): an OSMesa device per test, pixel shaders compiled with the shader tree's
// include directories (parallax_glsl.h), RGBA32F input textures, one full-target draw into an
// RGBA32F target and its readback. Inputs are point-sampled, so pixel (x, y) of a draw reads
// texel (x, y) of every input and nothing is filtered.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "parallax_glsl.h"
#include "shaderapi/fullscreenquad.h"
#include "shaderapi/ishaderapi.h"
#include "shadercompile/shaderloader.h"

namespace p9::test {

// An RGBA32F texture a draw reads at `sampler` (point filtering, clamped).
struct FloatTextureInput {
  Sampler_t sampler = SHADER_SAMPLER0;
  int width = 1;
  int height = 1;
  std::vector<float> rgba;  // width * height * 4, row 0 first
};

// Pixel registers a draw sets: `values` holds 4 floats per register, from c`first` on.
struct PixelConstants {
  int first = 0;
  std::vector<float> values;
};

// One vec3 per texel (w = 0): input i is texel (i % width, i / width).
inline std::vector<float> Texels(std::span<const glm::vec3> inputs) {
  std::vector<float> rgba;
  rgba.reserve(inputs.size() * 4);
  for (const glm::vec3& v : inputs) rgba.insert(rgba.end(), {v.x, v.y, v.z, 0.0f});
  return rgba;
}

// The fixture: the device, its errors (every test must end without one), the pass-through vertex
// shader and the quad.
class DeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    api = CreateShaderAPIOSMesa();
    api->SetErrorHandler([this](std::string_view message) { device_errors.emplace_back(message); });
    vs = CreateShaderFromGlsl(*api, "fullscreen_vs", ShaderStage::kVertex, kFullscreenQuadVs);
    quad = CreateFullscreenQuad(*api);
  }
  void TearDown() override { EXPECT_TRUE(device_errors.empty()) << device_errors.front(); }

  // A pixel shader from GLSL that may include common/*.inc and texturepack/geometry_texel.inc;
  // throws with the compiler's diagnostics when it does not compile.
  ShaderHandle PixelShader(const std::string& name, const std::string& glsl,
                           std::vector<std::pair<std::string, std::string>> defines = {}) {
    return CreateParallaxShader(*api, name, ShaderStage::kPixel, glsl, std::move(defines));
  }

  // Runs `ps` over a width x height RGBA32F target with `textures` bound and `constants` set;
  // returns the target's pixels, row-major (pixel (x, y) at y * width + x).
  std::vector<glm::vec4> Draw(ShaderHandle ps, int width, int height, std::span<const FloatTextureInput> textures,
                              const PixelConstants& constants) {
    const ShaderAPITextureHandle_t target = Target(width, height);
    BeginFullscreenPass(*api, target);
    std::vector<ShaderAPITextureHandle_t> bound;
    for (const FloatTextureInput& t : textures) {
      bound.push_back(Upload(t));
      api->SetSamplerState(t.sampler, PointSampler());
      api->BindTexture(t.sampler, bound.back());
    }
    api->SetPixelShaderConstant(constants.first, constants.values.data(), static_cast<int>(constants.values.size() / 4));
    api->SetVertexShader(vs);
    api->SetPixelShader(ps);
    api->Draw(quad);
    const Image image = api->ReadRenderTarget(target, 0);
    for (ShaderAPITextureHandle_t t : bound) api->DeleteTexture(t);  // unbinds it too
    std::vector<glm::vec4> out;
    out.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) out.emplace_back(image.At(x, y)[0], image.At(x, y)[1], image.At(x, y)[2], image.At(x, y)[3]);
    return out;
  }

  std::unique_ptr<IShaderAPI> api;
  std::vector<std::string> device_errors;
  ShaderHandle vs{};
  MeshHandle quad{};

 private:
  static SamplerState PointSampler() {
    SamplerState point;
    point.min_filter = point.mag_filter = TextureFilter::kPoint;
    point.mip_filter = TextureFilter::kNone;
    point.address_u = point.address_v = TextureAddress::kClamp;
    return point;
  }

  ShaderAPITextureHandle_t Upload(const FloatTextureInput& t) {
    const auto texture = api->CreateTexture({"input", TextureType::k2D, ImageFormat::kRGBA32F, t.width, t.height, 1, false});
    Image image(t.width, t.height);
    image.pixels = t.rgba;
    api->UploadTexture(texture, 0, 0, image);
    return texture;
  }

  // One target per size, kept for the test's draws (it stays bound between them).
  ShaderAPITextureHandle_t Target(int width, int height) {
    auto [it, made] = targets_.try_emplace({width, height}, INVALID_SHADERAPI_TEXTURE_HANDLE);
    if (made) it->second = api->CreateTexture({"target", TextureType::k2D, ImageFormat::kRGBA32F, width, height, 1, true});
    return it->second;
  }

  std::map<std::pair<int, int>, ShaderAPITextureHandle_t> targets_;
};

}  // namespace p9::test
