#include "engine/bspmap.h"

#include "materialsystem/vtf.h"
#include "tier1/keyvalues.h"
#include "vbsp/vpd.h"

namespace p9 {
namespace {

// A baked cubemap is VBSP's placeholder when no texel rises above black: S3TC blocks whose two
// colour endpoints are both 0 decode to black whatever their indices say.
bool AnyLight(const VtfFile& vtf) {
  constexpr float kBlack = 0.5f / 255.0f;
  const bool dxt1 = vtf.format == VtfImageFormat::kDXT1 || vtf.format == VtfImageFormat::kDXT1_ONEBITALPHA;
  const std::size_t block = dxt1 ? 8 : 16, colour = dxt1 ? 0 : 8;  // DXT3/5: 8 alpha bytes first
  for (const VtfSurface& s : vtf.surfaces) {
    for (std::size_t b = 0; b + block <= s.blocks.size(); b += block)
      for (std::size_t i = 0; i < 4; ++i)
        if (s.blocks[b + colour + i] != std::byte{0}) return true;
    for (std::size_t i = 0; i < s.image.pixels.size(); ++i)
      if (i % 4 != 3 && s.image.pixels[i] > kBlack) return true;
  }
  return false;
}

void CheckBaked(const BspMap& map, BspCubemapSample& sample, Diagnostics& diagnostics) {
  for (const auto& [present, suffix] : {std::pair{sample.has_ldr, ".vtf"}, std::pair{sample.has_hdr, ".hdr.vtf"}}) {
    if (!present) continue;
    const std::string entry = "materials/" + sample.texture + suffix;
    const FileData data = map.pakfile->Read(entry);
    VtfFile vtf;
    std::string error = data.Ok() ? ParseVtf(data.bytes, map.path.string() + " pakfile " + entry, vtf) : data.error;
    if (error.empty() && !vtf.IsCubeMap()) error = map.path.string() + " pakfile " + entry + ": not a cubemap (" + std::to_string(vtf.faces) + " face)";
    if (!error.empty()) {
      diagnostics.Error({map.path.string(), 0, 0}, error);
      sample.vtf_error = error;
      continue;
    }
    sample.built = sample.built || AnyLight(vtf);
  }
}

std::optional<BspPatchedMaterial> ParsePatch(const std::string& name, const FileData& data, Diagnostics& diagnostics) {
  KeyValues root;
  if (!data.Ok()) {
    diagnostics.Error({data.origin, 0, 0}, data.error);
    return std::nullopt;
  }
  if (!root.LoadFromBuffer(data.origin, data.Text(), &diagnostics) || root.GetFirstSubKey() == nullptr) return std::nullopt;
  const KeyValues* body = root.GetFirstSubKey();
  BspPatchedMaterial material{name, {}, {}};
  auto values = [&](const KeyValues* block) {
    for (const KeyValues* v = block != nullptr ? block->GetFirstValue() : nullptr; v != nullptr; v = v->GetNextValue())
      material.params.emplace_back(v->GetName(), v->GetValue());
  };
  if (EqualsIgnoreCase(body->GetName(), "patch")) {
    material.include = body->GetString("include");
    values(body->FindKey("insert"));
    values(body->FindKey("replace"));
  } else {
    values(body);  // a full material VBSP did not patch
  }
  return material;
}

void ReadPatchedMaterials(BspMap& map, Diagnostics& diagnostics) {
  const std::string prefix = NormalizeFileKey("materials/maps/" + map.name + "/");
  for (const std::string& entry : map.pakfile->Names()) {
    const std::string key = NormalizeFileKey(entry);
    if (key.rfind(prefix, 0) != 0 || key.size() < 4 || key.substr(key.size() - 4) != ".vmt") continue;
    const std::string name = entry.substr(std::string("materials/").size(), entry.size() - std::string("materials/").size() - 4);
    if (auto material = ParsePatch(name, map.pakfile->Read(entry), diagnostics)) map.materials.push_back(std::move(*material));
  }
}

}  // namespace

std::string BspPatchedMaterial::Param(std::string_view key) const {
  for (const auto& [k, v] : params)
    if (EqualsIgnoreCase(k, key)) return v;
  return {};
}

std::optional<BspMap> ReadBspMap(const std::filesystem::path& path, Diagnostics& diagnostics) {
  auto file = ReadBspFile(path, diagnostics);
  if (!file) return std::nullopt;
  BspMap map;
  map.path = path;
  map.name = path.stem().string();
  map.file = std::move(*file);
  if (!map.file.pakfile.empty()) {
    std::string error;
    map.pakfile = ZipArchive::Open(map.file.pakfile, path.string() + " pakfile (lump 40)", error);
    if (!map.pakfile) diagnostics.Error({path.string(), 0, 0}, error);
  }
  if (map.pakfile) ReadPatchedMaterials(map, diagnostics);
  for (const BspCubemap& c : map.file.cubemaps) {
    BspCubemapSample sample;
    sample.origin = c.origin;
    sample.size = c.Pixels();
    sample.texture = "maps/" + map.name + "/" + CubemapName(glm::dvec3(c.origin));
    if (map.pakfile) {
      sample.has_ldr = map.pakfile->Contains("materials/" + sample.texture + ".vtf");
      sample.has_hdr = map.pakfile->Contains("materials/" + sample.texture + ".hdr.vtf");
      CheckBaked(map, sample, diagnostics);
    }
    map.cubemaps.push_back(std::move(sample));
  }
  map.faces = BuildBspFaces(map.file);
  return map;
}

std::vector<std::string> PlaceholderCubemaps(const BspMap& map) {
  std::vector<std::string> out;
  for (const BspCubemapSample& c : map.cubemaps)
    if ((c.has_ldr || c.has_hdr) && c.vtf_error.empty() && !c.built) out.push_back(c.texture);
  return out;
}

}  // namespace p9
