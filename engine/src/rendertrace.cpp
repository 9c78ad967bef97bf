#include "engine/rendertrace.h"

#include <algorithm>

namespace p9 {
namespace {

// A blended draw's samples in blending order (docs/trace-schema.md, "blend").
nlohmann::ordered_json BlendJson(std::vector<SceneBlendSlot> slots) {
  std::sort(slots.begin(), slots.end(), [](const SceneBlendSlot& a, const SceneBlendSlot& b) { return a.place < b.place; });
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SceneBlendSlot& s : slots)
    out.push_back({{"sample", s.sample},
                   {"place", s.place},
                   {"slot", s.slot},
                   {"mode", s.mode},
                   {"base", s.base},
                   {"influence", s.influence},
                   {"blend_distance", s.blend_distance},
                   {"priority", s.priority},
                   {"pixel_registers", {s.pixel_register, s.pixel_register + 5}},
                   {"vertex_registers", {s.vertex_register, s.vertex_register + 2}},
                   {"sampler", s.sampler}});
  return out;
}

}  // namespace

nlohmann::ordered_json RenderTraceJson(const RenderedView& view) {
  nlohmann::ordered_json trace = TraceJson(view.trace);
  nlohmann::ordered_json& draws = trace["draws"];
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const SceneDraw owner = i < view.draws.size() ? view.draws[i] : SceneDraw{};
    // The engine's fields go right after "draw", so a reader sees what a draw was for first.
    nlohmann::ordered_json draw = {{"draw", draws[i]["draw"]},
                                   {"material", owner.material},
                                   {"shader", owner.shader},
                                   {"entity", {{"classname", owner.entity.classname}, {"targetname", owner.entity.targetname}, {"id", owner.entity.id}}}};
    for (auto& [key, value] : draws[i].items())
      if (key != "draw") draw[key] = std::move(value);
    if (!owner.blend.empty()) draw["blend"] = BlendJson(owner.blend);
    draws[i] = std::move(draw);
  }
  return trace;
}

}  // namespace p9
