// The per-draw trace of a rendered view as JSON (`parallax9 render --trace`, docs/trace-schema.md):
// the shader API's trace (shaderapi/tracejson.h, one writer of the draw shape) with what only the
// engine knows added to each draw: the material, its shader and the owning entity.
#pragma once

#include "engine/renderer.h"
#include "shaderapi/tracejson.h"

namespace p9 {

// {"version": kTraceSchemaVersion, "draws": [{"draw", "material", "shader", "entity", then
// DrawRecordJson's fields}]}.
nlohmann::ordered_json RenderTraceJson(const RenderedView& view);

}  // namespace p9
