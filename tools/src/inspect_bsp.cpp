// `parallax9 inspect MAP.bsp [--game DIR]... [--json]`: what VBSP and buildcubemaps left in a compiled
// map — the cubemap samples, whether each was built and its parallax-key convention, the patched
// materials as resolved (with the game's base VMTs when --game is given),
// the pakfile's entries, and the face and displacement counts (docs/bsp.md, "inspect").
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/bsplighting.h"
#include "engine/bspmap.h"
#include "engine/camera.h"
#include "engine/sky.h"
#include "filesystem/filesystem.h"
#include "inspect_bsp.h"

namespace p9::tools {
namespace {

// Which lumps light the world (HDR first, as the renderer reads them), how many faces have
// style-0 luxels there, and every light style the faces use (only style 0 is drawn).
nlohmann::ordered_json LightingJson(const BspMap& map) {
  const BspLightingSummary s = SummarizeBspLighting(map.file);
  return {{"source", BspLightingSourceName(s.source)}, {"faces_lit", s.faces_lit}, {"styles", s.styles}};
}

// The convention the sample's parallax keys follow (SampleMaterial's, as load reads them).
std::string SampleConvention(const BspMap& map, const BspCubemapSample& sample) {
  const BspPatchedMaterial* m = SampleMaterial(map, sample);
  return std::string(EnvmapParallaxConventionName(m != nullptr ? m->Parallax().convention : EnvmapParallaxConvention::kNone));
}

// What a player would see of the map: its sky (worldspawn's skyname, how many of the six
// skybox/<name><suffix> materials the pakfile and the game hold, a 3D skybox) and where the
// default view starts (engine/camera.h's DefaultCameraOf, spawn points first).
struct MapView {
  std::string sky;
  int sky_faces_found = 0;
  bool sky_surfaces = false;  // faces flagged SURF_SKY / SURF_SKY2D: the sky can show
  bool sky_camera = false;
  std::optional<DefaultCamera> spawn;
};

MapView ViewOf(const BspMap& map, const FileSystem& files) {
  MapView v;
  const VmfMap entities = BspEntitiesAsVmf(map);
  v.sky = std::string(entities.world.GetOr("skyname", ""));
  if (!v.sky.empty())
    for (int face = 0; face < 6; ++face) v.sky_faces_found += files.Exists("materials/" + SkyFaceMaterial(v.sky, face) + ".vmt") ? 1 : 0;
  v.sky_surfaces = BspHasSkyFaces(map.file);
  Diagnostics quiet;  // a bad sky_camera or no camera entity at all: no 3D skybox, "spawn" null
  v.sky_camera = FindSkyCamera(entities, quiet).has_value();
  v.spawn = DefaultCameraOf(entities, true, quiet);
  return v;
}

nlohmann::ordered_json SkyJson(const MapView& v) {
  return {{"name", v.sky}, {"faces_found", v.sky_faces_found}, {"sky_surfaces", v.sky_surfaces}, {"sky_camera", v.sky_camera}};
}

nlohmann::ordered_json SpawnJson(const MapView& v) {
  if (!v.spawn) return nullptr;
  const glm::dvec3& o = v.spawn->entity_origin;
  const glm::dvec3& a = v.spawn->camera.angles;
  return {{"classname", v.spawn->classname}, {"origin", {o.x, o.y, o.z}}, {"angles", {a.x, a.y, a.z}}};
}

nlohmann::ordered_json BspJson(const BspMap& map, const MapView& view) {
  nlohmann::ordered_json cubemaps = nlohmann::ordered_json::array();
  for (const BspCubemapSample& c : map.cubemaps)
    cubemaps.push_back({{"origin", {c.origin.x, c.origin.y, c.origin.z}}, {"size", c.size}, {"built", c.built},
                        {"texture", c.texture}, {"ldr", c.has_ldr}, {"hdr", c.has_hdr}, {"convention", SampleConvention(map, c)}});
  nlohmann::ordered_json materials = nlohmann::ordered_json::array();
  for (const BspPatchedMaterial& m : map.materials) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& [key, value] : m.params) params[key] = value;
    materials.push_back({{"name", m.name}, {"include", m.include}, {"include_found", m.base_missing.empty()},
                         {"convention", EnvmapParallaxConventionName(m.Parallax().convention)}, {"params", params}});
  }
  nlohmann::ordered_json pakfile = nlohmann::ordered_json::array();
  if (map.pakfile)
    for (const std::string& name : map.pakfile->Names()) pakfile.push_back(name);
  return {{"format", "bsp"},
          {"version", map.file.version},
          {"cubemaps", cubemaps},
          {"materials", materials},
          {"pakfile", pakfile},
          {"faces", map.file.faces.size()},
          {"displacements", map.file.dispinfo.size()},
          {"lighting", LightingJson(map)},
          {"sky", SkyJson(view)},
          {"spawn", SpawnJson(view)}};
}

void PrintSummary(const BspMap& map, const MapView& view) {
  std::printf("%s: BSP version %d%s, %zu faces (%zu drawn), %zu displacements, %zu cubemap samples, %zu patched materials, %zu pakfile entries\n",
              map.path.string().c_str(), map.file.version, map.file.l4d2_header ? " (Left 4 Dead 2 header)" : "", map.file.faces.size(),
              map.faces.size(), map.file.dispinfo.size(), map.cubemaps.size(), map.materials.size(),
              map.pakfile ? map.pakfile->Names().size() : std::size_t{0});
  for (const BspCubemapSample& c : map.cubemaps)
    std::printf("  cubemap %s at (%d %d %d), %d px: %s%s%s, parallax keys: %s\n", c.texture.c_str(), c.origin.x, c.origin.y, c.origin.z,
                c.size, !c.has_ldr && !c.has_hdr ? "not in the pakfile" : c.built ? "built" : "placeholder (black: buildcubemaps never ran)",
                c.has_ldr ? ", LDR" : "", c.has_hdr ? ", HDR" : "", SampleConvention(map, c).c_str());
  const BspLightingSummary lighting = SummarizeBspLighting(map.file);
  std::string styles;
  for (int style : lighting.styles) styles += (styles.empty() ? "" : " ") + std::to_string(style);
  std::printf("  lighting: %s, %d faces lit%s%s%s\n", std::string(BspLightingSourceName(lighting.source)).c_str(), lighting.faces_lit,
              styles.empty() ? "" : ", light styles ", styles.c_str(), lighting.styles.size() > 1 ? " (only style 0 is drawn)" : "");
  if (view.sky.empty())
    std::printf("  sky: none (worldspawn names no skyname)\n");
  else
    std::printf("  sky: %s, %d of 6 faces found%s%s\n", view.sky.c_str(), view.sky_faces_found, view.sky_surfaces ? "" : ", no sky faces (never drawn)",
                view.sky_camera ? ", 3D skybox (sky_camera)" : "");
  if (view.spawn)
    std::printf("  default view: %s at (%g %g %g), angles (%g %g %g)\n", view.spawn->entity.c_str(), view.spawn->entity_origin.x,
                view.spawn->entity_origin.y, view.spawn->entity_origin.z, view.spawn->camera.angles.x, view.spawn->camera.angles.y,
                view.spawn->camera.angles.z);
  else
    std::printf("  default view: none (no spawn point or camera entity)\n");
  for (const BspPatchedMaterial& m : map.materials)
    std::printf("  material %s (patches %s%s): $envmap %s, parallax keys: %s\n", m.name.c_str(), m.include.c_str(),
                m.base_missing.empty() ? "" : ", not found: its keys are not seen (--game)", m.Param("$envmap").c_str(),
                std::string(EnvmapParallaxConventionName(m.Parallax().convention)).c_str());
}

// Each material's parallax-key problems, located as load reports them.
void ReportParallaxProblems(const BspMap& map, Diagnostics& diagnostics) {
  for (const BspPatchedMaterial& m : map.materials)
    for (const std::string& problem : m.Parallax().problems)
      diagnostics.Warning({map.path.string() + " pakfile materials/" + m.name + ".vmt", 0, 0}, problem);
}

}  // namespace

int RunInspectBsp(const std::string& path, bool json, const std::vector<std::string>& games) {
  Diagnostics diagnostics;
  auto map = ReadBspMap(path, diagnostics);
  // The pakfile and the game's files, as render mounts them, so inspect and load resolve the same
  // base VMTs and sky materials. A game that cannot be mounted is an error already reported
  // (exit 1); the rest is still listed.
  FileSystem files;
  if (map) files.AddPakfile(map->pakfile);
  for (const std::string& game : games) static_cast<void>(files.AddGame(game, diagnostics));  // reported by AddGame
  if (map && !games.empty()) ResolvePatchedMaterials(*map, files, diagnostics);  // without a game: the pakfile alone, as ReadBspMap read it
  if (map) ReportParallaxProblems(*map, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  if (!map) return kExitFailed;
  const MapView view = ViewOf(*map, files);
  if (json)
    std::printf("%s\n", BspJson(*map, view).dump(2).c_str());
  else
    PrintSummary(*map, view);
  return diagnostics.HasErrors() ? kExitFailed : kExitOk;
}

}  // namespace p9::tools
