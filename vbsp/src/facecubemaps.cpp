#include "vbsp/facecubemaps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>

#include "tier1/toolmaterials.h"
#include "vbsp/worldmesh.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

glm::dvec3 Centre(const Winding& winding) {
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& v : winding) sum += v;
  return winding.empty() ? sum : sum / static_cast<double>(winding.size());
}

int ForcedSample(int side_id, const std::vector<CubemapSample>& samples) {
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (std::find(samples[i].sides.begin(), samples[i].sides.end(), side_id) != samples[i].sides.end()) return static_cast<int>(i);
  return -1;
}

// The nearest sample to `centre`; with `plane`, only samples strictly in front of it.
int NearestSample(const glm::dvec3& centre, const std::vector<CubemapSample>& samples, const Plane* plane) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (plane != nullptr && glm::dot(plane->normal, samples[i].origin) - plane->dist <= 0) continue;
    const double distance = glm::distance(centre, samples[i].origin);
    if (distance < best_distance) {
      best_distance = distance;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::string Row(const glm::dvec4& r) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.9g %.9g %.9g %.9g]", r.x, r.y, r.z, r.w);
  return text;
}

}  // namespace

std::vector<FaceCubemap> AssignFaceCubemaps(const std::vector<CompiledBrush>& brushes, const std::vector<CubemapSample>& samples) {
  std::vector<FaceCubemap> out;
  if (samples.empty()) return out;
  for (const CompiledBrush& brush : brushes) {
    if (!IsDrawnBrushEntity(brush.owner.classname)) continue;
    for (const BrushSide& side : brush.sides) {
      if (IsNeverDrawnToolMaterial(side.material) || side.winding.empty()) continue;
      int sample = ForcedSample(side.id, samples);
      const glm::dvec3 centre = Centre(side.winding);
      if (sample < 0) sample = NearestSample(centre, samples, &side.plane);
      if (sample < 0) sample = NearestSample(centre, samples, nullptr);
      out.push_back({brush.solid_id, side.id, sample});
    }
  }
  return out;
}

std::string PatchedMaterialName(std::string_view map, std::string_view material, const glm::dvec3& origin) {
  const std::string name = ToLowerForwardSlashes(material);
  const std::string cubemap = CubemapName(origin);  // "c<x>_<y>_<z>"
  return "maps/" + std::string(map) + "/" + name + "_" + cubemap.substr(1);
}

std::string PatchedMaterialText(std::string_view original, std::string_view map, const VpdData& vpd) {
  std::string text = "// Written by parallax9 compile: " + std::string(original) + " reflecting " + vpd.name + " (" +
                     std::string(ParallaxModeName(vpd.mode)) + ")\n";
  text += "\"patch\"\n{\n\t\"include\" \"materials/" + std::string(original) + ".vmt\"\n\t\"insert\"\n\t{\n";
  text += "\t\t\"$envmap\" \"maps/" + std::string(map) + "/" + vpd.name + "\"\n";
  if (vpd.mode != ParallaxMode::kNone) {
    text += "\t\t\"$envmapparallax\" \"1\"\n";
    if (vpd.mode == ParallaxMode::kAabb || vpd.mode == ParallaxMode::kObb)
      for (int i = 0; i < 3; ++i)
        text += "\t\t\"$envmapparallaxobb" + std::to_string(i + 1) + "\" \"" + Row(vpd.obb_rows[static_cast<std::size_t>(i)]) + "\"\n";
    auto integer = [](double v) { return std::to_string(static_cast<long long>(std::trunc(v))); };
    text += "\t\t\"$envmaporigin\" \"[" + integer(vpd.origin.x) + " " + integer(vpd.origin.y) + " " + integer(vpd.origin.z) + "]\"\n";
  }
  text += "\t}\n}\n";
  return text;
}

}  // namespace p9
