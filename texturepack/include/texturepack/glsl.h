// The GLSL side of the geometry texture: geometry_texel.inc as text, for shader sources compiled
// in-process. Build-time shaders include the file itself from P9_TEXTUREPACK_GLSL_INCLUDE_DIR.
#pragma once

#include <string>
#include <string_view>

namespace p9 {

// The include directive shaders use: #include "texturepack/geometry_texel.inc".
inline constexpr std::string_view kGeometryGlslIncludeName = "texturepack/geometry_texel.inc";

// The contents of geometry_texel.inc, embedded at build time from the same file C++ includes.
std::string_view GeometryGlslInclude();

// `glsl` with every line `#include "texturepack/geometry_texel.inc"` replaced by the file's text
// (the project's GLSL front end has no include handler). Other lines are kept as they are.
std::string InlineGeometryGlslInclude(std::string_view glsl);

}  // namespace p9
