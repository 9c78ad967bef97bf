// Small maps written as VMF text for the render tests, and a renderer opened on one.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "engine/renderer.h"

namespace p9 {

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// One axis-aligned box as VMF text (Hammer's plane point order, clockwise from outside), every side
// with u along +y and v along -z at `scale` units per texel.
inline std::string BoxSolid(int id, glm::ivec3 lo, glm::ivec3 hi, const std::string& material, const std::string& scale = "0.25") {
  auto p = [](int x, int y, int z) { return "(" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + ")"; };
  const std::string planes[6] = {p(lo.x, hi.y, hi.z) + " " + p(hi.x, hi.y, hi.z) + " " + p(hi.x, lo.y, hi.z),
                                 p(lo.x, lo.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, hi.y, lo.z),
                                 p(lo.x, hi.y, hi.z) + " " + p(lo.x, lo.y, hi.z) + " " + p(lo.x, lo.y, lo.z),
                                 p(hi.x, hi.y, lo.z) + " " + p(hi.x, lo.y, lo.z) + " " + p(hi.x, lo.y, hi.z),
                                 p(hi.x, hi.y, hi.z) + " " + p(lo.x, hi.y, hi.z) + " " + p(lo.x, hi.y, lo.z),
                                 p(hi.x, lo.y, lo.z) + " " + p(lo.x, lo.y, lo.z) + " " + p(lo.x, lo.y, hi.z)};
  std::string out = "\tsolid\n\t{\n\t\t\"id\" \"" + std::to_string(id) + "\"\n";
  for (int s = 0; s < 6; ++s)
    out += "\t\tside\n\t\t{\n\t\t\t\"id\" \"" + std::to_string(id * 10 + s) + "\"\n\t\t\t\"plane\" \"" + planes[s] + "\"\n\t\t\t\"material\" \"" +
           material + "\"\n\t\t\t\"uaxis\" \"[0 1 0 0] " + scale + "\"\n\t\t\t\"vaxis\" \"[0 0 -1 0] " + scale + "\"\n\t\t\t\"rotation\" \"0\"\n" +
           "\t\t\t\"lightmapscale\" \"16\"\n\t\t\t\"smoothing_groups\" \"0\"\n\t\t}\n";
  return out + "\t}\n";
}

inline std::string Vmf(const std::string& world_keys, const std::string& solids, const std::string& entities = "") {
  return "world\n{\n\t\"id\" \"1\"\n\t\"classname\" \"worldspawn\"\n" + world_keys + solids + "}\n" + entities;
}

inline std::unique_ptr<Renderer> Open(const std::filesystem::path& dir, const std::string& vmf_text, Diagnostics& d) {
  WriteText(dir / "map.vmf", vmf_text);
  RenderSetup setup;
  setup.input = dir / "map.vmf";
  setup.games = {dir / "game"};
  setup.cache = dir / "cache";
  setup.cubemap_size = 16;
  return Renderer::Open(setup, d);
}

}  // namespace p9
