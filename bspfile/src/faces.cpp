// BuildBspFaces: brush faces from surfedges, displacements from dispinfo + disp_verts.
#include "bspfile/bspfaces.h"
#include "tier1/strtools.h"
#include "tier1/toolmaterials.h"

#include <algorithm>
#include <cctype>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

constexpr std::int32_t kNotDrawn = kSurfNoDraw | kSurfSky | kSurfSky2D | kSurfHint | kSurfSkip;

template <typename T>
bool Has(const std::vector<T>& v, std::int64_t i) { return i >= 0 && i < static_cast<std::int64_t>(v.size()); }

struct FaceContext {
  const BspFile& file;
  const BspFace& face;
  const BspTexinfo& texinfo;
  const BspTexdata& texdata;
};

glm::vec2 TexCoord(const FaceContext& c, const glm::vec3& p) {
  const glm::vec4& s = c.texinfo.texture_vecs[0];
  const glm::vec4& t = c.texinfo.texture_vecs[1];
  const float width = c.texdata.width > 0 ? static_cast<float>(c.texdata.width) : 1.0f;
  const float height = c.texdata.height > 0 ? static_cast<float>(c.texdata.height) : 1.0f;
  return {(glm::dot(p, glm::vec3(s)) + s.w) / width, (glm::dot(p, glm::vec3(t)) + t.w) / height};
}

// The face's polygon: a positive surfedge walks its edge v[0] -> v[1], a negative one the
// edge -n backwards, so each surfedge contributes its first vertex. Empty when an index is bad.
std::vector<glm::vec3> Polygon(const BspFile& f, const BspFace& face) {
  std::vector<glm::vec3> points;
  for (std::int64_t k = face.firstedge; k < std::int64_t{face.firstedge} + face.numedges; ++k) {
    if (!Has(f.surfedges, k)) return {};
    const std::int32_t s = f.surfedges[static_cast<std::size_t>(k)];
    const std::int64_t edge = s < 0 ? -std::int64_t{s} : s;
    if (!Has(f.edges, edge)) return {};
    const std::uint16_t v = f.edges[static_cast<std::size_t>(edge)].v[s < 0 ? 1u : 0u];
    if (!Has(f.vertexes, v)) return {};
    points.push_back(f.vertexes[v]);
  }
  return points;
}

glm::vec2 LuxelCoord(const FaceContext& c, const glm::vec3& p) {
  const glm::vec4& s = c.texinfo.lightmap_vecs[0];
  const glm::vec4& t = c.texinfo.lightmap_vecs[1];
  const auto& mins = c.face.lightmap_texture_mins_in_luxels;
  return {glm::dot(p, glm::vec3(s)) + s.w - static_cast<float>(mins[0]), glm::dot(p, glm::vec3(t)) + t.w - static_cast<float>(mins[1])};
}

void BuildBrushFace(const FaceContext& c, const std::vector<glm::vec3>& polygon, BspDrawFace& out) {
  for (const glm::vec3& p : polygon) out.vertices.push_back({p, out.normal, TexCoord(c, p), LuxelCoord(c, p)});
  // A fan keeps the polygon's winding; Source's face windings are clockwise seen from the front.
  for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i) out.indices.insert(out.indices.end(), {0u, i, i + 1});
}

// CDispInfo's triangles: cells alternate their diagonal (BuildTriTLtoBR on odd vertex indices,
// BuildTriBLtoTR on even ones), clockwise seen from the front like the base face.
void DispIndices(std::uint32_t s, std::vector<std::uint32_t>& indices) {
  for (std::uint32_t r = 0; r + 1 < s; ++r)
    for (std::uint32_t col = 0; col + 1 < s; ++col) {
      const std::uint32_t k = r * s + col;
      if (k % 2 == 1)
        indices.insert(indices.end(), {k, k + s, k + 1, k + 1, k + s, k + s + 1});
      else
        indices.insert(indices.end(), {k, k + s, k + s + 1, k, k + s + 1, k + 1});
    }
}

// Per-vertex normals: the sum of the adjacent triangles' normals (area-weighted), the face
// normal where that is zero.
void DispNormals(BspDrawFace& out) {
  std::vector<glm::vec3> sums(out.vertices.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < out.indices.size(); i += 3) {
    const glm::vec3& a = out.vertices[out.indices[i]].position;
    const glm::vec3& b = out.vertices[out.indices[i + 1]].position;
    const glm::vec3& c = out.vertices[out.indices[i + 2]].position;
    const glm::vec3 n = glm::cross(c - a, b - a);  // towards the viewer of a clockwise triangle
    for (std::size_t k = 0; k < 3; ++k) sums[out.indices[i + k]] += n;
  }
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const float length = glm::length(sums[i]);
    out.vertices[i].normal = length > 0.0f ? sums[i] / length : out.normal;
  }
}

// CDispInfo / CCoreDispInfo: corner 0 is the base corner nearest startPosition (the first of
// equals), row r runs from corner 0 to corner 1, column c from corner 0 to corner 3, and each
// vertex is its bilinear base position plus m_vVector * m_flDist. Texture coordinates come from
// the base position (vbsp interpolates the base face's, which is the same for an affine map).
bool BuildDisplacement(const FaceContext& c, const std::vector<glm::vec3>& polygon, BspDrawFace& out) {
  if (!Has(c.file.dispinfo, c.face.dispinfo) || polygon.size() != 4) return false;
  const BspDispInfo& d = c.file.dispinfo[static_cast<std::size_t>(c.face.dispinfo)];
  if (d.power < 2 || d.power > 4 || d.disp_vert_start < 0 ||
      std::int64_t{d.disp_vert_start} + d.VertCount() > static_cast<std::int64_t>(c.file.disp_verts.size()))
    return false;
  std::size_t start = 0;
  for (std::size_t i = 1; i < 4; ++i)
    if (glm::dot(polygon[i] - d.start_position, polygon[i] - d.start_position) <
        glm::dot(polygon[start] - d.start_position, polygon[start] - d.start_position))
      start = i;
  glm::vec3 p[4];
  for (std::size_t i = 0; i < 4; ++i) p[i] = polygon[(i + start) % 4];
  const int s = d.VertsPerSide();
  const float n = static_cast<float>(s - 1);
  const auto& size = c.face.lightmap_texture_size_in_luxels;
  for (int r = 0; r < s; ++r) {
    const glm::vec3 a = p[0] + (p[1] - p[0]) * (static_cast<float>(r) / n);
    const glm::vec3 b = p[3] + (p[2] - p[3]) * (static_cast<float>(r) / n);
    for (int col = 0; col < s; ++col) {
      const glm::vec3 flat = a + (b - a) * (static_cast<float>(col) / n);
      const BspDispVert& v = c.file.disp_verts[static_cast<std::size_t>(d.disp_vert_start + r * s + col)];
      const glm::vec2 luxel(static_cast<float>(col) / n * static_cast<float>(size[0]), static_cast<float>(r) / n * static_cast<float>(size[1]));
      out.vertices.push_back({flat + v.vec * v.dist, out.normal, TexCoord(c, flat), luxel, DisplacementBlend(v.alpha)});
    }
  }
  DispIndices(static_cast<std::uint32_t>(s), out.indices);
  DispNormals(out);
  out.displacement = true;
  return true;
}

}  // namespace

std::vector<BspDrawFace> BuildBspFaces(const BspFile& file) {
  std::vector<BspDrawFace> faces;
  for (std::size_t i = 0; i < file.faces.size(); ++i) {
    const BspFace& face = file.faces[i];
    if (face.numedges < 3 || !Has(file.texinfo, face.texinfo) || !Has(file.planes, face.planenum)) continue;
    const BspTexinfo& texinfo = file.texinfo[static_cast<std::size_t>(face.texinfo)];
    if ((texinfo.flags & kNotDrawn) != 0 || !Has(file.texdata, texinfo.texdata)) continue;
    const BspTexdata& texdata = file.texdata[static_cast<std::size_t>(texinfo.texdata)];
    if (IsNeverDrawnToolMaterial(texdata.material)) continue;
    const std::vector<glm::vec3> polygon = Polygon(file, face);
    if (polygon.size() < 3) continue;
    BspDrawFace out;
    out.face = static_cast<int>(i);
    out.material = texdata.material;
    const glm::vec3 normal = file.planes[face.planenum].normal;
    out.normal = face.side != 0 ? -normal : normal;
    const FaceContext context{file, face, texinfo, texdata};
    if (face.dispinfo != -1) {
      if (!BuildDisplacement(context, polygon, out)) continue;
    } else {
      BuildBrushFace(context, polygon, out);
    }
    faces.push_back(std::move(out));
  }
  return faces;
}

}  // namespace p9
