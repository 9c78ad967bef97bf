#include "render_trace.h"

namespace p9::tools {

nlohmann::ordered_json RenderTraceJson(const RenderedView& view) {
  nlohmann::ordered_json draws = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < view.trace.size(); ++i) {
    const DrawRecord& r = view.trace[i];
    const SceneDraw owner = i < view.draws.size() ? view.draws[i] : SceneDraw{};
    nlohmann::ordered_json ps_constants = nlohmann::ordered_json::array(), vs_constants = nlohmann::ordered_json::array();
    for (const TracedConstant& c : r.constants) {
      if (c.kind != "float") continue;
      (c.stage == "ps" ? ps_constants : vs_constants).push_back({{"register", c.reg}, {"name", c.name}, {"value", c.value}});
    }
    nlohmann::ordered_json spec = nlohmann::ordered_json::array();
    for (const TracedSpecConstant& c : r.ps_spec_constants) spec.push_back({{"id", c.id}, {"value", c.value}});
    nlohmann::ordered_json samplers = nlohmann::ordered_json::array();
    for (const TracedTexture& t : r.textures) samplers.push_back({{"stage", t.sampler}, {"texture", t.name}, {"type", t.type}});
    draws.push_back({{"index", i},
                     {"shader", owner.shader},
                     {"material", owner.material},
                     {"entity", {{"classname", owner.entity.classname}, {"targetname", owner.entity.targetname}, {"id", owner.entity.id}}},
                     {"vs", {{"name", r.vertex_shader}, {"static_combo", r.vs_static}, {"dynamic_combo", r.vs_dynamic}}},
                     {"ps", {{"name", r.pixel_shader}, {"static_combo", r.ps_static}, {"dynamic_combo", r.ps_dynamic}, {"spec_constants", spec}}},
                     {"ps_constants", ps_constants},
                     {"vs_constants", vs_constants},
                     {"samplers", samplers}});
  }
  return {{"draws", draws}};
}

}  // namespace p9::tools
