#include "vbsp/mapcompile.h"

#include <nlohmann/json.hpp>

#include <set>

#include "filesystem/filesystem.h"
#include "materialsystem/vmt.h"
#include "stdshaders/envmapparallax.h"
#include "texturepack/exr.h"
#include "texturepack/pack.h"
#include "tier1/atomicfile.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

GeometryRowInput PlaneRow(const CubemapSample& s) {
  GeometryRowInput row;
  row.origin = s.origin;
  row.kind = GeometryKind::kConvexPlanes;
  for (const Plane& p : s.planes) row.planes.emplace_back(p.normal, p.dist);
  return row;
}

GeometryRowInput TriangleRow(const CubemapSample& s) {
  GeometryRowInput row;
  row.origin = s.origin;
  row.kind = GeometryKind::kConcaveTriangles;
  for (const Winding& t : s.triangles)
    if (t.size() == 3) row.triangles.push_back({t[0], t[1], t[2]});
  return row;
}

// A row longer than the shaders' validated loop bound would be walked only in part (a silently
// wrong exit), so it is refused naming the sample, its volume and the counts.
std::string OverShaderBound(const CubemapSample& s, const GeometryRowInput& row) {
  const bool planes = row.kind == GeometryKind::kConvexPlanes;
  const std::size_t count = planes ? row.planes.size() : row.triangles.size();
  const std::size_t bound = static_cast<std::size_t>(planes ? kMaxParallaxPlanes : kMaxParallaxTriangles);
  if (count <= bound) return {};
  return "env_cubemap " + std::to_string(s.entity_id) + ": volume " + QuoteForMessage(s.volume_name) + " has " + std::to_string(count) +
         (planes ? " planes" : " triangles") + ", over the shaders' bound of " + std::to_string(bound);
}

// The mode a sample falls back to when its geometry cannot be packed: its box, else none.
void FallBack(CubemapSample& s) { s.mode = s.obb_rows[0] != glm::dvec4(0.0) ? ParallaxMode::kObb : ParallaxMode::kNone; }

// Geometry rows for convex and concave samples, then the convex hulls of the concave ones (after
// every sample's own row, so a hull left out moves no other row). A sample whose row cannot be
// packed falls back with an error; a hull that cannot only loses convex mode, with a warning.
GeometryTexture PackSampleGeometry(CompiledMap& out, const CompileOptions& options, const std::string& file, Diagnostics& diagnostics) {
  std::vector<GeometryRowInput> rows;
  std::vector<std::size_t> owners;
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    CubemapSample& s = out.samples[i];
    if (s.mode != ParallaxMode::kConvex && s.mode != ParallaxMode::kConcave) continue;
    GeometryRowInput row = s.mode == ParallaxMode::kConvex ? PlaneRow(s) : TriangleRow(s);
    if (const std::string over = OverShaderBound(s, row); !over.empty()) {
      FallBack(s);
      diagnostics.Error({file, 0, 0}, over + "; using " + std::string(ParallaxModeName(s.mode)));
      continue;
    }
    rows.push_back(std::move(row));
    owners.push_back(i);
  }
  std::vector<std::size_t> hull_owners;
  for (std::size_t i : owners) {
    const CubemapSample& s = out.samples[i];
    if (s.mode != ParallaxMode::kConcave || s.planes.empty()) continue;
    GeometryRowInput row = PlaneRow(s);
    if (const std::string over = OverShaderBound(s, row); !over.empty()) {
      diagnostics.Warning({file, 0, 0}, over + " in its convex hull; convex mode will not apply to it");
      continue;
    }
    rows.push_back(std::move(row));
    hull_owners.push_back(i);
  }
  if (rows.empty()) return {};
  GeometryPackOptions pack_options;
  pack_options.precision = options.precision;
  GeometryPackResult packed = PackGeometry(rows, pack_options);
  if (!packed.ok()) {
    for (const std::string& error : packed.errors) diagnostics.Error({file, 0, 0}, "geometry texture: " + error);
    for (std::size_t owner : owners) FallBack(out.samples[owner]);  // keep the map usable
    return {};
  }
  auto count = [&](std::size_t row) { return static_cast<int>(rows[row].planes.size() + rows[row].triangles.size()); };
  for (std::size_t r = 0; r < owners.size(); ++r) {
    out.vpds[owners[r]].geometry_row = static_cast<int>(r);
    out.vpds[owners[r]].geometry_count = count(r);
  }
  for (std::size_t h = 0; h < hull_owners.size(); ++h) {
    out.vpds[hull_owners[h]].hull_row = static_cast<int>(owners.size() + h);
    out.vpds[hull_owners[h]].hull_count = count(owners.size() + h);
  }
  return std::move(*packed.texture);
}

// Patched materials, one per (material, sample) used by a face whose VMT reflects env_cubemap.
void PatchMaterials(CompiledMap& out, const CompileOptions& options, const std::string& file, Diagnostics& diagnostics) {
  // The game's search paths as the engine mounts them (gameinfo.txt SearchPaths: loose folders and
  // VPKs), so a face's material is found where Source would find it.
  FileSystem files;
  for (const auto& game : options.games)
    if (!files.AddGame(game, diagnostics)) diagnostics.Warning({file, 0, 0}, "game " + QuoteForMessage(game.string()) + " is only partly mounted");
  const VmtFileReader resolve = FileSystemVmtReader(files);
  std::map<std::string, bool> reflects;  // lowercase material -> $envmap is env_cubemap
  std::map<std::string, std::size_t> made;
  std::map<int, const BrushSide*> sides;
  for (const CompiledBrush& b : out.brushes)
    for (const BrushSide& s : b.sides) sides.emplace(s.id, &s);
  for (const FaceCubemap& face : out.faces) {
    const auto found = sides.find(face.side_id);
    if (found == sides.end() || face.sample < 0) continue;
    const BrushSide* side = found->second;
    const std::string material = NormalizeMaterialName(side->material);
    const std::string key = ToLower(material);
    if (!reflects.contains(key)) {
      Diagnostics vmt_diagnostics;
      const std::optional<VmtMaterial> vmt = LoadVmt(material, resolve, vmt_diagnostics);
      if (!vmt) diagnostics.Warning({file, 0, 0}, "material " + QuoteForMessage(material) + ": " + vmt_diagnostics.ToString() + "; its faces get no cubemap");
      reflects[key] = vmt && ToLower(vmt->Find("$envmap").value_or("")) == "env_cubemap";
    }
    if (!reflects[key]) continue;
    const VpdData& vpd = out.vpds[static_cast<std::size_t>(face.sample)];
    const std::string name = PatchedMaterialName(out.name, material, vpd.origin);
    if (!made.contains(name)) {
      made[name] = out.materials.size();
      out.materials.push_back({name, material, face.sample, PatchedMaterialText(material, out.name, vpd)});
    }
    out.side_materials[face.side_id] = name;
  }
}

}  // namespace

CompiledMap CompileMap(const VmfMap& map, const CompileOptions& options, Diagnostics& diagnostics) {
  CompiledMap out;
  out.name = std::filesystem::path(map.file).stem().string();
  std::error_code ec;
  out.source = std::filesystem::absolute(map.file, ec).string();
  out.brushes = BuildMapBrushes(map, diagnostics);
  out.samples = CollectCubemapSamples(map, out.brushes, diagnostics);
  for (const CubemapSample& s : out.samples) out.vpds.push_back(MakeVpd(s));
  out.geometry = PackSampleGeometry(out, options, map.file, diagnostics);
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    out.vpds[i].mode = out.samples[i].mode;  // a fallback from packing
    out.vpds[i] = RoundedAsStored(out.vpds[i]);
  }
  out.faces = AssignFaceCubemaps(out.brushes, out.samples);
  PatchMaterials(out, options, map.file, diagnostics);
  return out;
}

std::filesystem::path ManifestPath(const std::filesystem::path& out_dir, std::string_view map_name) {
  return out_dir / "maps" / (std::string(map_name) + ".json");
}

std::string WriteCompiledMap(const CompiledMap& map, const std::filesystem::path& out_dir,
                             const std::function<void(const std::string&)>& progress) {
  // A compile killed during its commit left a journal: finish that one before writing over it.
  if (std::string error = RecoverInterruptedCommit(out_dir); !error.empty()) return error;
  StagedFiles staged;
  const auto note = [&](const std::filesystem::path& path) {
    if (progress) progress(path.string());
  };
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (const VpdData& vpd : map.vpds) {
    const auto path = out_dir / "cubemaps" / (vpd.name + ".vpd");
    if (std::string error = staged.Stage(path, VpdText(vpd)); !error.empty()) return error;
    samples.push_back(vpd.name);
    note(path);
  }
  const auto geometry_path = out_dir / "cubemaps" / "geometry.exr";
  if (map.geometry.rows > 0) {
    if (std::string error = WriteGeometryExr(staged, geometry_path.string(), map.geometry); !error.empty()) return error;
    note(geometry_path);
  }
  for (const PatchedMaterial& m : map.materials) {
    const auto path = out_dir / "materials" / (m.name + ".vmt");
    if (std::string error = staged.Stage(path, m.text); !error.empty()) return error;
    note(path);
  }
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const FaceCubemap& f : map.faces) {
    const auto material = map.side_materials.find(f.side_id);
    faces.push_back({{"solid", f.solid_id}, {"side", f.side_id}, {"sample", f.sample},
                     {"material", material == map.side_materials.end() ? "" : material->second}});
  }
  const nlohmann::ordered_json manifest = {{"format", "parallax9-map"}, {"version", kCompiledMapVersion}, {"map", map.name}, {"source", map.source},
                                           {"samples", samples}, {"geometry", map.geometry.rows > 0 ? "cubemaps/geometry.exr" : ""},
                                           {"geometry_rows", map.geometry.rows}, {"faces", faces}};
  const auto manifest_path = ManifestPath(out_dir, map.name);
  if (std::string error = staged.Stage(manifest_path, manifest.dump(1) + "\n"); !error.empty()) return error;
  note(manifest_path);
  return staged.Commit();
}

}  // namespace p9
