// The drawable world of a compiled map: each drawn face as a polygon (or a displacement grid)
// with Source's texture coordinates, triangulated clockwise seen from the front (D3D9's front
// face, as vbsp/worldmesh.h builds a VMF's world). The counterpart of the engine's world-surface build
// (Source: engine/gl_model.cpp's surface setup, CDispInfo for displacements).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bspfile/bspfile.h"
#include "tier1/dispblend.h"  // DisplacementBlend, shared with vbsp

namespace p9 {

struct BspFaceVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec2 uv{0.0f};  // u = (dot(p, s.xyz) + s.w) / texdata width, v likewise with t and height
  // Where the vertex falls in the face's lightmap, in luxels from its first one: luxel (i, j) is
  // at (i, j), so the face's (w + 1) x (h + 1) luxels cover 0..w, 0..h. A brush face: the
  // texinfo's lightmapVecsLuxelsPerWorldUnits minus m_LightmapTextureMinsInLuxels (Source:
  // SurfComputeLightmapCoordinate). A displacement: its corners at (0, 0), (0, h), (w, h), (w, 0)
  // from corner 0, interpolated over the grid (Source: BuildDispSurfInit, CalcDispSurfCoords).
  glm::vec2 luxel{0.0f};
  // A displacement vertex's CDispVert::m_flAlpha as DisplacementBlend makes it (0..1); 0 on a
  // brush face. WorldVertexTransition blends its two textures by it (docs/stdshaders.md).
  float alpha = 0.0f;
};


struct BspDrawFace {
  int face = -1;         // index into BspFile::faces
  std::string material;  // the texdata's material name
  glm::vec3 normal{0.0f};  // the plane normal, negated when dface_t::side is 1
  bool displacement = false;
  // A brush face: the polygon in surfedge order. A displacement: the (2^power + 1)^2 grid, row r
  // from corner 0 towards corner 1, column c from corner 0 towards corner 3, index r * n + c.
  std::vector<BspFaceVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, clockwise seen from the front
};

// Every face Source draws: not SURF_NODRAW, SURF_SKY, SURF_SKY2D, SURF_HINT or SURF_SKIP, a
// texinfo and texdata, at least 3 edges, not a tool material. Expects a BspFile from ParseBsp
// (whose indices are checked); faces a hand-made BspFile gets wrong are skipped, never read past.
std::vector<BspDrawFace> BuildBspFaces(const BspFile& file);

}  // namespace p9
