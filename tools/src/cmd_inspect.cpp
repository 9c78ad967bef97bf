// `parallax9 inspect MAP.vmf [--windings] [--json]`: what the compile step sees in a map; MAP.bsp:
// what VBSP left in a compiled one (inspect_bsp.cpp); MODEL.mdl: a studio model (inspect_mdl.cpp).
#include <cstdio>

#include <nlohmann/json.hpp>

#include "command.h"
#include "engine/renderer.h"  // IsBspPath
#include "inspect_bsp.h"
#include "inspect_mdl.h"
#include "vbsp/brush.h"
#include "vbsp/cubemaps.h"

namespace p9::tools {
namespace {

nlohmann::ordered_json Vec(const glm::dvec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

nlohmann::ordered_json WindingsJson(const std::vector<CompiledBrush>& brushes) {
  nlohmann::ordered_json solids = nlohmann::ordered_json::array();
  for (const CompiledBrush& brush : brushes) {
    nlohmann::ordered_json sides = nlohmann::ordered_json::array();
    for (const BrushSide& side : brush.sides) {
      nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
      for (const auto& v : side.winding) vertices.push_back(Vec(v));
      sides.push_back({{"id", side.id},
                       {"material", side.material},
                       {"plane", {{"normal", Vec(side.plane.normal)}, {"distance", side.plane.dist}}},
                       {"vertices", vertices}});
    }
    solids.push_back({{"id", brush.solid_id},
                      {"entity", {{"classname", brush.owner.classname}, {"targetname", brush.owner.targetname}, {"id", brush.owner.id}}},
                      {"sides", sides}});
  }
  return {{"solids", solids}};
}

struct Summary {
  std::size_t entities = 0, solids = 0, sides = 0, compiled = 0;
};

nlohmann::ordered_json SamplesJson(const std::vector<CubemapSample>& samples) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CubemapSample& s : samples)
    out.push_back({{"entity", s.entity_id}, {"origin", Vec(s.origin)}, {"size", s.size}, {"volume", s.volume_name},
                   {"mode", ParallaxModeName(s.mode)}, {"chosen", s.auto_mode ? "auto" : "forced"},
                   {"planes", s.planes.size()}, {"triangles", s.triangles.size()}});
  return out;
}

Summary Summarise(const VmfMap& map, const std::vector<CompiledBrush>& brushes) {
  Summary s;
  s.entities = map.entities.size();
  s.compiled = brushes.size();
  auto count = [&](const VmfEntity& e) {
    s.solids += e.solids.size();
    for (const auto& solid : e.solids) s.sides += solid.sides.size();
  };
  count(map.world);
  for (const auto& e : map.entities) count(e);
  return s;
}

int RunInspect(const std::string& path, bool windings, bool json, const std::vector<std::string>& games) {
  if (IsMdlPath(path)) {
    if (windings) {
      std::fprintf(stderr, "parallax9 inspect: error: --windings lists a VMF's brushes; '%s' is a studio model\n", path.c_str());
      return kExitUsage;
    }
    return RunInspectMdl(path, json, games);
  }
  if (IsBspPath(path)) {
    if (windings) {
      std::fprintf(stderr, "parallax9 inspect: error: --windings lists a VMF's brushes; '%s' is a compiled map (its faces are counted without it)\n", path.c_str());
      return kExitUsage;
    }
    return RunInspectBsp(path, json, games);
  }
  if (!games.empty()) {
    std::fprintf(stderr, "parallax9 inspect: error: --game resolves a compiled map's patched materials; '%s' is a VMF\n", path.c_str());
    return kExitUsage;
  }
  Diagnostics diagnostics;
  const auto map = LoadVmf(path, diagnostics);
  std::vector<CompiledBrush> brushes;
  std::vector<CubemapSample> samples;
  if (map) {
    brushes = BuildMapBrushes(*map, diagnostics);
    samples = CollectCubemapSamples(*map, brushes, diagnostics);
  }
  for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  if (!map) return kExitFailed;
  const Summary s = Summarise(*map, brushes);
  std::size_t warnings = diagnostics.All().size() - diagnostics.ErrorCount();
  if (windings && json) {
    std::printf("%s\n", WindingsJson(brushes).dump(1).c_str());
  } else if (json) {
    nlohmann::ordered_json out = {{"map", path}, {"entities", s.entities}, {"solids", s.solids}, {"sides", s.sides},
                                  {"compiled_solids", s.compiled}, {"cubemap_samples", SamplesJson(samples)},
                                  {"errors", diagnostics.ErrorCount()}, {"warnings", warnings}};
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s: %zu entities, %zu solids (%zu compiled), %zu sides, %zu cubemap samples, %zu errors, %zu warnings\n",
                path.c_str(), s.entities, s.solids, s.compiled, s.sides, samples.size(), diagnostics.ErrorCount(), warnings);
    for (const CubemapSample& c : samples)
      std::printf("  env_cubemap %d at (%g %g %g), %d px: %s (%s)%s%s\n", c.entity_id, c.origin.x, c.origin.y, c.origin.z, c.size,
                  std::string(ParallaxModeName(c.mode)).c_str(), c.auto_mode ? "auto" : "forced",
                  c.volume_name.empty() ? "" : ", volume ", c.volume_name.c_str());
    if (windings) {
      for (const CompiledBrush& b : brushes)
        for (const BrushSide& side : b.sides)
          std::printf("solid %d side %d %s: %zu vertices\n", b.solid_id, side.id, side.material.c_str(), side.winding.size());
    }
  }
  return diagnostics.HasErrors() ? kExitFailed : kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("inspect", "Show what the compile step sees in a VMF map (solids, windings, cubemaps), what VBSP left in a BSP, or a studio model (.mdl)");
  auto path = std::make_shared<std::string>();
  auto windings = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  sub->add_option("map", *path, "Hammer map (.vmf), compiled map (.bsp) or studio model (.mdl)")->required();
  sub->add_flag("--windings", *windings, "List every compiled solid with its sides' planes and winding vertices");
  sub->add_flag("--json", *json, "Machine-readable output");
  auto games = std::make_shared<std::vector<std::string>>();
  sub->add_option("--game", *games, "Game folder(s) holding the base VMTs a BSP's patched materials include, or a model's materials");
  return std::function<int()>([=] { return RunInspect(*path, *windings, *json, *games); });
}});

}  // namespace
}  // namespace p9::tools
