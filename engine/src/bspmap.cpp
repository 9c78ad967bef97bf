#include "engine/bspmap.h"

#include <map>
#include <utility>

#include "materialsystem/vmt.h"
#include "materialsystem/vtf.h"
#include "tier1/strtools.h"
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

// A patch read by the material system's own reader (includes, insert, replace). A file a patch
// includes that no search path holds is read as an empty material, so the patch's own insert keys
// still count (inspect without --game); `base_missing` names it.
std::optional<BspPatchedMaterial> ReadPatch(const std::string& name, const FileSystem& files, Diagnostics& diagnostics) {
  const VmtFileReader read_file = FileSystemVmtReader(files);
  std::string missing;
  bool first = true;
  const VmtFileReader read = [&](std::string_view material) {
    FileData data = read_file(material);
    if (std::exchange(first, false) || data.status != ReadStatus::kNotFound) return data;
    if (missing.empty()) missing = "materials/" + std::string(material) + ".vmt";
    static constexpr std::string_view kEmpty = "\"missing\" { }";
    data.status = ReadStatus::kOk;
    data.origin = missing + " (not found)";
    for (const char c : kEmpty) data.bytes.push_back(static_cast<std::byte>(c));
    return data;
  };
  const std::optional<VmtMaterial> vmt = LoadVmt(name, read, diagnostics);
  if (!vmt) return std::nullopt;
  BspPatchedMaterial material;
  material.name = name;
  material.include = vmt->includes.empty() ? "" : vmt->includes.front();
  for (const VmtParam& p : vmt->params) material.params.emplace_back(p.key, p.value);
  material.base_missing = missing;
  return material;
}

// Pakfile materials/maps/<map>/*.vmt, as material names, in pakfile order.
std::vector<std::string> PatchedMaterialNames(const BspMap& map) {
  std::vector<std::string> out;
  const std::string prefix = NormalizeFileKey("materials/maps/" + map.name + "/");
  for (const std::string& entry : map.pakfile->Names()) {
    const std::string key = NormalizeFileKey(entry);
    if (key.rfind(prefix, 0) != 0 || key.size() < 4 || key.substr(key.size() - 4) != ".vmt") continue;
    out.push_back(entry.substr(std::string("materials/").size(), entry.size() - std::string("materials/").size() - 4));
  }
  return out;
}

std::string PakfileName(const BspMap& map) { return map.path.string() + " pakfile"; }

// The name the map was compiled under: VBSP names each patched material
// "maps/<name>/<material>_<x>_<y>_<z>" with the compile's file name and the texdata lump keeps
// those names, so a renamed file still names its patches and cubemaps (the name most texdata
// maps/<name>/ materials use; the file stem when none does).
std::string CompiledName(const BspFile& file, const std::filesystem::path& path) {
  std::map<std::string, int> count;
  std::string best;
  for (const BspTexdata& t : file.texdata) {
    const std::string m = ToLowerForwardSlashes(t.material);
    if (!HasPrefixIgnoreCase(m, "maps/")) continue;
    const std::size_t slash = m.find('/', 5);
    if (slash == std::string::npos || slash == 5) continue;
    const std::string name = t.material.substr(5, slash - 5);
    const int n = ++count[ToLower(name)];
    if (best.empty() || n > count[ToLower(best)]) best = name;
  }
  return best.empty() ? path.stem().string() : best;
}

void ReadPatchedMaterials(BspMap& map, Diagnostics& diagnostics) {
  FileSystem files;
  files.AddPakfile(map.pakfile);
  for (const std::string& name : PatchedMaterialNames(map))
    if (auto material = ReadPatch(name, files, diagnostics)) map.materials.push_back(std::move(*material));
}

}  // namespace

std::string BspPatchedMaterial::Param(std::string_view key) const {
  for (const auto& [k, v] : params)
    if (EqualsIgnoreCase(k, key)) return v;
  return {};
}

void ResolvePatchedMaterials(BspMap& map, const FileSystem& files, Diagnostics& diagnostics) {
  for (BspPatchedMaterial& m : map.materials) {
    if (m.base_missing.empty()) continue;  // every file it reads was in the pakfile, at the head of `files` too
    std::optional<BspPatchedMaterial> again = ReadPatch(m.name, files, diagnostics);
    if (!again) continue;
    m = std::move(*again);
    if (!m.base_missing.empty())
      diagnostics.Warning({PakfileName(map) + " materials/" + m.name + ".vmt", 0, 0},
                          "includes " + QuoteForMessage(m.base_missing) + ", which neither the pakfile nor the game holds: the keys it sets are not seen");
  }
}

bool ResolvePatchedMaterials(BspMap& map, const std::vector<std::filesystem::path>& games, Diagnostics& diagnostics) {
  if (games.empty()) return true;  // the pakfile alone: ReadBspMap's reading
  FileSystem files;
  files.AddPakfile(map.pakfile);
  for (const std::filesystem::path& game : games)
    if (!files.AddGame(game, diagnostics)) return false;
  ResolvePatchedMaterials(map, files, diagnostics);
  return true;
}

const BspPatchedMaterial* SampleMaterial(const BspMap& map, const BspCubemapSample& sample) {
  for (const BspPatchedMaterial& m : map.materials)
    if (NormalizeFileKey(m.Param("$envmap")) == NormalizeFileKey(sample.texture)) return &m;
  return nullptr;
}

EnvmapParallaxKeys BspPatchedMaterial::Parallax() const {
  return ReadEnvmapParallaxKeys([this](std::string_view key) -> std::optional<std::string> {
    for (const auto& [k, v] : params)
      if (EqualsIgnoreCase(k, key)) return v;
    return std::nullopt;
  });
}

std::optional<BspMap> ReadBspMap(const std::filesystem::path& path, Diagnostics& diagnostics) {
  auto file = ReadBspFile(path, diagnostics);
  if (!file) return std::nullopt;
  BspMap map;
  map.path = path;
  map.file = std::move(*file);
  map.name = CompiledName(map.file, path);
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
