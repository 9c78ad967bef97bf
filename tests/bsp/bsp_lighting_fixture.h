// What VRAD adds to the fixture's box room (bsp_fixture.h), written the way VRAD writes it: each
// face's style-0 lightmap of (w + 1) x (h + 1) ColorRGBExp32 luxels from the texinfo's 1/16
// luxels per unit (mins and size from the floor and ceiling of the vertices' luxel coordinates,
// as CalcFaceExtents), the -X wall bumped (SURF_BUMPLIGHT: the flat lightmap, then three bump
// ones), the +Y wall unlit (lightofs -1: fullbright), the -Y wall with a second style; LDR and HDR
// lumps with different luxels; a one-plane tree (x = 0) with two leaves and their ambient samples;
// and a brush entity (model 1) with an origin and angles. Every value is a literal or a closed
// formula here, so the tests know each byte.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "bspfile/bspfile.h"

namespace p9::test {

enum class FixtureLighting { kNone, kLdr, kHdr, kBoth };

inline constexpr int kFixtureBumpedFace = 2;  // the -X wall (x = -256)
inline constexpr int kFixtureUnlitFace = 5;   // the +Y wall (y = 256): lightofs -1
inline constexpr int kFixtureTwoStyleFace = 4;  // the -Y wall: styles {0, 5}

// Face f's luxel (i, j) of lightmap `block` (0: style 0 flat; 1..3 the bump ones; 4..: style 5's),
// HDR or LDR. The bytes vary along both axes so a lightmap read half a luxel off shows.
inline BspColorRGBExp32 FixtureLuxel(int face, int block, int i, int j, bool hdr) {
  if (block > 0) return {255, 255, 255, 4};  // nothing drawn may read these: 16 x brighter than any flat luxel
  BspColorRGBExp32 c;
  c.r = static_cast<std::uint8_t>(40 + (i * 37 + face * 11) % 200);
  c.g = static_cast<std::uint8_t>(40 + (j * 53 + face * 7) % 200);
  c.b = static_cast<std::uint8_t>(60 + ((i + j) * 13) % 150);
  c.exponent = hdr ? 1 : 0;  // HDR luxels read twice as bright as the LDR ones
  return c;
}

// TexLightToLinear, as the test's own arithmetic: byte * 2^exponent / 255.
inline double FixtureLuxelLinear(std::uint8_t byte, std::int8_t exponent) { return byte * std::ldexp(1.0, exponent) / 255.0; }

// The luxel coordinate of a point on face f as VRAD's lightmapVecs give it (before the mins).
inline glm::dvec2 FixtureLuxelCoord(const BspTexinfo& t, const glm::dvec3& p) {
  return {glm::dot(p, glm::dvec3(t.lightmap_vecs[0])) + t.lightmap_vecs[0].w, glm::dot(p, glm::dvec3(t.lightmap_vecs[1])) + t.lightmap_vecs[1].w};
}

// Face extents and luxels for the six room faces; `f.faces`, `texinfo`, `edges` from AddRoom.
inline void AddFixtureLightmaps(BspFile& f, FixtureLighting lighting) {
  f.texinfo[static_cast<std::size_t>(f.faces[kFixtureBumpedFace].texinfo)].flags |= kSurfBumpLight;
  for (const bool hdr : {false, true}) {
    if (lighting == FixtureLighting::kNone || (hdr && lighting == FixtureLighting::kLdr) || (!hdr && lighting == FixtureLighting::kHdr)) continue;
    std::vector<BspColorRGBExp32>& samples = hdr ? f.hdr.samples : f.ldr.samples;
    std::vector<BspFace> faces = f.faces;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      BspFace& face = faces[i];
      const BspTexinfo& t = f.texinfo[static_cast<std::size_t>(face.texinfo)];
      glm::dvec2 lo(1e30), hi(-1e30);
      for (int k = 0; k < face.numedges; ++k) {
        const std::int32_t s = f.surfedges[static_cast<std::size_t>(face.firstedge + k)];
        const glm::dvec2 q = FixtureLuxelCoord(t, glm::dvec3(f.vertexes[f.edges[static_cast<std::size_t>(std::abs(s))].v[s < 0 ? 1u : 0u]]));
        lo = glm::min(lo, q), hi = glm::max(hi, q);
      }
      face.lightmap_texture_mins_in_luxels = {static_cast<int>(std::floor(lo.x)), static_cast<int>(std::floor(lo.y))};
      face.lightmap_texture_size_in_luxels = {static_cast<int>(std::ceil(hi.x)) - face.lightmap_texture_mins_in_luxels[0],
                                              static_cast<int>(std::ceil(hi.y)) - face.lightmap_texture_mins_in_luxels[1]};
      if (static_cast<int>(i) == kFixtureUnlitFace) {
        face.lightofs = -1;
        face.styles = {255, 255, 255, 255};
        continue;
      }
      const bool two_styles = static_cast<int>(i) == kFixtureTwoStyleFace;
      face.styles = {0, static_cast<std::uint8_t>(two_styles ? 5 : 255), 255, 255};
      face.lightofs = static_cast<std::int32_t>(samples.size() * 4);
      const int per_style = static_cast<int>(i) == kFixtureBumpedFace ? 4 : 1;
      const int blocks = per_style * (two_styles ? 2 : 1);
      const int w = face.lightmap_texture_size_in_luxels[0] + 1, h = face.lightmap_texture_size_in_luxels[1] + 1;
      for (int b = 0; b < blocks; ++b)
        for (int j = 0; j < h; ++j)
          for (int k = 0; k < w; ++k) samples.push_back(FixtureLuxel(static_cast<int>(i), b, k, j, hdr));
    }
    if (hdr)
      f.hdr.faces = faces;
    else
      f.faces = faces;
  }
  if (lighting == FixtureLighting::kHdr) {  // the LDR faces keep no lightmap of their own
    for (std::size_t i = 0; i < f.faces.size(); ++i) {
      f.faces[i].lightmap_texture_mins_in_luxels = f.hdr.faces[i].lightmap_texture_mins_in_luxels;
      f.faces[i].lightmap_texture_size_in_luxels = f.hdr.faces[i].lightmap_texture_size_in_luxels;
      f.faces[i].styles = {255, 255, 255, 255};
      f.faces[i].lightofs = -1;
    }
  }
}

// The leaf ambient samples: leaf 1 (x >= 0) has two, leaf 2 (x < 0) one. Cube face k of sample s
// of leaf l has the bytes below, exponent 0 (LDR) or 1 (HDR).
inline BspCompressedLightCube FixtureCube(int leaf, int sample, bool hdr) {
  BspCompressedLightCube cube;
  for (int k = 0; k < 6; ++k)
    cube.color[static_cast<std::size_t>(k)] = {static_cast<std::uint8_t>(20 * k + 10), static_cast<std::uint8_t>(100 + 40 * leaf + sample * 30),
                                               static_cast<std::uint8_t>(200 - 20 * k), static_cast<std::int8_t>(hdr ? 1 : 0)};
  return cube;
}

// A one-node tree splitting the room at x = 0 (leaf 0 is the solid leaf, as VBSP numbers them).
// Sample positions in the leaf's bounds, as bytes of (mins..maxs): leaf 1's first sample sits at
// about (100, 100, 32) and its second at the far corner; leaf 2's in its middle.
inline void AddFixtureTree(BspFile& f, FixtureLighting lighting) {
  f.planes.push_back({{1, 0, 0}, 0.0f, 0});
  BspNode node;
  node.planenum = static_cast<std::int32_t>(f.planes.size() - 1);
  node.children = {-2, -3};  // front (x >= 0): leaf 1; back: leaf 2
  node.mins = {-256, -256, 0}, node.maxs = {256, 256, 256};
  f.nodes = {node};
  BspLeaf solid;
  solid.contents = 1;  // CONTENTS_SOLID
  BspLeaf front, back;
  front.mins = {0, -256, 0}, front.maxs = {256, 256, 256};
  back.mins = {-256, -256, 0}, back.maxs = {0, 256, 256};
  front.cluster = 0, back.cluster = 1;
  f.leafs = {solid, front, back};
  f.leaf_version = 1;
  for (const bool hdr : {false, true}) {
    if (lighting == FixtureLighting::kNone || (hdr && lighting == FixtureLighting::kLdr) || (!hdr && lighting == FixtureLighting::kHdr)) continue;
    BspLighting& l = hdr ? f.hdr : f.ldr;
    l.leaf_ambient_index = {{0, 0}, {2, 0}, {1, 2}};
    l.leaf_ambient_lighting = {{FixtureCube(1, 0, hdr), 100, 128, 32, 0}, {FixtureCube(1, 1, hdr), 255, 0, 255, 0}, {FixtureCube(2, 0, hdr), 128, 128, 128, 0}};
  }
}

// A func_brush drawing model 1: a 32 x 16 rectangle facing +Z in model space, x 4..36 and
// y -8..8 (off its origin, so a turn shows), placed at "origin" "0 0 100" turned by "angles"
// "0 90 0" (yaw 90: model +X is world +Y, so the world rectangle is x -8..8, y 4..36, z 100).
inline constexpr const char* kFixtureBrushOrigin = "0 0 100";
inline constexpr const char* kFixtureBrushAngles = "0 90 0";

inline void AddFixtureBrushEntity(BspFile& f) {
  BspModel world;
  world.mins = {-256, -256, 0}, world.maxs = {256, 256, 256};
  world.firstface = 0, world.numfaces = static_cast<std::int32_t>(f.faces.size());
  BspFace face = f.faces[3];  // a wall's texinfo (p9_wall), the floor's plane (+Z), edges of its own
  face.planenum = f.faces[0].planenum;
  face.side = 0;
  face.firstedge = static_cast<std::int32_t>(f.surfedges.size());
  face.numedges = 4;
  face.lightofs = -1;
  face.styles = {255, 255, 255, 255};
  face.dispinfo = -1;
  const auto base = static_cast<std::uint16_t>(f.vertexes.size());
  for (const glm::vec3 p : {glm::vec3(4, 8, 0), glm::vec3(36, 8, 0), glm::vec3(36, -8, 0), glm::vec3(4, -8, 0)}) f.vertexes.push_back(p);
  for (int i = 0; i < 4; ++i) {
    f.edges.push_back({{static_cast<std::uint16_t>(base + i), static_cast<std::uint16_t>(base + (i + 1) % 4)}});
    f.surfedges.push_back(static_cast<std::int32_t>(f.edges.size() - 1));
  }
  f.faces.push_back(face);
  if (!f.hdr.faces.empty()) f.hdr.faces.push_back(face);
  BspModel brush;
  brush.mins = {4, -8, 0}, brush.maxs = {36, 8, 0};
  brush.firstface = world.numfaces, brush.numfaces = 1;
  f.models = {world, brush};
  f.entities.push_back({{{"classname", "func_brush"}, {"model", "*1"}, {"targetname", "p9_panel"}, {"origin", kFixtureBrushOrigin},
                         {"angles", kFixtureBrushAngles}, {"hammerid", "40"}}});
}

}  // namespace p9::test
