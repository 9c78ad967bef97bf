// Every index between the decoded lumps, checked once so that later code (BuildBspFaces) can
// index without checks. A bad index is an error naming the lump, the element and the value;
// the element is neutralised rather than removed, so the indices of the others stay valid:
// a face that cannot be built gets numedges 0 (not drawn), a bad texinfo/texdata/string
// reference becomes -1, a bad dispinfo takes its face out of the world. The tree and lighting
// lumps follow in validate_tree.cpp.
#include <climits>

#include "context.h"

namespace p9::bsp {
namespace {

void CheckStrings(const ParseContext& c, BspFile& f) {
  for (std::size_t i = 0; i < f.texdata_string_table.size(); ++i) {
    std::int32_t& offset = f.texdata_string_table[i];
    if (!InRange(offset, f.texdata_string_data.size())) {
      c.Error(kLumpTexdataStringTable, "entry " + std::to_string(i) + ": " +
                                           OutOfRange("offset", offset, f.texdata_string_data.size(), "bytes of string data"));
      offset = -1;
    } else if (f.texdata_string_data.find('\0', static_cast<std::size_t>(offset)) == std::string::npos) {
      c.Warning(kLumpTexdataStringTable, "entry " + std::to_string(i) + ": the string at offset " + std::to_string(offset) +
                                             " has no terminating NUL; it runs to the end of the string data");
    }
  }
  for (std::size_t i = 0; i < f.texdata.size(); ++i) {
    BspTexdata& t = f.texdata[i];
    if (!InRange(t.name_string_table_id, f.texdata_string_table.size())) {
      c.Error(kLumpTexdata, "texdata " + std::to_string(i) + ": " +
                                OutOfRange("nameStringTableID", t.name_string_table_id, f.texdata_string_table.size(), "string table entries"));
      t.name_string_table_id = -1;
      continue;
    }
    const std::int32_t offset = f.texdata_string_table[static_cast<std::size_t>(t.name_string_table_id)];
    if (offset < 0) continue;  // reported with the table
    const std::string_view rest = std::string_view(f.texdata_string_data).substr(static_cast<std::size_t>(offset));
    t.material = std::string(rest.substr(0, rest.find('\0')));
  }
}

void CheckTexinfo(const ParseContext& c, BspFile& f) {
  for (std::size_t i = 0; i < f.texinfo.size(); ++i) {
    BspTexinfo& t = f.texinfo[i];
    if (!InRange(t.texdata, f.texdata.size())) {
      c.Error(kLumpTexinfo, "texinfo " + std::to_string(i) + ": " + OutOfRange("texdata", t.texdata, f.texdata.size(), "texdata"));
      t.texdata = -1;
    }
  }
}

// Which surfedges resolve to an edge whose vertices exist.
std::vector<bool> CheckEdges(const ParseContext& c, const BspFile& f) {
  std::vector<bool> edge_ok(f.edges.size(), true);
  for (std::size_t i = 0; i < f.edges.size(); ++i)
    for (std::size_t k = 0; k < 2; ++k)
      if (!InRange(f.edges[i].v[k], f.vertexes.size())) {
        c.Error(kLumpEdges, "edge " + std::to_string(i) + ": " + OutOfRange(k == 0 ? "v[0]" : "v[1]", f.edges[i].v[k], f.vertexes.size(), "vertexes"));
        edge_ok[i] = false;
      }
  std::vector<bool> surfedge_ok(f.surfedges.size(), true);
  for (std::size_t i = 0; i < f.surfedges.size(); ++i) {
    const std::int32_t s = f.surfedges[i];
    const std::int64_t edge = s < 0 ? -std::int64_t{s} : s;
    if (!InRange(edge, f.edges.size())) {
      c.Error(kLumpSurfedges, "surfedge " + std::to_string(i) + ": " + OutOfRange("edge", s, f.edges.size(), "edges"));
      surfedge_ok[i] = false;
    } else if (!edge_ok[static_cast<std::size_t>(edge)]) {
      surfedge_ok[i] = false;  // the edge's own error says why
    }
  }
  return surfedge_ok;
}

// One face of LUMP_FACES or LUMP_FACES_HDR (`lump`).
void CheckFace(const ParseContext& c, const BspFile& f, BspFace& face, int lump, std::size_t i, const std::vector<bool>& surfedge_ok) {
  const std::string at = "face " + std::to_string(i) + ": ";
  if (!InRange(face.texinfo, f.texinfo.size()) && face.texinfo != -1) {
    c.Error(lump, at + OutOfRange("texinfo", face.texinfo, f.texinfo.size(), "texinfo") + "; the face is not drawn");
    face.texinfo = -1;
  }
  if (!InRange(face.dispinfo, f.dispinfo.size()) && face.dispinfo != -1) {
    c.Error(lump, at + OutOfRange("dispinfo", face.dispinfo, f.dispinfo.size(), "dispinfo") + "; the face is not drawn");
    face.dispinfo = -1;
    face.numedges = 0;
  }
  if (!InRange(face.planenum, f.planes.size())) {
    c.Error(lump, at + OutOfRange("planenum", face.planenum, f.planes.size(), "planes") + "; the face is not drawn");
    face.numedges = 0;
  }
  const std::int64_t end = std::int64_t{face.firstedge} + face.numedges;
  if (face.firstedge < 0 || face.numedges < 0 || end > static_cast<std::int64_t>(f.surfedges.size())) {
    c.Error(lump, at + "surfedges " + std::to_string(face.firstedge) + "+" + std::to_string(face.numedges) +
                            " are out of range (" + std::to_string(f.surfedges.size()) + " surfedges); the face is not drawn");
    face.firstedge = 0;
    face.numedges = 0;
    return;
  }
  for (std::int64_t k = face.firstedge; k < end; ++k)
    if (!surfedge_ok[static_cast<std::size_t>(k)]) {
      c.Error(lump, at + "surfedge " + std::to_string(k) + " is invalid; the face is not drawn");
      face.numedges = 0;
      return;
    }
}

// Empty when dispinfo `i` is usable, else why not.
std::string DispProblem(const BspFile& f, std::size_t i) {
  const BspDispInfo& d = f.dispinfo[i];
  if (d.power < 2 || d.power > 4) return "power " + std::to_string(d.power) + " is not 2..4 (MIN/MAX_MAP_DISP_POWER)";
  if (d.disp_vert_start < 0 || std::int64_t{d.disp_vert_start} + d.VertCount() > static_cast<std::int64_t>(f.disp_verts.size()))
    return "disp_verts " + std::to_string(d.disp_vert_start) + "+" + std::to_string(d.VertCount()) + " are out of range (" +
           std::to_string(f.disp_verts.size()) + " disp_verts)";
  if (d.disp_tri_start < 0 || std::int64_t{d.disp_tri_start} + d.TriCount() > static_cast<std::int64_t>(f.disp_tris.size()))
    return "disp_tris " + std::to_string(d.disp_tri_start) + "+" + std::to_string(d.TriCount()) + " are out of range (" +
           std::to_string(f.disp_tris.size()) + " disp_tris)";
  if (!InRange(d.map_face, f.faces.size())) return OutOfRange("m_iMapFace", d.map_face, f.faces.size(), "faces");
  const BspFace& face = f.faces[d.map_face];
  if (face.dispinfo != static_cast<std::int64_t>(i))
    return "m_iMapFace " + std::to_string(d.map_face) + " names a face whose dispinfo is " + std::to_string(face.dispinfo);
  if (face.numedges != 4) return "its face " + std::to_string(d.map_face) + " has " + std::to_string(face.numedges) + " edges, not 4";
  return {};
}

void CheckDispinfo(const ParseContext& c, BspFile& f) {
  std::vector<bool> bad(f.dispinfo.size(), false);
  for (std::size_t i = 0; i < f.dispinfo.size(); ++i) {
    const std::string problem = DispProblem(f, i);
    if (problem.empty()) continue;
    c.Error(kLumpDispinfo, "dispinfo " + std::to_string(i) + ": " + problem + "; its face is not drawn");
    bad[i] = true;
  }
  for (BspFace& face : f.faces)
    if (face.dispinfo >= 0 && bad[static_cast<std::size_t>(face.dispinfo)]) face.dispinfo = -1, face.numedges = 0;
}

void CheckCubemaps(const ParseContext& c, BspFile& f) {
  for (std::size_t i = 0; i < f.cubemaps.size(); ++i)
    if (f.cubemaps[i].size > 15) {  // 1 << 14 = 16384 px, the largest VTF (kVtfMaxDimension)
      c.Error(kLumpCubemaps, "cubemap " + std::to_string(i) + ": size " + std::to_string(f.cubemaps[i].size) +
                                 " is over 15 (16384 px); the default size is used");
      f.cubemaps[i].size = 0;
    }
}

}  // namespace

void ValidateIndices(ParseContext& context) {
  BspFile& f = context.file;
  CheckStrings(context, f);
  CheckTexinfo(context, f);
  const std::vector<bool> surfedge_ok = CheckEdges(context, f);
  for (std::size_t i = 0; i < f.faces.size(); ++i) CheckFace(context, f, f.faces[i], kLumpFaces, i, surfedge_ok);
  for (std::size_t i = 0; i < f.hdr.faces.size(); ++i) CheckFace(context, f, f.hdr.faces[i], kLumpFacesHdr, i, surfedge_ok);
  CheckDispinfo(context, f);
  CheckCubemaps(context, f);
  ValidateTree(context, f);
  ValidateLighting(context, f);
}

}  // namespace p9::bsp
