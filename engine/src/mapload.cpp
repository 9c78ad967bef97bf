#include "engine/mapload.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "vbsp/mapcompile.h"
#include "texturepack/exr.h"
#include "tier1/atomicfile.h"

namespace p9 {
namespace {

ObbMatrix Rows(const std::array<glm::dvec4, 3>& rows) {
  return {glm::vec4(rows[0]), glm::vec4(rows[1]), glm::vec4(rows[2])};
}

}  // namespace

ObbMatrix BoundsRows(const glm::dvec3& lo, const glm::dvec3& hi) {
  ObbMatrix m{};
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = hi[axis] - lo[axis];
    glm::dvec4 row(0.0);
    if (extent > 0) {
      row[axis] = 1.0 / extent;
      row.w = -lo[axis] / extent;
    }
    m[static_cast<std::size_t>(axis)] = glm::vec4(row);
  }
  return m;
}

namespace {

bool HasBoxRows(const VpdData& vpd) { return vpd.obb_rows[0] != glm::dvec4(0.0); }

std::optional<nlohmann::json> ReadJson(const std::filesystem::path& path, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.Error({path.string(), 0, 0}, "cannot read the compiled map's manifest (run `parallax9 compile` first)");
    return std::nullopt;
  }
  nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  const auto format = json.is_object() ? json.find("format") : json.end();
  if (json.is_discarded() || !json.is_object() || format == json.end() || *format != "parallax9-map") {
    diagnostics.Error({path.string(), 0, 0}, "not a parallax9 compiled-map manifest");
    return std::nullopt;
  }
  const auto version = json.find("version");  // absent: version 1
  if (version != json.end() && (!version->is_number_integer() || *version < 1 || *version > kCompiledMapVersion)) {
    diagnostics.Error({path.string(), 0, 0}, "manifest \"version\" " + QuoteForMessage(version->dump()) + " is not one this build reads (1.." +
                                                 std::to_string(kCompiledMapVersion) + ")");
    return std::nullopt;
  }
  return json;
}

// Names from a manifest are joined to OUTDIR: they must not reach outside it.
bool IsPlainName(std::string_view name) {
  return !name.empty() && name.find_first_of("/\\") == std::string_view::npos && name != "." && name != "..";
}

bool IsInside(const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute() || relative.find('\\') != std::string::npos) return false;
  for (const auto& part : path)
    if (part == "..") return false;
  return true;
}

// Every sample's geometry rows exist in the geometry texture (a shader would read past it).
bool RowsExist(const LoadedMap& map, const std::filesystem::path& out_dir, Diagnostics& diagnostics) {
  const int rows = map.geometry ? map.geometry->rows : 0;
  for (const LoadedCubemap& c : map.cubemaps)
    for (const auto& [key, row] : {std::pair{"geometry_row", c.vpd.geometry_row}, std::pair{"hull_row", c.vpd.hull_row}})
      if (row < -1 || row >= rows) {
        diagnostics.Error({(out_dir / "cubemaps" / (c.vpd.name + ".vpd")).string(), 0, 0},
                          std::string("\"") + key + "\" " + QuoteForMessage(std::to_string(row)) + " is not a row of the geometry texture (" +
                              std::to_string(rows) + " rows)");
        return false;
      }
  return true;
}

}  // namespace

bool RecoverCompileOutput(const std::filesystem::path& out_dir, Diagnostics& diagnostics) {
  const std::string error = RecoverInterruptedCommit(out_dir);
  if (!error.empty()) diagnostics.Error({(out_dir / kCommitJournalName).string(), 0, 0}, error);
  return error.empty();
}

CubemapParallaxParams ParallaxParamsFromVpd(const VpdData& vpd) {
  CubemapParallaxParams p;
  p.origin = glm::vec3(vpd.origin);
  p.mode = vpd.mode;
  if (HasBoxRows(vpd)) p.obb = Rows(vpd.obb_rows);
  p.sphere_radius = static_cast<float>(vpd.sphere_radius);
  p.aabb_min = glm::vec3(vpd.aabb_min);
  p.aabb_max = glm::vec3(vpd.aabb_max);
  p.geometry_row = vpd.geometry_row;
  p.geometry_count = vpd.geometry_count;
  p.hull_row = vpd.hull_row;
  p.hull_count = vpd.hull_count;
  p.apply_to = static_cast<std::uint32_t>(vpd.apply_to);
  p.priority = vpd.priority;
  p.influence_radius = static_cast<float>(vpd.influence_radius);
  p.blend_distance = static_cast<float>(vpd.blend_distance);
  switch (vpd.influence) {
    case InfluenceKind::kNone: p.influence = PriorityVolume::kNone; break;
    case InfluenceKind::kSphere: p.influence = PriorityVolume::kSphere; break;
    case InfluenceKind::kVolume:
      p.influence = PriorityVolume::kObb;
      p.influence_obb = HasBoxRows(vpd) ? Rows(vpd.obb_rows) : BoundsRows(vpd.aabb_min, vpd.aabb_max);
      break;
  }
  p.require_inside = vpd.require_inside;
  return p;
}

std::optional<std::filesystem::path> CompiledMapSource(const std::filesystem::path& out_dir, Diagnostics& diagnostics) {
  if (!RecoverCompileOutput(out_dir, diagnostics)) return std::nullopt;  // before reading its manifests
  std::vector<std::filesystem::path> manifests;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir / "maps", ec))
    if (entry.path().extension() == ".json") manifests.push_back(entry.path());
  if (manifests.empty()) {
    diagnostics.Error({(out_dir / "maps").string(), 0, 0}, "no compiled map manifest (maps/<map>.json; run `parallax9 compile` first)");
    return std::nullopt;
  }
  const std::filesystem::path& path = *std::min_element(manifests.begin(), manifests.end());
  const std::optional<nlohmann::json> manifest = ReadJson(path, diagnostics);
  if (!manifest) return std::nullopt;
  const auto source = manifest->find("source");
  if (source == manifest->end() || !source->is_string() || source->get_ref<const std::string&>().empty()) {
    diagnostics.Error({path.string(), 0, 0}, "the manifest has no \"source\" naming the VMF it was compiled from");
    return std::nullopt;
  }
  return std::filesystem::path(source->get<std::string>());
}

std::optional<LoadedMap> LoadCompiledMap(const std::filesystem::path& out_dir, std::string_view map_name, IMaterialSystem& materials,
                                         Diagnostics& diagnostics) {
  if (!RecoverCompileOutput(out_dir, diagnostics)) return std::nullopt;
  const std::filesystem::path manifest_path = ManifestPath(out_dir, map_name);
  const std::optional<nlohmann::json> manifest = ReadJson(manifest_path, diagnostics);
  if (!manifest) return std::nullopt;
  LoadedMap map;
  map.name = std::string(map_name);
  try {
    for (const auto& name : manifest->at("samples")) {
      if (!IsPlainName(name.get<std::string>())) {
        diagnostics.Error({manifest_path.string(), 0, 0}, "sample name " + QuoteForMessage(name.get<std::string>()) + " is not a plain file name");
        return std::nullopt;
      }
      const auto path = out_dir / "cubemaps" / (name.get<std::string>() + ".vpd");
      std::optional<VpdData> vpd = ReadVpd(path, diagnostics);
      if (!vpd) return std::nullopt;
      ITexture* texture = materials.FindTexture("maps/" + map.name + "/" + vpd->name, TEXTURE_GROUP_CUBE_MAP, true,
                                                static_cast<int>(TEXTUREFLAGS_PARALLAX_CUBEMAP));
      ICubemapTexture* cubemap = GetCubemapInterface(texture);
      if (cubemap != nullptr) cubemap->SetParallaxParams(ParallaxParamsFromVpd(*vpd));
      map.cubemaps.push_back({std::move(*vpd), texture, cubemap});
    }
    for (const auto& face : manifest->at("faces")) {
      map.faces.push_back({face.at("solid").get<int>(), face.at("side").get<int>(), face.at("sample").get<int>()});
      if (const std::string material = face.at("material").get<std::string>(); !material.empty()) map.side_materials[map.faces.back().side_id] = material;
    }
    if (const std::string geometry = manifest->value("geometry", ""); !geometry.empty()) {
      if (!IsInside(geometry)) {
        diagnostics.Error({manifest_path.string(), 0, 0}, "\"geometry\" " + QuoteForMessage(geometry) + " is not a path inside the compile output");
        return std::nullopt;
      }
      GeometryReadResult read = ReadGeometryExr((out_dir / geometry).string());
      if (!read.ok()) {
        diagnostics.Error({(out_dir / geometry).string(), 0, 0}, read.error);
        return std::nullopt;
      }
      map.geometry = std::move(read.texture);
    }
  } catch (const nlohmann::json::exception& e) {
    diagnostics.Error({manifest_path.string(), 0, 0}, std::string("malformed manifest: ") + e.what());
    return std::nullopt;
  }
  return RowsExist(map, out_dir, diagnostics) ? std::optional<LoadedMap>(std::move(map)) : std::nullopt;
}

}  // namespace p9
