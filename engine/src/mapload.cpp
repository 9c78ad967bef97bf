#include "engine/mapload.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "engine/mapcompile.h"
#include "texturepack/exr.h"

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

}  // namespace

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
  p.apply_to = static_cast<std::uint32_t>(vpd.apply_to);
  p.priority = vpd.priority;
  p.influence_radius = static_cast<float>(vpd.influence_radius);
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

std::optional<LoadedMap> LoadCompiledMap(const std::filesystem::path& out_dir, std::string_view map_name, IMaterialSystem& materials,
                                         Diagnostics& diagnostics) {
  const std::filesystem::path manifest_path = ManifestPath(out_dir, map_name);
  const std::optional<nlohmann::json> manifest = ReadJson(manifest_path, diagnostics);
  if (!manifest) return std::nullopt;
  LoadedMap map;
  map.name = std::string(map_name);
  try {
    for (const auto& name : manifest->at("samples")) {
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
  return map;
}

}  // namespace p9
