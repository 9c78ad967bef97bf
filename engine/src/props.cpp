#include "engine/props.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <system_error>
#include <tuple>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "engine/camera.h"  // AngleMatrix
#include "vbsp/winding.h"  // kMaxMapCoord
#include "entitykeys.h"
#include "filesystem/filesystem.h"
#include "materialsystem/icubemaptexture.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

struct PropReporter {
  const VmfMap& map;
  const VmfEntity& entity;
  Diagnostics& diagnostics;
  void Error(const std::string& message) const {
    diagnostics.Error({map.file, 0, 0}, entity.classname + " entity " + std::to_string(entity.id) + ": " + message);
  }
};

std::optional<glm::dvec3> TripleKey(const VmfEntity& e, std::string_view key, std::optional<glm::dvec3> fallback, std::string_view form,
                                    const PropReporter& r) {
  const auto text = e.Get(key);
  if (!text || text->empty()) {
    if (!fallback) r.Error("has no \"" + std::string(key) + "\"");
    return fallback;
  }
  if (auto v = detail::ParseTripleKey(*text)) return v;
  r.Error("\"" + std::string(key) + "\" " + QuoteForMessage(*text) + " is not three numbers (" + std::string(form) + ")");
  return std::nullopt;
}

// ---- OBJ ----------------------------------------------------------------------------------------

// What LoadObjModel learns from the text before tinyobjloader reads it: the usemtl names (which
// tinyobjloader keeps only for materials an .mtl defines), the line of every face, and
// line-numbered errors for what tinyobjloader would silently read as 0 or misread.
struct ObjScan {
  std::vector<std::string> material_names;
  std::vector<int> face_lines;
  bool ok = true;
};

// tinyobjloader's safeGetline: "\n", "\r\n" and "\r" all end a line.
bool NextLine(std::istream& in, std::string& line) {
  line.clear();
  if (in.peek() == std::char_traits<char>::eof()) return false;
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    if (c == '\n') break;
    if (c == '\r') {
      if (in.peek() == '\n') in.get();
      break;
    }
    line += static_cast<char>(c);
  }
  return true;
}

std::vector<std::string> Tokens(const char* text) {
  std::vector<std::string> out;
  while (*text != '\0') {
    text += std::strspn(text, " \t\r");
    const std::size_t n = std::strcspn(text, " \t\r");
    if (n == 0) break;
    out.emplace_back(text, n);
    text += n;
  }
  return out;
}

constexpr std::size_t kMaxFaceVertices = 255;  // tinyobjloader stores face sizes as unsigned char

ObjScan ScanObj(const std::string& text, const std::string& file, Diagnostics& diagnostics) {
  ObjScan scan;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto error = [&](const std::string& message) {
    diagnostics.Error({file, number, 0}, message);
    scan.ok = false;
  };
  while (NextLine(in, line)) {
    ++number;
    const char* token = line.c_str();  // as tinyobjloader: the line ends at a NUL byte
    token += std::strspn(token, " \t");
    const bool space1 = token[0] != '\0' && (token[1] == ' ' || token[1] == '\t');
    const bool space2 = token[0] != '\0' && token[1] != '\0' && (token[2] == ' ' || token[2] == '\t');
    if (std::strncmp(token, "usemtl", 6) == 0) {
      const auto names = Tokens(token + 6);
      if (names.empty()) error("usemtl without a material name");
      else if (std::find(scan.material_names.begin(), scan.material_names.end(), names[0]) == scan.material_names.end())
        scan.material_names.push_back(names[0]);
    } else if (token[0] == 'f' && space1) {
      const std::size_t count = Tokens(token + 2).size();
      if (count < 3) error("face with " + std::to_string(count) + " vertices (a face needs at least 3)");
      else if (count > kMaxFaceVertices) error("face with " + std::to_string(count) + " vertices (at most 255 are supported)");
      scan.face_lines.push_back(number);
    } else if (token[0] == 'v' && (space1 || ((token[1] == 'n' || token[1] == 't') && space2))) {
      const char kind = space1 ? 'v' : token[1];
      const auto values = Tokens(token + (space1 ? 2 : 3));
      const std::size_t lo = kind == 't' ? 1 : 3, hi = kind == 'v' ? 7 : 3;
      const std::string name = kind == 'v' ? "v" : kind == 'n' ? "vn" : "vt";
      if (values.size() < lo || values.size() > hi)
        error(name + " line with " + std::to_string(values.size()) + " values (expected " +
              (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) + ")");
      for (const std::string& v : values) {
        // tinyobjloader stores floats: 1e39 is finite here but infinite there.
        const std::optional<double> parsed = ParseFiniteNumber(v);
        if (!parsed || std::fabs(*parsed) > std::numeric_limits<float>::max()) {
          error(name + " value " + QuoteForMessage(v) + " is not a finite number in float range");
          break;
        }
      }
    }
  }
  return scan;
}

// Gives tinyobjloader a material for every usemtl name, so faces keep their material's name.
class UsemtlMaterials final : public tinyobj::MaterialReader {
 public:
  explicit UsemtlMaterials(const std::vector<std::string>& names) : names_(names) {}
  bool operator()(const std::string& /*mtl file*/, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* ids,
                  std::string* /*warn*/, std::string* /*err*/) override {
    for (const std::string& name : names_)
      if (ids->find(name) == ids->end()) {
        tinyobj::material_t material{};
        material.name = name;
        (*ids)[name] = static_cast<int>(materials->size());
        materials->push_back(material);
      }
    return true;  // .mtl files themselves are not read: the VMT is the material
  }

 private:
  const std::vector<std::string>& names_;
};

constexpr std::string_view kInjectedMtllib = "mtllib p9-usemtl-names\n";

// tinyobjloader's messages count the injected first line: "line 12" -> "line 11". Returns the
// (corrected) line the message names, 0 if none.
int FixLineNumbers(std::string& message) {
  std::string out;
  int line = 0;
  std::size_t i = 0;
  while (i < message.size()) {
    const std::size_t at = message.find("line ", i);
    if (at == std::string::npos) {
      out += message.substr(i);
      break;
    }
    std::size_t digits = at + 5;
    while (digits < message.size() && std::isdigit(static_cast<unsigned char>(message[digits]))) ++digits;
    out += message.substr(i, at + 5 - i);
    if (digits > at + 5 && digits - at - 5 <= 9) {
      line = std::max(1, std::stoi(message.substr(at + 5, digits - at - 5)) - 1);
      out += std::to_string(line);
    }
    i = digits;
  }
  message = out;
  return line;
}

void ReportLines(const std::string& text, const std::string& file, Severity severity, Diagnostics& diagnostics) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line == "." || line.find("out of bounds") != std::string::npos) continue;  // bounds: checked below, per face
    const int number = FixLineNumbers(line);
    diagnostics.Report(severity, {file, number, 0}, "tinyobjloader: " + line);
  }
}

bool Finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Corner {
  int v = -1, vn = -1, vt = -1;
  auto operator<=>(const Corner&) const = default;
};

class MeshBuilder {
 public:
  MeshBuilder(const tinyobj::attrib_t& attrib, std::size_t material_count) : attrib_(attrib), triangles_(material_count + 1) {}

  // One polygon, counter-clockwise seen from the front; fan-triangulated, winding reversed.
  void AddFace(const std::vector<Corner>& corners, int material_id) {
    std::vector<std::uint32_t>& out = triangles_[static_cast<std::size_t>(material_id + 1)];
    const bool has_normals = std::all_of(corners.begin(), corners.end(), [](const Corner& c) { return c.vn >= 0; });
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      const Corner tri[3] = {corners[0], corners[i], corners[i + 1]};
      glm::vec3 flat(0.0f);
      if (!has_normals) {
        const glm::vec3 p0 = Position(tri[0].v), p1 = Position(tri[1].v), p2 = Position(tri[2].v);
        const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
        if (glm::length(n) == 0.0f) continue;  // no area and no normal to shade with
        flat = glm::normalize(n);
      }
      for (const int k : {0, 2, 1}) out.push_back(Vertex(tri[k], has_normals, flat));
    }
  }

  ModelMesh Finish(const std::vector<std::string>& names, const std::string& file, Diagnostics& diagnostics) {
    if (!triangles_[0].empty())
      diagnostics.Warning({file, 0, 0}, names.empty() ? "the model has no usemtl: its faces have no material"
                                                      : "faces before the first usemtl have no material");
    for (std::size_t m = 0; m < triangles_.size(); ++m) {
      if (triangles_[m].empty()) continue;
      ModelBatch batch;
      batch.material = m == 0 ? std::string() : names[m - 1];
      batch.first_index = static_cast<std::uint32_t>(mesh_.indices.size());
      batch.index_count = static_cast<std::uint32_t>(triangles_[m].size());
      mesh_.indices.insert(mesh_.indices.end(), triangles_[m].begin(), triangles_[m].end());
      mesh_.batches.push_back(std::move(batch));
    }
    if (!mesh_.vertices.empty()) {
      mesh_.bounds_min = mesh_.bounds_max = mesh_.vertices[0].pos;
      for (const ModelVertex& v : mesh_.vertices) {
        mesh_.bounds_min = glm::min(mesh_.bounds_min, v.pos);
        mesh_.bounds_max = glm::max(mesh_.bounds_max, v.pos);
      }
    }
    return std::move(mesh_);
  }

 private:
  glm::vec3 Position(int v) const {
    const auto i = static_cast<std::size_t>(v) * 3;
    return {attrib_.vertices[i], attrib_.vertices[i + 1], attrib_.vertices[i + 2]};
  }

  std::uint32_t Vertex(const Corner& c, bool shared, const glm::vec3& flat) {
    if (shared)
      if (const auto it = shared_.find(c); it != shared_.end()) return it->second;
    ModelVertex vertex;
    vertex.pos = Position(c.v);
    if (shared) {
      const auto i = static_cast<std::size_t>(c.vn) * 3;
      const glm::vec3 n(attrib_.normals[i], attrib_.normals[i + 1], attrib_.normals[i + 2]);
      vertex.normal = glm::length(n) > 0.0f ? glm::normalize(n) : n;
    } else {
      vertex.normal = flat;
    }
    if (c.vt >= 0) {
      const auto i = static_cast<std::size_t>(c.vt) * 2;
      vertex.uv = {attrib_.texcoords[i], 1.0f - attrib_.texcoords[i + 1]};
    }
    const auto index = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.push_back(vertex);
    if (shared) shared_.emplace(c, index);
    return index;
  }

  const tinyobj::attrib_t& attrib_;
  std::vector<std::vector<std::uint32_t>> triangles_;  // [material id + 1]: 0 = no usemtl yet
  std::map<Corner, std::uint32_t> shared_;
  ModelMesh mesh_;
};

}  // namespace

std::uint32_t PropInstance::CubemapGeometry() const { return is_static ? CUBEMAP_APPLY_STATIC_PROPS : CUBEMAP_APPLY_DYNAMIC_PROPS; }

bool IsPropClassname(std::string_view classname) {
  for (const char* name : {"prop_static", "prop_dynamic", "prop_dynamic_override", "prop_physics", "prop_physics_override"})
    if (EqualsIgnoreCase(classname, name)) return true;
  return false;
}

std::string NormalizeModelName(std::string_view model) {
  std::string out(model);
  std::replace(out.begin(), out.end(), '\\', '/');
  while (!out.empty() && out.front() == '/') out.erase(0, 1);
  return out;
}

std::array<float, 12> ModelToWorld(const glm::dvec3& origin, const glm::dvec3& angles, double scale) {
  const glm::dmat3 m = AngleMatrix(angles);
  std::array<float, 12> rows{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rows[static_cast<std::size_t>(4 * i + j)] = static_cast<float>(m[j][i] * scale);
    rows[static_cast<std::size_t>(4 * i + 3)] = static_cast<float>(origin[i]);
  }
  return rows;
}

namespace {

bool IsDrawnModelFormat(std::string_view name) { return HasSuffixIgnoreCase(name, ".obj") || HasSuffixIgnoreCase(name, ".mdl"); }

std::string SearchPathList(const FileSystem& files) {
  std::string out;
  for (const std::string& path : files.SearchPaths()) out += (out.empty() ? "" : ", ") + path;
  return out.empty() ? "none given" : out;
}

// The model's FileSystem name and where it was found; nullopt when no search path has it or the
// name leaves the search paths.
std::optional<std::pair<std::string, std::string>> FindModel(const FileSystem& files, std::string_view model) {
  const std::string name = NormalizeModelName(model);
  if (name.empty() || name.find("..") != std::string::npos) return std::nullopt;
  const std::optional<FileLocation> found = files.Find(name);
  if (!found) return std::nullopt;
  return std::make_pair(name, found->origin);
}

// The prop's keys other than its model; false when one is bad (reported).
bool ReadPlacement(const VmfEntity& e, const PropReporter& r, PropInstance& p) {
  auto origin = TripleKey(e, "origin", std::nullopt, "x y z", r);
  // Beyond Source's map limit the float model_to_world rows overflow (and nothing is drawn there).
  if (origin && (std::fabs(origin->x) > kMaxMapCoord || std::fabs(origin->y) > kMaxMapCoord || std::fabs(origin->z) > kMaxMapCoord)) {
    r.Error("\"origin\" " + QuoteForMessage(e.GetOr("origin", "")) + " is outside the map limit ±16384");
    origin.reset();
  }
  const auto angles = TripleKey(e, "angles", glm::dvec3(0.0), "pitch yaw roll", r);
  bool ok = origin && angles;
  if (const auto text = e.Get("modelscale"); text && !text->empty()) {
    const auto value = ParseFiniteNumber(*text);
    if (value && *value > 0) p.scale = *value;
    else r.Error("\"modelscale\" " + QuoteForMessage(*text) + " is not a positive number"), ok = false;
  }
  if (const auto text = e.Get("skin"); text && !text->empty()) {
    const auto value = ParseFiniteNumber(*text);
    if (value && *value >= 0 && *value <= 1e6 && std::floor(*value) == *value) p.skin = static_cast<int>(*value);
    else r.Error("\"skin\" " + QuoteForMessage(*text) + " is not a whole number from 0"), ok = false;
  }
  if (!ok) return false;
  p.origin = *origin;
  p.angles = *angles;
  return true;
}

}  // namespace

std::vector<PropInstance> CollectProps(const VmfMap& map, const FileSystem& files, Diagnostics& diagnostics) {
  std::vector<PropInstance> props;
  std::set<std::string> warned_formats;
  for (const VmfEntity& e : map.entities) {
    if (!IsPropClassname(e.classname)) continue;
    const PropReporter r{map, e, diagnostics};
    const std::string_view model = e.GetOr("model", "");
    if (model.empty()) {
      r.Error("has no \"model\"");
      continue;
    }
    if (!IsDrawnModelFormat(model)) {
      if (warned_formats.insert(ToLower(NormalizeModelName(model))).second)
        diagnostics.Warning({map.file, 0, 0}, "model " + QuoteForMessage(model) + " (first used by " + e.classname + " entity " +
                                                  std::to_string(e.id) + ") is neither an .mdl nor an .obj file, so props using it are skipped");
      continue;
    }
    PropInstance p;
    if (!ReadPlacement(e, r, p)) continue;
    const auto found = FindModel(files, model);
    if (!found) {
      r.Error("model " + QuoteForMessage(model) + " is in no search path (searched: " + SearchPathList(files) + ")");
      continue;
    }
    p.entity_id = e.id;
    p.classname = e.classname;
    p.targetname = std::string(e.GetOr("targetname", ""));
    p.model = std::string(model);
    std::tie(p.model_file, p.model_origin) = *found;
    p.model_to_world = ModelToWorld(p.origin, p.angles, p.scale);
    p.is_static = EqualsIgnoreCase(e.classname, "prop_static");
    props.push_back(std::move(p));
  }
  return props;
}

std::vector<PropInstance> CollectStaticProps(const BspStaticProps& lump, const std::string& bsp_file, const FileSystem& files,
                                             Diagnostics& diagnostics) {
  constexpr std::uint32_t kUseLightingOrigin = 0x2;  // STATIC_PROP_USE_LIGHTING_ORIGIN (public/gamebspfile.h)
  std::vector<PropInstance> props;
  std::map<std::string, std::optional<std::pair<std::string, std::string>>> found;  // per model name
  std::map<std::string, int> missing;
  for (std::size_t i = 0; i < lump.props.size(); ++i) {
    const BspStaticProp& s = lump.props[i];
    auto [it, added] = found.try_emplace(s.model);
    if (added && IsDrawnModelFormat(s.model)) it->second = FindModel(files, s.model);
    if (!it->second) {
      ++missing[s.model];
      continue;
    }
    PropInstance p;
    p.entity_id = static_cast<int>(i);
    p.classname = "static_prop";
    p.model = s.model;
    std::tie(p.model_file, p.model_origin) = *it->second;
    p.origin = glm::dvec3(s.origin);
    p.angles = glm::dvec3(s.angles);
    p.scale = s.uniform_scale > 0 && std::isfinite(s.uniform_scale) ? s.uniform_scale : 1.0;
    p.skin = std::max(0, s.skin);
    p.static_prop = static_cast<int>(i);
    if ((s.flags & kUseLightingOrigin) != 0) p.lighting_origin = glm::dvec3(s.lighting_origin);
    p.model_to_world = ModelToWorld(p.origin, p.angles, p.scale);
    p.is_static = true;
    props.push_back(std::move(p));
  }
  for (const auto& [model, n] : missing)
    diagnostics.Warning({bsp_file, 0, 0}, "static prop model " + QuoteForMessage(model) + " (" + std::to_string(n) + (n == 1 ? " prop" : " props") +
                                              ") is not drawn: " + (IsDrawnModelFormat(model) ? "it is in no search path (searched: " + SearchPathList(files) + ")"
                                                                                              : std::string("it is neither an .mdl nor an .obj file")));
  return props;
}

std::optional<ModelMesh> LoadPropModel(const FileSystem& files, const PropInstance& prop, Diagnostics& diagnostics) {
  if (HasSuffixIgnoreCase(prop.model_file, ".mdl")) return LoadMdlModel(files, prop.model_file, prop.skin, diagnostics);
  const FileData data = files.ReadFile(prop.model_file);
  if (!data.Ok()) {
    diagnostics.Error({prop.model_file, 0, 0}, data.error.empty() ? "cannot read the model" : data.error);
    return std::nullopt;
  }
  return LoadObjModelText(std::string(data.Text()), data.origin, diagnostics);
}

std::optional<ModelMesh> LoadObjModel(const std::filesystem::path& path, Diagnostics& diagnostics) {
  const std::string file = path.string();
  std::ifstream stream(path, std::ios::binary);
  std::error_code error;
  if (!stream || std::filesystem::is_directory(path, error)) {
    diagnostics.Error({file, 0, 0}, "cannot read the model");
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  return LoadObjModelText(buffer.str(), file, diagnostics);
}

std::optional<ModelMesh> LoadObjModelText(const std::string& text, const std::string& file, Diagnostics& diagnostics) {
  const ObjScan scan = ScanObj(text, file, diagnostics);
  if (!scan.ok) return std::nullopt;

  std::istringstream in(std::string(kInjectedMtllib) + text);
  UsemtlMaterials reader(scan.material_names);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // triangulate = false: tinyobjloader's triangulation reads positions before any index check.
  const bool loaded = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, /*triangulate=*/false);
  ReportLines(warn, file, Severity::Warning, diagnostics);
  if (!loaded || !err.empty()) {
    if (err.empty()) err = "could not read the file";
    ReportLines(err, file, Severity::Error, diagnostics);
    return std::nullopt;
  }

  const int positions = static_cast<int>(attrib.vertices.size() / 3);
  const int normals = static_cast<int>(attrib.normals.size() / 3);
  const int texcoords = static_cast<int>(attrib.texcoords.size() / 2);
  MeshBuilder builder(attrib, materials.size());
  std::size_t face = 0;
  bool ok = true;
  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    std::size_t next = 0;
    for (std::size_t f = 0; f < mesh.num_face_vertices.size(); ++f, ++face) {
      const int line = face < scan.face_lines.size() ? scan.face_lines[face] : 0;
      const std::size_t count = mesh.num_face_vertices[f];
      if (next + count > mesh.indices.size() || f >= mesh.material_ids.size()) {
        diagnostics.Error({file, line, 0}, "tinyobjloader returned inconsistent face data");
        return std::nullopt;
      }
      std::vector<Corner> corners;
      for (std::size_t k = 0; k < count; ++k) {
        const tinyobj::index_t& index = mesh.indices[next + k];
        const auto check = [&](int value, int size, bool optional, const char* what) {
          if ((optional && value == -1) || (value >= 0 && value < size)) return true;
          const std::string which = value >= 0 ? std::string(what) + " " + std::to_string(value + 1) : std::string("a ") + what + " before the first";
          diagnostics.Error({file, line, 0}, "face refers to " + which + " but the file has " + std::to_string(size));
          return false;
        };
        if (!check(index.vertex_index, positions, false, "vertex") || !check(index.normal_index, normals, true, "normal") ||
            !check(index.texcoord_index, texcoords, true, "texture coordinate")) {
          ok = false;
          break;
        }
        corners.push_back({index.vertex_index, index.normal_index, index.texcoord_index});
      }
      next += count;
      const int material = mesh.material_ids[f];
      if (ok) builder.AddFace(corners, material >= 0 && static_cast<std::size_t>(material) < materials.size() ? material : -1);
    }
  }
  if (!ok) return std::nullopt;
  std::vector<std::string> names;
  for (const auto& m : materials) names.push_back(m.name);
  ModelMesh mesh = builder.Finish(names, file, diagnostics);
  for (const ModelVertex& v : mesh.vertices)
    if (!Finite(v.pos) || !Finite(v.normal) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) {
      diagnostics.Error({file, 0, 0}, "the model has a value that is not a finite number");
      return std::nullopt;
    }
  if (mesh.indices.empty()) {
    diagnostics.Error({file, 0, 0}, "the model has no triangles");
    return std::nullopt;
  }
  return mesh;
}

glm::dvec3 LightingOrigin(const PropInstance& prop, const ModelMesh& mesh) {
  if (prop.lighting_origin) return *prop.lighting_origin;
  const glm::dvec3 centre = (glm::dvec3(mesh.bounds_min) + glm::dvec3(mesh.bounds_max)) * 0.5;
  glm::dvec3 world{0.0};
  for (int i = 0; i < 3; ++i) {
    const auto row = static_cast<std::size_t>(4 * i);
    world[i] = prop.model_to_world[row] * centre.x + prop.model_to_world[row + 1] * centre.y + prop.model_to_world[row + 2] * centre.z +
               prop.model_to_world[row + 3];
  }
  return world;
}

}  // namespace p9
