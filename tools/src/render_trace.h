// The per-draw trace of `parallax9 render` as JSON (docs/trace-schema.md, "render trace"):
// each device draw with its material, shader and entity, both programs and their combos, every
// constant register the programs read with its value at draw time, and the bound samplers.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/renderer.h"

namespace p9::tools {

nlohmann::ordered_json RenderTraceJson(const RenderedView& view);

}  // namespace p9::tools
