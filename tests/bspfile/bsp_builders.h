// Small maps built in code for the bspfile tests (and the fuzz seeds): a box room seen from
// inside with analytic positions, normals and texture coordinates, a displacement, props.
#pragma once

#include <cstring>
#include <regex>
#include <string>
#include <vector>

#include "bspfile/bspfile.h"

namespace p9::test {

class BspBuilder {
 public:
  BspBuilder() { file.edges.push_back({{0, 0}}); }  // edge 0 is never used (a negative surfedge cannot name it)

  int AddTexinfo(const std::string& material, int width, int height, glm::vec4 s, glm::vec4 t, std::int32_t flags = 0) {
    BspTexdata texdata;
    texdata.material = material;
    texdata.width = texdata.view_width = width;
    texdata.height = texdata.view_height = height;
    file.texdata.push_back(texdata);
    BspTexinfo texinfo;
    texinfo.texture_vecs = {s, t};
    texinfo.flags = flags;
    texinfo.texdata = static_cast<std::int32_t>(file.texdata.size() - 1);
    file.texinfo.push_back(texinfo);
    return static_cast<int>(file.texinfo.size() - 1);
  }

  // A face with `points` in order; odd edges are stored reversed with a negative surfedge so
  // both signs are exercised.
  int AddFace(const std::vector<glm::vec3>& points, glm::vec3 normal, float dist, int side, int texinfo) {
    file.planes.push_back({normal, dist, 0});
    BspFace face;
    face.planenum = static_cast<std::uint16_t>(file.planes.size() - 1);
    face.side = static_cast<std::uint8_t>(side);
    face.texinfo = static_cast<std::int16_t>(texinfo);
    face.firstedge = static_cast<std::int32_t>(file.surfedges.size());
    face.numedges = static_cast<std::int16_t>(points.size());
    const auto first = static_cast<std::uint16_t>(file.vertexes.size());
    file.vertexes.insert(file.vertexes.end(), points.begin(), points.end());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto a = static_cast<std::uint16_t>(first + i), b = static_cast<std::uint16_t>(first + (i + 1) % points.size());
      const auto edge = static_cast<std::int32_t>(file.edges.size());
      if (i % 2 == 0) {
        file.edges.push_back({{a, b}});
        file.surfedges.push_back(edge);
      } else {
        file.edges.push_back({{b, a}});
        file.surfedges.push_back(-edge);
      }
    }
    file.faces.push_back(face);
    return static_cast<int>(file.faces.size() - 1);
  }

  BspFile Finish() {
    BuildTexdataStrings(file);
    return file;
  }

  BspFile file;
};

// The inside of the box (-64,-64,0)..(64,64,128): six faces facing into the room, each polygon
// clockwise seen from inside. Floor (texinfo s = (0.5,0,0,16), t = (0,-0.5,0,8) on a 64 x 32
// texture), ceiling on plane z = 128 with side 1, four walls; plus three faces that are not
// drawn (nodraw flag, sky flag, tool material) and a worldspawn entity.
inline BspFile BoxRoom() {
  BspBuilder b;
  const int floor = b.AddTexinfo("dev/floor", 64, 32, {0.5f, 0, 0, 16}, {0, -0.5f, 0, 8});
  const int wall = b.AddTexinfo("dev/wall", 128, 128, {1, 0, 0, 0}, {0, 0, -1, 0});
  const int ceiling = b.AddTexinfo("dev/ceiling", 128, 128, {1, 0, 0, 0}, {0, 1, 0, 0});
  const int nodraw = b.AddTexinfo("dev/hidden", 64, 64, {1, 0, 0, 0}, {0, 1, 0, 0}, kSurfNoDraw);
  const int sky = b.AddTexinfo("dev/sky", 64, 64, {1, 0, 0, 0}, {0, 1, 0, 0}, kSurfSky);
  const int tool = b.AddTexinfo("TOOLS\\toolsclip", 64, 64, {1, 0, 0, 0}, {0, 1, 0, 0});
  b.AddFace({{-64, 64, 0}, {64, 64, 0}, {64, -64, 0}, {-64, -64, 0}}, {0, 0, 1}, 0, 0, floor);
  b.AddFace({{-64, -64, 128}, {64, -64, 128}, {64, 64, 128}, {-64, 64, 128}}, {0, 0, 1}, 128, 1, ceiling);
  b.AddFace({{-64, -64, 0}, {-64, -64, 128}, {-64, 64, 128}, {-64, 64, 0}}, {1, 0, 0}, -64, 0, wall);   // x = -64, faces +x
  b.AddFace({{64, 64, 0}, {64, 64, 128}, {64, -64, 128}, {64, -64, 0}}, {1, 0, 0}, 64, 1, wall);        // x = +64, faces -x
  b.AddFace({{64, -64, 0}, {64, -64, 128}, {-64, -64, 128}, {-64, -64, 0}}, {0, 1, 0}, -64, 0, wall);   // y = -64, faces +y
  b.AddFace({{-64, 64, 0}, {-64, 64, 128}, {64, 64, 128}, {64, 64, 0}}, {0, -1, 0}, -64, 0, wall);      // y = +64, faces -y
  b.AddFace({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}}, {0, 0, 1}, 1, 0, nodraw);
  b.AddFace({{0, 0, 2}, {1, 0, 2}, {1, 1, 2}}, {0, 0, 1}, 2, 0, sky);
  b.AddFace({{0, 0, 3}, {1, 0, 3}, {1, 1, 3}}, {0, 0, 1}, 3, 0, tool);
  b.file.entities.push_back({{{"classname", "worldspawn"}, {"mapversion", "7"}}});
  b.file.entities.push_back({{{"classname", "info_player_start"}, {"origin", "0 0 1"}, {"angles", "0 90 0"}}});
  b.file.map_revision = 7;
  return b.Finish();
}

// A power-2 displacement on the floor square (0,0,0)..(64,64,0), polygon
// (0,0) (0,64) (64,64) (64,0) (clockwise from above), startPosition (64,64,0): corner 0 is
// (64,64). disp_vert (r, c) = vec (0,0,1) * dist (10 r + c).
inline BspFile Displacement() {
  BspBuilder b;
  const int ground = b.AddTexinfo("nature/grass", 64, 64, {1, 0, 0, 0}, {0, -1, 0, 0});
  const int face = b.AddFace({{0, 0, 0}, {0, 64, 0}, {64, 64, 0}, {64, 0, 0}}, {0, 0, 1}, 0, 0, ground);
  BspDispInfo disp;
  disp.start_position = {64, 64, 0};
  disp.power = 2;
  disp.map_face = static_cast<std::uint16_t>(face);
  b.file.dispinfo.push_back(disp);
  b.file.faces[static_cast<std::size_t>(face)].dispinfo = 0;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) b.file.disp_verts.push_back({{0, 0, 1}, static_cast<float>(10 * r + c), 0});
  b.file.disp_tris.resize(32);
  return b.Finish();
}

// Static props in the given version: two models, three leaves, two props.
inline BspStaticProps Props(int version, StaticPropV10Layout layout = StaticPropV10Layout::kSource2013) {
  BspStaticProps props;
  props.version = version;
  props.v10_layout = layout;
  props.models = {"models/props/crate.mdl", "models/props/barrel.mdl"};
  props.leaves = {0, 1, 2};
  BspStaticProp a;
  a.origin = {16, -32, 8};
  a.angles = {0, 90, 0};
  a.prop_type = 1;
  a.model = props.models[1];
  a.first_leaf = 0;
  a.leaf_count = 2;
  a.solid = 6;
  a.skin = 2;
  a.flags = 0x10;
  BspStaticProp b = a;
  b.origin = {-8, 4, 0};
  b.angles = {10, 20, 30};
  b.prop_type = 0;
  b.model = props.models[0];
  b.first_leaf = 2;
  b.leaf_count = 1;
  b.solid = 0;
  b.skin = 0;
  props.props = {a, b};
  return props;
}

inline std::span<const std::byte> Bytes(const std::vector<std::byte>& v) { return v; }

inline void PutU32(std::vector<std::byte>& bytes, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFF);
}
inline std::uint32_t GetU32(const std::vector<std::byte>& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(bytes[at + i]) << (8 * i);
  return v;
}
// Directory entry field of a standard-order file: 0 fileofs, 1 filelen, 2 version, 3 fourCC.
inline std::size_t LumpField(int lump, int field) { return 8 + static_cast<std::size_t>(lump) * 16 + static_cast<std::size_t>(field) * 4; }

}  // namespace p9::test
