// The shader system in Source's shape (public/materialsystem/ishader.h, shaderlib/):
//
//   IShader        a shader: parameter declarations, InitShaderParams, InitShaderInstance and
//                  DrawElements, which runs twice in Source's way — with an IShaderShadow while
//                  the material is snapshotted (once, and again after a var changes) and with
//                  IShaderDynamicAPI on every draw.
//   IShaderShadow  what a snapshot records: render state, enabled samplers, the vertex format
//                  and the shaders with their static combos.
//   IShaderDLL     what a shader library exports (Source: IShaderDLLInternal behind
//                  CreateInterface("ShaderDLL004")): its shaders, the shader programs they name,
//                  and a Connect step where it may register per-instance commands with shaderapi.
//
// A shader library is a shared library exporting `P9_GetShaderDLL` (P9_EXPOSE_SHADER_DLL);
// IMaterialSystem::LoadShaderLibrary loads it by path or name at run time.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "materialsystem/imaterialvar.h"
#include "shaderapi/instancecontext.h"
#include "shaderapi/ishaderapi.h"

namespace p9 {

class ITexture;

// Source's ShaderParamType_t.
enum ShaderParamType_t {
  SHADER_PARAM_TYPE_TEXTURE = 0,
  SHADER_PARAM_TYPE_INTEGER,
  SHADER_PARAM_TYPE_COLOR,
  SHADER_PARAM_TYPE_VEC2,
  SHADER_PARAM_TYPE_VEC3,
  SHADER_PARAM_TYPE_VEC4,
  SHADER_PARAM_TYPE_ENVMAP,
  SHADER_PARAM_TYPE_FLOAT,
  SHADER_PARAM_TYPE_BOOL,
  SHADER_PARAM_TYPE_FOURCC,
  SHADER_PARAM_TYPE_MATRIX,
  SHADER_PARAM_TYPE_MATERIAL,
  SHADER_PARAM_TYPE_STRING,
};

// Source's ShaderParamInfo_t. The default (as VMT text) fills a var the material leaves unset.
struct ShaderParamInfo {
  const char* name = "";
  const char* help = "";
  ShaderParamType_t type = SHADER_PARAM_TYPE_STRING;
  const char* default_value = "";
};

// Source: IShaderInit — loads the textures a material's vars name.
class IShaderInit {
 public:
  // Turns a string var into a texture var (the error texture when missing, with a warning).
  virtual void LoadTexture(IMaterialVar* var, const char* texture_group, int additional_creation_flags = 0) = 0;
  virtual void LoadBumpMap(IMaterialVar* var, const char* texture_group) = 0;
  // Cube maps; TEXTUREFLAGS_PARALLAX_CUBEMAP in the flags yields a CCubemapTexture.
  virtual void LoadCubeMap(IMaterialVar* var, int additional_creation_flags = 0) = 0;
  // A warning about the material being initialised (through the material system's warning
  // handler, counted like its own): for what a shader draws only in part (Refract).
  virtual void Warning(const std::string& message) = 0;

 protected:
  virtual ~IShaderInit() = default;
};

// Source: IShaderShadow. Calls between two Draw()s (ShaderDrawContext::draw) make one pass.
class IShaderShadow {
 public:
  virtual void SetDefaultState() = 0;
  virtual void EnableDepthTest(bool enable) = 0;
  virtual void EnableDepthWrites(bool enable) = 0;
  virtual void DepthFunc(CompareFunc func) = 0;
  virtual void EnableCulling(bool enable) = 0;
  virtual void EnableBlending(bool enable) = 0;
  virtual void BlendFunc(BlendFactor src, BlendFactor dst) = 0;
  virtual void EnableAlphaTest(bool enable) = 0;
  virtual void AlphaFunc(CompareFunc func, float reference) = 0;  // reference 0..1
  virtual void EnableColorWrites(bool enable) = 0;
  virtual void EnableAlphaWrites(bool enable) = 0;
  virtual void EnableSRGBWrite(bool enable) = 0;
  virtual void EnableTexture(Sampler_t sampler, bool enable) = 0;
  virtual void EnableSRGBRead(Sampler_t sampler, bool enable) = 0;
  virtual void SetSamplerState(Sampler_t sampler, const SamplerState& state) = 0;
  // The vertex elements the pass reads; a mesh without them is not drawn (reported).
  virtual void VertexShaderVertexFormat(VertexFormat_t format) = 0;
  // Source: SetVertexShader(name, static index) / SetPixelShader — programs the library provides
  // through IShaderDLL::GetShaderProgram.
  virtual void SetVertexShader(const char* name, int static_index) = 0;
  virtual void SetPixelShader(const char* name, int static_index) = 0;
  // SPIR-V specialisation constants for the pass's pixel shader (GL_ARB_gl_spirv), e.g. a loop
  // bound specialised to the scene; a program is created per distinct set.
  virtual void SetPixelShaderSpecialization(std::vector<SpecConstant> constants) = 0;

 protected:
  virtual ~IShaderShadow() = default;
};

// Source: CBasePerMaterialContextData — what a shader keeps per material between draws (static
// command buffers). m_bMaterialVarsChanged is set when a var changes.
class CBasePerMaterialContextData {
 public:
  virtual ~CBasePerMaterialContextData() = default;
  bool m_bMaterialVarsChanged = true;
};

struct ShaderDrawContext {
  // Ends a pass: records the snapshot (shadow step) or draws the mesh with it (dynamic step).
  std::function<void()> draw;
  // The model instance being drawn, null for world geometry (Source: the per-instance data the
  // mesh passes to the per-instance command buffer).
  const InstanceContext* instance = nullptr;
  // Source: CBasePerMaterialContextData** — owned by the material.
  std::unique_ptr<CBasePerMaterialContextData>* context_data = nullptr;
  // Source: IShaderDynamicAPI::GetWorldSpaceCameraPosition (dynamic step only).
  std::array<float, 3> eye_position{0, 0, 0};
  int output_mode = 0;  // MaterialViewState::output_mode
};

class IShader {
 public:
  virtual const char* GetName() const = 0;
  virtual int GetNumParams() const = 0;
  virtual const ShaderParamInfo& GetParamInfo(int index) const = 0;
  // Source: InitShaderParams — runs once when a material is bound to the shader.
  virtual void InitShaderParams(IMaterialVar** params, const char* material_name) = 0;
  // Source: InitShaderInstance — loads textures.
  virtual void InitShaderInstance(IMaterialVar** params, IShaderInit* init, const char* material_name,
                                  const char* texture_group) = 0;
  // Source: DrawElements. Exactly one of `shadow` and `dynamic` is non-null.
  virtual void DrawElements(IMaterialVar** params, IShaderShadow* shadow, IShaderDynamicAPI* dynamic,
                            const ShaderDrawContext& context) = 0;

 protected:
  virtual ~IShader() = default;
};

struct ShaderDLLConnectInfo {
  std::filesystem::path library_path;  // where the library was loaded from (its data lives beside it)
};

class IShaderDLL {
 public:
  virtual ~IShaderDLL() = default;
  // Source: IShaderDLLInternal::Connect. Registers per-instance commands (RegisterInstanceCommand);
  // false with `error` set refuses the library.
  [[nodiscard]] virtual bool Connect(const ShaderDLLConnectInfo& info, std::string& error) = 0;
  virtual int GetShaderCount() const = 0;
  virtual IShader* GetShader(int index) = 0;
  // The program a shadow step named, with every dynamic combo (see shadercompile's
  // ShaderDescFromArchive); false with `error` when the library has no such program.
  [[nodiscard]] virtual bool GetShaderProgram(const std::string& name, ShaderStage stage, int static_index, ShaderDesc& out,
                                              std::string& error) = 0;
};

// Bumped when IShader / IShaderDLL change; a library built against another version is refused.
inline constexpr int kShaderDLLInterfaceVersion = 1;
inline constexpr const char* kShaderDLLEntryPoint = "P9_GetShaderDLL";
using GetShaderDLLFn = IShaderDLL* (*)(int interface_version);

}  // namespace p9

// Exposes `instance` (an IShaderDLL with static storage) as the library's entry point.
#define P9_EXPOSE_SHADER_DLL(instance)                                                        \
  extern "C" __attribute__((visibility("default"))) p9::IShaderDLL* P9_GetShaderDLL(int version); \
  extern "C" __attribute__((visibility("default"))) p9::IShaderDLL* P9_GetShaderDLL(int version) { \
    return version == p9::kShaderDLLInterfaceVersion ? &(instance) : nullptr;               \
  }
