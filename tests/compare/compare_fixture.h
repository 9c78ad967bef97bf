// The VMF of bsp_fixture.h's room, as Hammer would have saved it before VBSP compiled it: the
// 512 x 512 x 256 room (inside -256..256, -256..256, 0..256) walled by six 16-unit brushes, the
// floor's top dev/p9_floor, an env_cubemap linked to a parallax_obb filling the room, and a game
// folder whose dev/p9_floor reflects env_cubemap (so parallax9 patches it, as VBSP did).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace p9::test {

struct CompareVmfOptions {
  std::string cubemap_origin = "0 0 64";
  std::string cubemapsize = "5";  // 2^(5-1) = 16 px, the fixture BSP's dcubemapsample_t size 5
  bool volume = true;             // the parallax_obb and the env_cubemap's parallaxobb key
};

// One VMF solid: an axis-aligned box with Hammer's point order (clockwise seen from outside),
// `top` on its +z face and `rest` on the others.
inline std::string VmfBox(int& id, glm::dvec3 lo, glm::dvec3 hi, const std::string& top, const std::string& rest) {
  auto p = [](double x, double y, double z) {
    auto n = [](double v) { return std::to_string(static_cast<long long>(v)); };
    return "(" + n(x) + " " + n(y) + " " + n(z) + ")";
  };
  const std::vector<std::pair<std::string, std::string>> sides = {
      {p(lo.x, hi.y, hi.z) + " " + p(hi.x, hi.y, hi.z) + " " + p(hi.x, lo.y, hi.z), top},
      {p(lo.x, lo.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, hi.y, lo.z), rest},
      {p(lo.x, hi.y, hi.z) + " " + p(lo.x, lo.y, hi.z) + " " + p(lo.x, lo.y, lo.z), rest},
      {p(hi.x, hi.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, lo.y, hi.z), rest},
      {p(hi.x, hi.y, hi.z) + " " + p(lo.x, hi.y, hi.z) + " " + p(lo.x, hi.y, lo.z), rest},
      {p(hi.x, lo.y, lo.z) + " " + p(lo.x, lo.y, lo.z) + " " + p(lo.x, lo.y, hi.z), rest},
  };
  std::string t = "\tsolid\n\t{\n\t\t\"id\" \"" + std::to_string(id++) + "\"\n";
  for (const auto& [plane, material] : sides)
    t += "\t\tside\n\t\t{\n\t\t\t\"id\" \"" + std::to_string(id++) + "\"\n\t\t\t\"plane\" \"" + plane + "\"\n\t\t\t\"material\" \"" + material +
         "\"\n\t\t\t\"uaxis\" \"[1 0 0 0] 0.25\"\n\t\t\t\"vaxis\" \"[0 -1 0 0] 0.25\"\n\t\t\t\"rotation\" \"0\"\n\t\t\t\"lightmapscale\" \"16\"\n"
         "\t\t\t\"smoothing_groups\" \"0\"\n\t\t}\n";
  return t + "\t}\n";
}

inline std::string CompareVmfText(const CompareVmfOptions& o = {}) {
  int id = 2;
  const std::string wall = "dev/p9_wall";
  std::string t = "world\n{\n\t\"id\" \"1\"\n\t\"classname\" \"worldspawn\"\n\t\"skyname\" \"sky_day01_01\"\n";
  t += VmfBox(id, {-272, -272, -16}, {272, 272, 0}, "dev/p9_floor", "tools/toolsnodraw");
  t += VmfBox(id, {-272, -272, 256}, {272, 272, 272}, "tools/toolsnodraw", wall);
  t += VmfBox(id, {-272, -256, 0}, {-256, 256, 256}, wall, wall);
  t += VmfBox(id, {256, -256, 0}, {272, 256, 256}, wall, wall);
  t += VmfBox(id, {-256, -272, 0}, {256, -256, 256}, wall, wall);
  t += VmfBox(id, {-256, 256, 0}, {256, 272, 256}, wall, wall);
  t += "}\n";
  if (o.volume) {
    t += "entity\n{\n\t\"id\" \"" + std::to_string(id++) + "\"\n\t\"classname\" \"parallax_obb\"\n\t\"targetname\" \"room\"\n";
    t += VmfBox(id, {-256, -256, 0}, {256, 256, 256}, "tools/toolstrigger", "tools/toolstrigger") + "}\n";
  }
  t += "entity\n{\n\t\"id\" \"" + std::to_string(id++) + "\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"" + o.cubemap_origin +
       "\"\n\t\"cubemapsize\" \"" + o.cubemapsize + "\"\n" + (o.volume ? "\t\"parallaxobb\" \"room\"\n" : "") + "}\n";
  return t;
}

// Writes DIR/<name>.vmf and DIR/vmfgame (a gameinfo.txt mounting the folder itself, and
// materials/dev/p9_{floor,wall}.vmt); returns the VMF's path.
inline std::filesystem::path WriteCompareVmf(const std::filesystem::path& dir, const CompareVmfOptions& o = {},
                                             const std::string& name = "p9_box") {
  std::filesystem::create_directories(dir / "vmfgame/materials/dev");
  std::ofstream(dir / "vmfgame/gameinfo.txt") << "\"GameInfo\"\n{\n\tgame \"p9 compare\"\n\tFileSystem\n\t{\n\t\tSearchPaths\n\t\t{\n"
                                                 "\t\t\tgame\t|gameinfo_path|.\n\t\t}\n\t}\n}\n";
  std::ofstream(dir / "vmfgame/materials/dev/p9_floor.vmt") << "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_grey\"\n\t\"$envmap\" \"env_cubemap\"\n}\n";
  std::ofstream(dir / "vmfgame/materials/dev/p9_wall.vmt") << "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_grey\"\n}\n";
  const auto path = dir / (name + ".vmf");
  std::ofstream(path) << CompareVmfText(o);
  return path;
}

}  // namespace p9::test
