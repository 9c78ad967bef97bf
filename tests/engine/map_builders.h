// Maps built in code for engine tests: boxes (optionally transformed) as VMF solids, and maps
// holding env_cubemaps and parallax volumes.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "vmf/vmf.h"

namespace p9::test {

using Transform = glm::dvec3 (*)(glm::dvec3);
inline glm::dvec3 Identity(glm::dvec3 p) { return p; }
// 30 degrees about Z, then moved by (100, -50, 0).
inline glm::dvec3 Rotate30(glm::dvec3 p) {
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  return {c * p.x - s * p.y + 100, s * p.x + c * p.y - 50, p.z};
}

// An axis-aligned box lo..hi (then `t`), sides 1..6 = top, bottom, -x, +x, +y, -y with ids
// first_side.. and Hammer's point order (clockwise seen from outside).
inline VmfSolid Box(int id, glm::dvec3 lo, glm::dvec3 hi, Transform t = Identity, const std::string& material = "x", int first_side = 1) {
  VmfSolid s{id, {}};
  auto side = [&](int sid, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    VmfSide v;
    v.id = first_side + sid - 1;
    v.points = {t(a), t(b), t(c)};
    v.material = material;
    s.sides.push_back(v);
  };
  side(1, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z});
  side(2, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z});
  side(3, {lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}, {lo.x, lo.y, lo.z});
  side(4, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z});
  side(5, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z});
  side(6, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z});
  return s;
}

inline VmfMap EmptyMap(const std::string& file = "t.vmf") {
  VmfMap map;
  map.file = file;
  map.world.id = 1;
  map.world.classname = "worldspawn";
  return map;
}

inline VmfMap MapWithCubemap(std::vector<VmfKeyValue> keys) {
  VmfMap map = EmptyMap();
  VmfEntity cubemap;
  cubemap.id = 7;
  cubemap.classname = "env_cubemap";
  cubemap.keys = std::move(keys);
  map.entities.push_back(cubemap);
  return map;
}

inline void AddCubemap(VmfMap& map, int id, std::vector<VmfKeyValue> keys) {
  VmfEntity cubemap;
  cubemap.id = id;
  cubemap.classname = "env_cubemap";
  cubemap.keys = std::move(keys);
  map.entities.push_back(cubemap);
}

inline void AddVolume(VmfMap& map, int id, const std::string& name, std::vector<VmfSolid> solids) {
  VmfEntity volume;
  volume.id = id;
  volume.classname = "parallax_obb";
  volume.keys = {{"targetname", name}};
  volume.solids = std::move(solids);
  map.entities.push_back(volume);
}

}  // namespace p9::test
