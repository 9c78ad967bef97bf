// The standard shaders (Source: stdshader_dx9.dll) and what they share.
#pragma once

#include <cstdint>

#include "materialsystem/ishader.h"

namespace p9::stdshaders {

IShader& UnlitGeneric();
IShader& LightmappedGeneric();
IShader& VertexLitGeneric();
IShader& Sky();
IShader& Refract();
IShader& WorldVertexTransition();

// The opcode of SET_ENV_CUBEMAP_PARALLAX, registered by the library's Connect.
std::uint32_t EnvCubemapParallaxOpcode();
// The opcode of SET_ENV_CUBEMAP_BLEND, registered by the library's Connect.
std::uint32_t EnvCubemapBlendOpcode();

}  // namespace p9::stdshaders
