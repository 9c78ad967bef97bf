// The per-draw trace as JSON (schema: docs/trace-schema.md). The shape of one draw is written
// here only: `parallax9 render` adds the engine's fields (material, shader, entity) to
// DrawRecordJson's object instead of writing a draw of its own.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "shaderapi/trace.h"

namespace p9 {

// One draw: {"draw", "vertex_shader", "pixel_shader", "shadow_state_hash", "primitives",
// "constants", "textures"}.
nlohmann::ordered_json DrawRecordJson(const DrawRecord& record);

// The whole trace: {"version": kTraceSchemaVersion, "draws": [DrawRecordJson(...)...]}.
nlohmann::ordered_json TraceJson(const std::vector<DrawRecord>& trace);

}  // namespace p9
