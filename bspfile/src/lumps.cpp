// The fixed-size lumps, record by record (offsets from Source SDK 2013 public/bspfile.h).
#include "bytes.h"
#include "context.h"
#include "layout.h"

namespace p9::bsp {
namespace {

BspFace ReadFace(const ByteReader& in, std::size_t at) {
  BspFace f;
  f.planenum = in.U16(at);
  f.side = in.U8(at + 2);
  f.on_node = in.U8(at + 3);
  f.firstedge = in.I32(at + 4);
  f.numedges = in.I16(at + 8);
  f.texinfo = in.I16(at + 10);
  f.dispinfo = in.I16(at + 12);
  f.surface_fog_volume_id = in.I16(at + 14);
  for (std::size_t i = 0; i < 4; ++i) f.styles[i] = in.U8(at + 16 + i);
  f.lightofs = in.I32(at + 20);
  f.area = in.F32(at + 24);
  for (std::size_t i = 0; i < 2; ++i) {
    f.lightmap_texture_mins_in_luxels[i] = in.I32(at + 28 + 4 * i);
    f.lightmap_texture_size_in_luxels[i] = in.I32(at + 36 + 4 * i);
  }
  f.orig_face = in.I32(at + 44);
  f.num_prims = in.U16(at + 48);
  f.first_prim_id = in.U16(at + 50);
  f.smoothing_groups = in.U32(at + 52);
  return f;
}

BspDispInfo ReadDispInfo(const ByteReader& in, std::size_t at) {
  BspDispInfo d;
  d.start_position = in.Vec3(at);
  d.disp_vert_start = in.I32(at + 12);
  d.disp_tri_start = in.I32(at + 16);
  d.power = in.I32(at + 20);
  d.min_tess = in.I32(at + 24);
  d.smoothing_angle = in.F32(at + 28);
  d.contents = in.I32(at + 32);
  d.map_face = in.U16(at + 36);  // 2 bytes of padding follow
  d.lightmap_alpha_start = in.I32(at + 40);
  d.lightmap_sample_position_start = in.I32(at + 44);
  for (std::size_t i = 0; i < d.neighbors.size(); ++i) d.neighbors[i] = in.U8(at + kDispInfoNeighborsOffset + i);
  return d;
}

BspTexinfo ReadTexinfo(const ByteReader& in, std::size_t at) {
  BspTexinfo t;
  for (std::size_t i = 0; i < 2; ++i) {
    t.texture_vecs[i] = in.Vec4(at + 16 * i);
    t.lightmap_vecs[i] = in.Vec4(at + 32 + 16 * i);
  }
  t.flags = in.I32(at + 64);
  t.texdata = in.I32(at + 68);
  return t;
}

}  // namespace

void ReadGeometry(ParseContext& context) {
  BspFile& file = context.file;
  ForEachRecord(context, kLumpPlanes, kPlaneSize, "dplane_t", [&](const ByteReader& in, std::size_t at) {
    file.planes.push_back({in.Vec3(at), in.F32(at + 12), in.I32(at + 16)});
  });
  ForEachRecord(context, kLumpTexdata, kTexdataSize, "dtexdata_t", [&](const ByteReader& in, std::size_t at) {
    file.texdata.push_back({in.Vec3(at), in.I32(at + 12), in.I32(at + 16), in.I32(at + 20), in.I32(at + 24), in.I32(at + 28), {}});
  });
  ForEachRecord(context, kLumpVertexes, kVertexSize, "dvertex_t",
                [&](const ByteReader& in, std::size_t at) { file.vertexes.push_back(in.Vec3(at)); });
  ForEachRecord(context, kLumpTexinfo, kTexinfoSize, "texinfo_t",
                [&](const ByteReader& in, std::size_t at) { file.texinfo.push_back(ReadTexinfo(in, at)); });
  ForEachRecord(context, kLumpFaces, kFaceSize, "dface_t",
                [&](const ByteReader& in, std::size_t at) { file.faces.push_back(ReadFace(in, at)); });
  // LUMP_FACES_HDR is a second dface_t array (bsplib's dfaces_hdr) whose lightofs index LUMP_LIGHTING_HDR.
  ForEachRecord(context, kLumpFacesHdr, kFaceSize, "dface_t",
                [&](const ByteReader& in, std::size_t at) { file.hdr.faces.push_back(ReadFace(in, at)); });
  ForEachRecord(context, kLumpEdges, kEdgeSize, "dedge_t", [&](const ByteReader& in, std::size_t at) {
    file.edges.push_back({{in.U16(at), in.U16(at + 2)}});
  });
  ForEachRecord(context, kLumpSurfedges, kSurfedgeSize, "surfedge",
                [&](const ByteReader& in, std::size_t at) { file.surfedges.push_back(in.I32(at)); });
  ForEachRecord(context, kLumpDispinfo, kDispInfoSize, "ddispinfo_t",
                [&](const ByteReader& in, std::size_t at) { file.dispinfo.push_back(ReadDispInfo(in, at)); });
  ForEachRecord(context, kLumpDispVerts, kDispVertSize, "CDispVert", [&](const ByteReader& in, std::size_t at) {
    file.disp_verts.push_back({in.Vec3(at), in.F32(at + 12), in.F32(at + 16)});
  });
  ForEachRecord(context, kLumpDispTris, kDispTriSize, "CDispTri",
                [&](const ByteReader& in, std::size_t at) { file.disp_tris.push_back({in.U16(at)}); });
  // dcubemapsample_t::size is an unsigned char; the 3 bytes after it are padding.
  ForEachRecord(context, kLumpCubemaps, kCubemapSize, "dcubemapsample_t", [&](const ByteReader& in, std::size_t at) {
    file.cubemaps.push_back({{in.I32(at), in.I32(at + 4), in.I32(at + 8)}, in.U8(at + 12)});
  });
}

void ReadTexdataStrings(ParseContext& context) {
  BspFile& file = context.file;
  const std::vector<std::byte>& data = context.lumps[kLumpTexdataStringData];
  std::size_t size = data.size();
  if (const std::size_t limit = LumpLimit(kLumpTexdataStringData); size > limit) {
    context.Error(kLumpTexdataStringData, std::to_string(size) + " bytes are over Source's limit of " + std::to_string(limit) +
                                              " (MAX_MAP_TEXDATA_STRING_DATA); the rest are dropped");
    size = limit;
  }
  file.texdata_string_data.assign(reinterpret_cast<const char*>(data.data()), size);
  ForEachRecord(context, kLumpTexdataStringTable, kStringTableSize, "string table",
                [&](const ByteReader& in, std::size_t at) { file.texdata_string_table.push_back(in.I32(at)); });
}

}  // namespace p9::bsp
