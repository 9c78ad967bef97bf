// Combo archives, on-demand combo compilation and single GLSL sources, turned into shaderapi shaders.
//
// Source's shader DLL picks a static combo at shadow time and a dynamic combo at draw time, both
// looked up in the shader's .vcs file. Here a static combo becomes one ShaderDesc whose modules
// are its dynamic combos (module index = dynamic combo index, as SetPixelShaderIndex sets it), so
// shaderapi can switch dynamic combos without knowing about archives.
#pragma once

#include <cstdint>
#include <string>

#include "shaderapi/ishaderapi.h"
#include "shadercompile/archive.h"
#include "shadercompile/compiler.h"

namespace p9 {

// Every dynamic combo of `static_index` from the archive. Combos a SKIP removed are empty modules
// (selecting one is reported by shaderapi). Returns a desc with no modules when the static combo
// is out of range.
ShaderDesc ShaderDescFromArchive(const ComboArchive& archive, std::int64_t static_index);

// The same from a ComboCache: only this static combo's dynamic combos are compiled, once, so a
// scene pays only for the combos it uses. Compile failures leave empty modules and add to
// `diagnostics`.
ShaderDesc ShaderDescFromCache(ComboCache& cache, const std::string& name, ShaderStage stage, std::int64_t static_index,
                               std::vector<ShaderDiagnostic>* diagnostics = nullptr);

// One GLSL source (no combos) compiled through glslang and created on `api` as a shader with one
// dynamic combo, for shaders that live in code rather than in a shader library (the stability
// harness, tests). Throws std::runtime_error with glslang's diagnostics when it does not compile.
ShaderHandle CreateShaderFromGlsl(IShaderAPI& api, const std::string& name, ShaderStage stage, const std::string& glsl);

}  // namespace p9
