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

// BoxRoom with a tree, a model, lightmaps, world lights and leaf ambient samples, every value
// chosen here (docs/bspfile.md's layouts):
// * planes 9 (x = 0) and 10 (y = 0); node 0 splits on plane 9: front (x >= 0) leaf 1, back node 1;
//   node 1 splits on plane 10: front (y >= 0) leaf 2, back leaf 3. Leaf 0 is the solid outside.
// * leaf 1 = x 0..64, leaf 2 = x -64..0 y 0..64, leaf 3 = x -64..0 y -64..0 (z 0..128); leaf 1 has
//   area 5, flags 3; leaf faces: leaf 1 {0, 3}, leaf 2 {2, 5}, leaf 3 {1, 4}; model 0: all 9 faces.
// * lightmaps: the floor 2 x 2 luxels 1 style at lightofs 0; the ceiling 3 x 1 luxels 2 styles at
//   16; the walls (their texinfo SURF_BUMPLIGHT) 1 luxel x 4 at 40, 56, 72, 88: 26 samples, sample
//   k = (k, 2k, 255 - k, exponent k % 3 - 1); HDR: the same faces, exponent + 1.
// * LDR world lights: a point light and a spot; HDR: the point light.
// * leaf ambient: leaf 0 borrows leaf 1 (count 0, first 1); leaf 1 samples 0, 1 at fractions
//   (0,0,0) and (255,255,255); leaf 2 sample 2 at (128,128,128); leaf 3 sample 3 at (0,255,0);
//   sample k's cube side j = (10k + j, 0, 0, exponent 0). HDR the same.
inline BspFile LitBoxRoom() {
  BspFile f = BoxRoom();
  f.planes.push_back({{1, 0, 0}, 0, 0});
  f.planes.push_back({{0, 1, 0}, 0, 1});
  f.nodes.push_back({9, {-2, 1}, {-64, -64, 0}, {64, 64, 128}, 0, 9, 0});
  f.nodes.push_back({10, {-3, -4}, {-64, -64, 0}, {0, 64, 128}, 0, 0, 0});
  BspLeaf solid;
  solid.contents = 1;
  f.leafs.push_back(solid);
  const auto leaf = [&](std::int16_t x0, std::int16_t y0, std::int16_t x1, std::int16_t y1, std::uint16_t first) {
    BspLeaf l;
    l.cluster = static_cast<std::int16_t>(f.leafs.size() - 1);
    l.mins = {x0, y0, 0};
    l.maxs = {x1, y1, 128};
    l.firstleafface = first;
    l.numleaffaces = 2;
    f.leafs.push_back(l);
  };
  leaf(0, -64, 64, 64, 0);
  leaf(-64, 0, 0, 64, 2);
  leaf(-64, -64, 0, 0, 4);
  f.leafs[1].area = 5;
  f.leafs[1].flags = 3;
  f.leaf_faces = {0, 3, 2, 5, 1, 4};
  f.models.push_back({{-64, -64, 0}, {64, 64, 128}, {0, 0, 0}, 0, 0, 9});

  f.texinfo[1].flags |= kSurfBumpLight;  // the walls
  f.faces[0].lightofs = 0, f.faces[0].styles = {0, 255, 255, 255}, f.faces[0].lightmap_texture_size_in_luxels = {1, 1};
  f.faces[1].lightofs = 16, f.faces[1].styles = {0, 1, 255, 255}, f.faces[1].lightmap_texture_size_in_luxels = {2, 0};
  for (std::size_t i = 2; i < 6; ++i)
    f.faces[i].lightofs = static_cast<std::int32_t>(40 + 16 * (i - 2)), f.faces[i].styles = {0, 255, 255, 255};
  for (int k = 0; k < 26; ++k)
    f.ldr.samples.push_back({static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(2 * k), static_cast<std::uint8_t>(255 - k),
                             static_cast<std::int8_t>(k % 3 - 1)});
  f.hdr.samples = f.ldr.samples;
  for (BspColorRGBExp32& c : f.hdr.samples) c.exponent = static_cast<std::int8_t>(c.exponent + 1);
  f.hdr.faces = f.faces;

  BspWorldLight point;
  point.origin = {0, 0, 100};
  point.intensity = {50, 40, 30};
  point.type = BspEmitType::kPoint;
  point.quadratic_attn = 1;
  point.cluster = 1;
  BspWorldLight spot = point;
  spot.type = BspEmitType::kSpotlight;
  spot.normal = {0, 0, -1};
  spot.stopdot = 0.9f, spot.stopdot2 = 0.8f, spot.exponent = 1;
  spot.style = 32, spot.flags = 1, spot.texinfo = -1, spot.owner = 3;
  f.ldr.worldlights = {point, spot};
  f.hdr.worldlights = {point};

  f.ldr.leaf_ambient_index = {{0, 1}, {2, 0}, {1, 2}, {1, 3}};
  const std::uint8_t positions[4][3] = {{0, 0, 0}, {255, 255, 255}, {128, 128, 128}, {0, 255, 0}};
  for (int k = 0; k < 4; ++k) {
    BspLeafAmbientLighting s;
    for (int j = 0; j < 6; ++j) s.cube.color[static_cast<std::size_t>(j)] = {static_cast<std::uint8_t>(10 * k + j), 0, 0, 0};
    s.x = positions[k][0], s.y = positions[k][1], s.z = positions[k][2];
    f.ldr.leaf_ambient_lighting.push_back(s);
  }
  f.hdr.leaf_ambient_index = f.ldr.leaf_ambient_index;
  f.hdr.leaf_ambient_lighting = f.ldr.leaf_ambient_lighting;
  f.lumps[kLumpLighting].version = 1;  // LUMP_LIGHTING_VERSION
  f.lumps[kLumpLeafAmbientLighting].version = 1;  // LUMP_LEAF_AMBIENT_LIGHTING_VERSION
  return f;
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

// The bytes of `lump` in a standard-order file, as its directory entry gives them.
inline std::vector<std::byte> LumpBytes(const std::vector<std::byte>& file, int lump) {
  const std::size_t offset = GetU32(file, LumpField(lump, 0)), length = GetU32(file, LumpField(lump, 1));
  return {file.begin() + static_cast<std::ptrdiff_t>(offset), file.begin() + static_cast<std::ptrdiff_t>(offset + length)};
}

}  // namespace p9::test
