// The GL 4.5 core entry points shaderapi uses, loaded from the current OSMesa context.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace p9::gl {

struct GlApi {
#define P9_GL(name) decltype(&::gl##name) name = nullptr;
#include "gl_functions.inc"
#undef P9_GL
};

// Loads every entry point; returns the name of the first missing one, or an empty string.
[[nodiscard]] std::string LoadGlApi(GlApi& api);

}  // namespace p9::gl
