#include "large_map.h"

#include <cstdio>
#include <sstream>

#include "tier1/atomicfile.h"

namespace p9 {
namespace {

constexpr int kField = 4000, kCells = 8, kCell = kField / kCells;
const char* const kTextures[] = {"parallax9/wall_a", "parallax9/wall_b", "parallax9/wall_c", "parallax9/wall_d",
                                 "parallax9/wall_1", "parallax9/wall_2", "parallax9/wall_3", "parallax9/wall_4"};

struct Writer {
  std::ostringstream out;
  int id = 1;
  void Side(const char* plane, const char* material, bool horizontal) {
    out << "\t\tside\n\t\t{\n\t\t\t\"id\" \"" << id++ << "\"\n\t\t\t\"plane\" \"" << plane << "\"\n\t\t\t\"material\" \"" << material << "\"\n"
        << (horizontal ? "\t\t\t\"uaxis\" \"[1 0 0 0] 0.25\"\n\t\t\t\"vaxis\" \"[0 -1 0 0] 0.25\"\n"
                       : "\t\t\t\"uaxis\" \"[1 1 0 0] 0.25\"\n\t\t\t\"vaxis\" \"[0 0 -1 0] 0.25\"\n")
        << "\t\t\t\"rotation\" \"0\"\n\t\t\t\"lightmapscale\" \"16\"\n\t\t\t\"smoothing_groups\" \"0\"\n\t\t}\n";
  }
  // An axis-aligned box; `top`, `sides`, `bottom` are its faces' materials (Hammer's plane order).
  void Box(int x0, int y0, int z0, int x1, int y1, int z1, const char* top, const char* sides, const char* bottom) {
    char p[6][160];
    std::snprintf(p[0], sizeof p[0], "(%d %d %d) (%d %d %d) (%d %d %d)", x0, y1, z1, x1, y1, z1, x1, y0, z1);
    std::snprintf(p[1], sizeof p[1], "(%d %d %d) (%d %d %d) (%d %d %d)", x0, y0, z0, x1, y0, z0, x1, y1, z0);
    std::snprintf(p[2], sizeof p[2], "(%d %d %d) (%d %d %d) (%d %d %d)", x0, y1, z1, x0, y0, z1, x0, y0, z0);
    std::snprintf(p[3], sizeof p[3], "(%d %d %d) (%d %d %d) (%d %d %d)", x1, y1, z0, x1, y0, z0, x1, y0, z1);
    std::snprintf(p[4], sizeof p[4], "(%d %d %d) (%d %d %d) (%d %d %d)", x1, y1, z1, x0, y1, z1, x0, y1, z0);
    std::snprintf(p[5], sizeof p[5], "(%d %d %d) (%d %d %d) (%d %d %d)", x1, y0, z0, x0, y0, z0, x0, y0, z1);
    out << "\tsolid\n\t{\n\t\t\"id\" \"" << id++ << "\"\n";
    Side(p[0], top, true);
    Side(p[1], bottom, true);
    for (int i = 2; i < 6; ++i) Side(p[i], sides, false);
    out << "\t}\n";
  }
};

std::string PillarMaterial(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "LARGE/M%03d", index);
  return name;
}

std::string MapText() {
  Writer w;
  w.out << "// large_map.vmf: frame_bench's generated map (bench/frame/large_map.h)\nworld\n{\n\t\"id\" \"" << w.id++
        << "\"\n\t\"mapversion\" \"1\"\n\t\"classname\" \"worldspawn\"\n";
  for (int cx = 0; cx < kCells; ++cx)  // the floor tiles, reflective
    for (int cy = 0; cy < kCells; ++cy)
      w.Box(cx * kCell, cy * kCell, -16, (cx + 1) * kCell, (cy + 1) * kCell, 0, "LARGE/FLOOR", "TOOLS/TOOLSNODRAW", "TOOLS/TOOLSNODRAW");
  // 50 x 40 pillars, 32 x 32 and 96..224 high; the material by region (20 x 10 regions of the field,
  // the last region's pillars sharing material 198), so a material meets few samples.
  for (int i = 0; i < kLargeMapPillars; ++i) {
    const int gx = i % 50, gy = i / 50;
    const int x = 24 + gx * 80, y = 34 + gy * 100, h = 96 + 32 * ((gx * 7 + gy * 3) % 5);
    const int region = std::min((x * 20 / kField) * 10 + (y * 10 / kField), kLargeMapMaterials - 2);
    const std::string m = PillarMaterial(region);
    w.Box(x, y, 0, x + 32, y + 32, h, m.c_str(), m.c_str(), "TOOLS/TOOLSNODRAW");
  }
  w.out << "}\n";
  for (int cx = 0; cx < kCells; ++cx)  // a sample per tile, its volume the tile's box
    for (int cy = 0; cy < kCells; ++cy) {
      const std::string volume = "cell_" + std::to_string(cx) + "_" + std::to_string(cy);
      w.out << "entity\n{\n\t\"id\" \"" << w.id++ << "\"\n\t\"classname\" \"parallax_obb\"\n\t\"targetname\" \"" << volume << "\"\n";
      w.Box(cx * kCell, cy * kCell, 0, (cx + 1) * kCell, (cy + 1) * kCell, 256, "TOOLS/TOOLSTRIGGER", "TOOLS/TOOLSTRIGGER", "TOOLS/TOOLSTRIGGER");
      w.out << "}\nentity\n{\n\t\"id\" \"" << w.id++ << "\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"" << cx * kCell + kCell / 2 << " "
            << cy * kCell + kCell / 2 + 50 << " 64\"\n\t\"cubemapsize\" \"5\"\n\t\"parallaxobb\" \"" << volume << "\"\n}\n";
    }
  w.out << "entity\n{\n\t\"id\" \"" << w.id++
        << "\"\n\t\"classname\" \"point_camera\"\n\t\"targetname\" \"large_camera\"\n\t\"origin\" \"-200 -200 480\"\n\t\"angles\" \"12 45 0\"\n}\n";
  w.out << "entity\n{\n\t\"id\" \"" << w.id++
        << "\"\n\t\"classname\" \"light_environment\"\n\t\"origin\" \"0 0 512\"\n\t\"pitch\" \"-60\"\n\t\"angles\" \"0 30 0\"\n"
           "\t\"_light\" \"255 250 240 300\"\n\t\"_ambient\" \"60 64 72 100\"\n}\n";
  return w.out.str();
}

std::string MaterialText(int index) {
  // Every fourth pillar material reflects, and the floor.
  const bool floor = index == kLargeMapMaterials - 1;
  std::string text = "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"";
  text += floor ? "parallax9/floor_mirror" : kTextures[index % 8];
  text += "\"\n";
  if (floor || index % 4 == 0) text += "\t\"$envmap\" \"env_cubemap\"\n\t\"$envmaptint\" \"[.5 .5 .5]\"\n";
  return text + "}\n";
}

// Writes only when the contents differ, so the compile's stamp stays valid across runs.
std::string WriteIfChanged(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (std::filesystem::exists(path)) {
    std::FILE* f = std::fopen(path.string().c_str(), "rb");
    std::string old;
    if (f != nullptr) {
      char buf[65536];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) old.append(buf, n);
      std::fclose(f);
    }
    if (old == text) return {};
  }
  return WriteFileAtomically(path, text);
}

}  // namespace

std::string WriteLargeMap(const std::filesystem::path& dir) {
  if (std::string e = WriteIfChanged(dir / "large_map.vmf", MapText()); !e.empty()) return e;
  for (int i = 0; i < kLargeMapMaterials; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, i == kLargeMapMaterials - 1 ? "floor.vmt" : "m%03d.vmt", i);
    if (std::string e = WriteIfChanged(dir / "game" / "materials" / "large" / name, MaterialText(i)); !e.empty()) return e;
  }
  return {};
}

}  // namespace p9
