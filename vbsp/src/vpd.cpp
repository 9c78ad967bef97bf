#include "vbsp/vpd.h"

#include <algorithm>
#include <cmath>

#include "tier1/atomicfile.h"
#include "tier1/keyvalues2.h"

namespace p9 {
namespace {

constexpr const char* kElementType = "DmeCubemapParallaxData";

DmFloats Floats(const glm::dvec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }
DmFloats Floats(const glm::dvec4& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), static_cast<float>(v.w)};
}

std::string_view InfluenceName(InfluenceKind kind) {
  switch (kind) {
    case InfluenceKind::kNone: return "none";
    case InfluenceKind::kSphere: return "sphere";
    case InfluenceKind::kVolume: return "volume";
  }
  return "none";
}

struct Reader {
  const DmElement& e;
  const std::string file;
  Diagnostics& diagnostics;
  bool ok = true;

  const DmAttribute* Need(const char* name, DmAttributeType type) {
    const DmAttribute* a = e.Find(name);
    if (a == nullptr || a->type != type || a->is_array) {
      diagnostics.Error({file, 0, 0}, std::string("attribute \"") + name + "\" is missing or not a " + DmAttributeTypeName(type, false));
      ok = false;
      return nullptr;
    }
    return a;
  }
  glm::dvec3 Vec3(const char* name) {
    if (!Need(name, DmAttributeType::Vector3)) return glm::dvec3(0.0);
    const DmFloats f = e.GetFloats(name);
    return {f[0], f[1], f[2]};
  }
  glm::dvec4 Vec4(const char* name) {
    if (!Need(name, DmAttributeType::Vector4)) return glm::dvec4(0.0);
    const DmFloats f = e.GetFloats(name);
    return {f[0], f[1], f[2], f[3]};
  }
  int Int(const char* name) { return Need(name, DmAttributeType::Int) ? e.GetInt(name) : 0; }
  double Float(const char* name) { return Need(name, DmAttributeType::Float) ? e.GetFloat(name) : 0.0; }
  bool Bool(const char* name) { return Need(name, DmAttributeType::Bool) ? e.GetBool(name) : false; }
  std::string String(const char* name) { return Need(name, DmAttributeType::String) ? e.GetString(name) : std::string(); }
};

}  // namespace

std::string CubemapName(const glm::dvec3& origin) {
  // Clamped before the cast (a double beyond long long's range is undefined behaviour to convert);
  // map load refuses origins outside the map limit long before this matters.
  auto i = [](double v) { return std::to_string(static_cast<long long>(std::trunc(std::clamp(std::isfinite(v) ? v : 0.0, -1e15, 1e15)))); };
  return "c" + i(origin.x) + "_" + i(origin.y) + "_" + i(origin.z);
}

VpdData MakeVpd(const CubemapSample& s, int geometry_row) {
  return {CubemapName(s.origin), s.origin, s.size, s.mode, s.auto_mode, s.obb_rows, s.aabb_min, s.aabb_max, s.sphere_radius,
          geometry_row, s.apply_to, s.priority, s.influence, s.influence_radius, s.blend_distance, s.require_inside, s.volume_name};
}

std::string VpdText(const VpdData& d) {
  DmxDocument doc;
  doc.format = "vpd";
  doc.format_version = 1;
  DmElement* e = doc.CreateElement(kElementType, d.name);
  doc.AddRoot(e);
  e->SetFloats("origin", DmAttributeType::Vector3, Floats(d.origin));
  e->SetInt("size", d.size);
  e->SetString("mode", ParallaxModeName(d.mode));
  e->SetBool("auto_mode", d.auto_mode);
  for (int r = 0; r < 3; ++r)
    e->SetFloats("obb_row" + std::to_string(r + 1), DmAttributeType::Vector4, Floats(d.obb_rows[static_cast<std::size_t>(r)]));
  e->SetFloats("aabb_min", DmAttributeType::Vector3, Floats(d.aabb_min));
  e->SetFloats("aabb_max", DmAttributeType::Vector3, Floats(d.aabb_max));
  e->SetFloat("sphere_radius", static_cast<float>(d.sphere_radius));
  e->SetInt("geometry_row", d.geometry_row);
  e->SetInt("hull_row", d.hull_row);
  e->SetInt("geometry_count", d.geometry_count);
  e->SetInt("hull_count", d.hull_count);
  e->SetInt("apply_to", d.apply_to);
  e->SetInt("priority", d.priority);
  e->SetString("influence", InfluenceName(d.influence));
  e->SetFloat("influence_radius", static_cast<float>(d.influence_radius));
  e->SetFloat("blend_distance", static_cast<float>(d.blend_distance));
  e->SetBool("require_inside", d.require_inside);
  e->SetString("volume", d.volume_name);
  return doc.SaveToString();
}

std::string WriteVpd(const std::filesystem::path& path, const VpdData& d) { return WriteFileAtomically(path, VpdText(d)); }

VpdData RoundedAsStored(VpdData d) {
  // Through a volatile float: GCC 12.2's SLP vectorizer drops double->float->double round trips of
  // adjacent values at -O2 (a paired cvtpd2ps/cvtps2pd is treated as a no-op), which left
  // y unrounded here while x and z were rounded.
  auto f = [](double v) {
    volatile float stored = static_cast<float>(v);
    return static_cast<double>(stored);
  };
  auto f3 = [&](glm::dvec3& v) {
    for (int i = 0; i < 3; ++i) v[i] = f(v[i]);
  };
  f3(d.origin);
  f3(d.aabb_min);
  f3(d.aabb_max);
  for (glm::dvec4& row : d.obb_rows)
    for (int i = 0; i < 4; ++i) row[i] = f(row[i]);
  d.sphere_radius = f(d.sphere_radius);
  d.influence_radius = f(d.influence_radius);
  d.blend_distance = f(d.blend_distance);
  return d;
}

std::optional<VpdData> ReadVpd(const std::filesystem::path& path, Diagnostics& diagnostics) {
  DmxDocument doc;
  if (!doc.LoadFromFile(path, &diagnostics)) return std::nullopt;
  if (doc.Roots().empty() || doc.Roots()[0]->GetType() != kElementType) {
    diagnostics.Error({path.string(), 0, 0}, std::string("no ") + kElementType + " root element");
    return std::nullopt;
  }
  Reader r{*doc.Roots()[0], path.string(), diagnostics};
  VpdData d;
  d.name = r.e.GetName();
  d.origin = r.Vec3("origin");
  d.size = r.Int("size");
  const std::string mode = r.String("mode");
  if (auto m = ParseParallaxMode(mode)) d.mode = *m;
  else if (r.ok) {
    diagnostics.Error({path.string(), 0, 0}, "\"mode\" " + QuoteForMessage(mode) + " is not a parallax mode");
    r.ok = false;
  }
  d.auto_mode = r.Bool("auto_mode");
  for (int i = 0; i < 3; ++i) d.obb_rows[static_cast<std::size_t>(i)] = r.Vec4(("obb_row" + std::to_string(i + 1)).c_str());
  d.aabb_min = r.Vec3("aabb_min");
  d.aabb_max = r.Vec3("aabb_max");
  d.sphere_radius = r.Float("sphere_radius");
  d.geometry_row = r.Int("geometry_row");
  // Optional: files written before they were added.
  d.hull_row = r.e.Find("hull_row") ? r.Int("hull_row") : -1;
  d.geometry_count = r.e.Find("geometry_count") ? r.Int("geometry_count") : 0;
  d.hull_count = r.e.Find("hull_count") ? r.Int("hull_count") : 0;
  d.apply_to = r.Int("apply_to");
  d.priority = r.Int("priority");
  const std::string influence = r.String("influence");
  d.influence = influence == "sphere" ? InfluenceKind::kSphere : influence == "volume" ? InfluenceKind::kVolume : InfluenceKind::kNone;
  d.influence_radius = r.Float("influence_radius");
  d.blend_distance = r.e.Find("blend_distance") ? r.Float("blend_distance") : kDefaultBlendDistance;  // optional: older files
  d.require_inside = r.Bool("require_inside");
  d.volume_name = r.String("volume");
  if (!r.ok) return std::nullopt;
  return d;
}

}  // namespace p9
