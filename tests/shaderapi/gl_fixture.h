// A fresh OSMesa device per test, with errors captured instead of printed.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "shaderapi/fullscreenquad.h"
#include "shaderapi/ishaderapi.h"
#include "shadercompile/shaderloader.h"
#include "testscene/testscene.h"

namespace p9 {

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    api = CreateShaderAPIOSMesa();
    api->SetErrorHandler([this](std::string_view message) { errors.emplace_back(message); });
  }

  ShaderHandle Vs(const std::string& glsl) { return CreateShaderFromGlsl(*api, "test_vs", ShaderStage::kVertex, glsl); }
  ShaderHandle Ps(const std::string& glsl) { return CreateShaderFromGlsl(*api, "test_ps", ShaderStage::kPixel, glsl); }

  // Renders a full-target quad with `ps` (and the pass-through vertex shader) into a fresh
  // size x size target of `format`, and reads it back.
  Image RenderQuad(ShaderHandle ps, ImageFormat format = ImageFormat::kRGBA8, int size = 4) {
    if (quad == kInvalidHandle) {
      quad = CreateFullscreenQuad(*api);
      passthrough = Vs(kFullscreenQuadVs);
    }
    const auto target = api->CreateTexture({"test_rt", TextureType::k2D, format, size, size, 1, true});
    BeginFullscreenPass(*api, target);
    api->SetVertexShader(passthrough);
    api->SetPixelShader(ps);
    api->Draw(quad);
    return api->ReadRenderTarget(target, 0);
  }

  std::unique_ptr<IShaderAPI> api;
  std::vector<std::string> errors;
  MeshHandle quad = kInvalidHandle;
  ShaderHandle passthrough = kInvalidHandle;
};

}  // namespace p9
