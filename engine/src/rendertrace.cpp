#include "engine/rendertrace.h"

namespace p9 {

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
    draws[i] = std::move(draw);
  }
  return trace;
}

}  // namespace p9
