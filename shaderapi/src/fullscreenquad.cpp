#include "shaderapi/fullscreenquad.h"

namespace p9 {

MeshHandle CreateFullscreenQuad(IShaderAPI& api) {
  MeshDesc desc;
  desc.format = VERTEX_POSITION | VERTEX_TEXCOORD_SIZE(0, 2);
  desc.vertices = {-1, 1, 0.5f, 0, 0, 1, 1, 0.5f, 1, 0, 1, -1, 0.5f, 1, 1, -1, -1, 0.5f, 0, 1};
  desc.indices = {0, 1, 2, 0, 2, 3};  // clockwise on screen
  return api.CreateMesh(desc);
}

void BeginFullscreenPass(IShaderAPI& api, ShaderAPITextureHandle_t target) {
  api.SetRenderTarget(target, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  const float clear[4] = {0, 0, 0, 0};
  api.ClearBuffers(true, false, clear, 1.0f);
  ShadowState state;
  state.depth_test = false;
  state.depth_write = false;
  api.SetShadowState(state);
}

}  // namespace p9
