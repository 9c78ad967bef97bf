#include "engine/mapsource.h"

#include <map>

#include "vbsp/brush.h"

namespace p9 {

std::vector<WorldPart> BuildWorldParts(std::vector<CompiledBrush> brushes, IMaterialSystem& materials) {
  std::map<int, std::vector<CompiledBrush>> by_owner;  // one mesh set per entity, for per-draw ownership
  std::map<int, DrawOwner> owners;
  for (CompiledBrush& b : brushes) {
    owners[b.owner.id] = {b.owner.classname, b.owner.targetname, b.owner.id};
    by_owner[b.owner.id].push_back(std::move(b));
  }
  const MaterialSizeFn sizes = [&materials](std::string_view name) -> glm::ivec2 {
    bool found = false;
    IMaterialVar* base = materials.FindMaterial(name, TEXTURE_GROUP_WORLD)->FindVar("$basetexture", &found, false);
    if (!found || !base->IsTexture()) return {0, 0};
    return {base->GetTextureValue()->GetMappingWidth(), base->GetTextureValue()->GetMappingHeight()};
  };
  std::vector<WorldPart> parts;
  for (const auto& [owner, group] : by_owner) parts.push_back({owners[owner], BuildWorldMesh(group, sizes)});
  return parts;
}

std::optional<MapSource> LoadVmfMapSource(const std::filesystem::path& vmf, const std::filesystem::path& compiled, IMaterialSystem& materials,
                                          Diagnostics& diagnostics) {
  auto map = LoadVmf(vmf, diagnostics);
  if (!map) return std::nullopt;
  auto loaded = LoadCompiledMap(compiled, vmf.stem().string(), materials, diagnostics);
  if (!loaded) return std::nullopt;
  MapSource source;
  source.map = std::move(*map);
  source.compiled = std::move(*loaded);
  std::vector<CompiledBrush> brushes = BuildMapBrushes(source.map, diagnostics);
  for (CompiledBrush& b : brushes)
    for (BrushSide& side : b.sides)
      if (auto it = source.compiled.side_materials.find(side.id); it != source.compiled.side_materials.end()) side.material = it->second;
  source.world = BuildWorldParts(std::move(brushes), materials);
  return source;
}

}  // namespace p9
