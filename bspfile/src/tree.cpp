// The BSP tree lumps (public/bspfile.h dmodel_t, dnode_t, dleaf_t / dleaf_version_0_t,
// LUMP_LEAFFACES) and FindLeaf, the engine's CM_PointLeafnum on them.
#include <glm/geometric.hpp>

#include "context.h"
#include "layout.h"
#include "records.h"

namespace p9 {
namespace bsp {
namespace {

BspNode ReadNode(const ByteReader& in, std::size_t at) {
  BspNode n;
  n.planenum = in.I32(at);
  n.children = {in.I32(at + 4), in.I32(at + 8)};
  for (std::size_t k = 0; k < 3; ++k) {
    n.mins[k] = in.I16(at + 12 + 2 * k);
    n.maxs[k] = in.I16(at + 18 + 2 * k);
  }
  n.firstface = in.U16(at + 24);
  n.numfaces = in.U16(at + 26);
  n.area = in.I16(at + 28);
  return n;
}

BspLeaf ReadLeaf(const ByteReader& in, std::size_t at, bool inline_cube) {
  BspLeaf l;
  l.contents = in.I32(at);
  l.cluster = in.I16(at + 4);
  // short area:9, flags:7 in one short: MSVC and GCC allocate bit-fields from the least
  // significant bit on little-endian targets (bspfile.h forces lsb_to_msb on the X360 to match).
  const std::uint16_t area_flags = in.U16(at + 6);
  l.area = static_cast<std::int16_t>(area_flags & 0x1FF);
  l.flags = static_cast<std::int16_t>(area_flags >> 9);
  for (std::size_t k = 0; k < 3; ++k) {
    l.mins[k] = in.I16(at + 8 + 2 * k);
    l.maxs[k] = in.I16(at + 14 + 2 * k);
  }
  l.firstleafface = in.U16(at + 20);
  l.numleaffaces = in.U16(at + 22);
  l.firstleafbrush = in.U16(at + 24);
  l.numleafbrushes = in.U16(at + 26);
  l.leaf_water_data_id = in.I16(at + 28);
  if (inline_cube) l.ambient = ReadLightCube(in, at + kLeafAmbientOffset);
  return l;
}

void ReadLeafs(ParseContext& context) {
  BspFile& file = context.file;
  const int version = file.lumps[kLumpLeafs].version;
  if (context.lumps[kLumpLeafs].empty()) return;
  // bsplib's LoadLeafs (and the engine) choose the record by the lump version alone; bspsrc also
  // asks for BSP 19 and srctools looks only at the BSP version (docs/bspfile.md).
  if (version != 0 && version != 1) {
    context.Warning(kLumpLeafs, "version " + std::to_string(version) +
                                    " is not a layout this reader knows (0: 56-byte dleaf_version_0_t, 1: 32-byte dleaf_t); the lump is kept undecoded");
    context.keep_raw[kLumpLeafs] = true;
    return;
  }
  file.leaf_version = version;
  const bool v0 = version == 0;
  ForEachRecord(context, kLumpLeafs, v0 ? kLeafV0Size : kLeafSize, v0 ? "dleaf_version_0_t" : "dleaf_t",
                [&](const ByteReader& in, std::size_t at) { file.leafs.push_back(ReadLeaf(in, at, v0)); });
}

}  // namespace

void ReadTree(ParseContext& context) {
  BspFile& file = context.file;
  ForEachRecord(context, kLumpModels, kModelSize, "dmodel_t", [&](const ByteReader& in, std::size_t at) {
    file.models.push_back({in.Vec3(at), in.Vec3(at + 12), in.Vec3(at + 24), in.I32(at + 36), in.I32(at + 40), in.I32(at + 44)});
  });
  ForEachRecord(context, kLumpNodes, kNodeSize, "dnode_t",
                [&](const ByteReader& in, std::size_t at) { file.nodes.push_back(ReadNode(in, at)); });
  ReadLeafs(context);
  ForEachRecord(context, kLumpLeafFaces, kLeafFaceSize, "leaf face",
                [&](const ByteReader& in, std::size_t at) { file.leaf_faces.push_back(in.U16(at)); });
}

bool EncodeTreeLump(const BspFile& f, int lump, ByteWriter& out) {
  switch (lump) {
    case kLumpModels:
      for (const BspModel& m : f.models)
        out.Vec3(m.mins), out.Vec3(m.maxs), out.Vec3(m.origin), out.I32(m.headnode), out.I32(m.firstface), out.I32(m.numfaces);
      return true;
    case kLumpNodes:
      for (const BspNode& n : f.nodes) {
        out.I32(n.planenum), out.I32(n.children[0]), out.I32(n.children[1]);
        for (const std::int16_t v : n.mins) out.I16(v);
        for (const std::int16_t v : n.maxs) out.I16(v);
        out.U16(n.firstface), out.U16(n.numfaces), out.I16(n.area), out.Zeros(2);
      }
      return true;
    case kLumpLeafs:
      for (const BspLeaf& l : f.leafs) {
        out.I32(l.contents), out.I16(l.cluster);
        out.U16(static_cast<std::uint16_t>((l.area & 0x1FF) | (l.flags & 0x7F) << 9));
        for (const std::int16_t v : l.mins) out.I16(v);
        for (const std::int16_t v : l.maxs) out.I16(v);
        out.U16(l.firstleafface), out.U16(l.numleaffaces), out.U16(l.firstleafbrush), out.U16(l.numleafbrushes);
        out.I16(l.leaf_water_data_id);
        if (f.leaf_version == 0) WriteLightCube(l.ambient.value_or(BspCompressedLightCube{}), out);
        out.Zeros(2);
      }
      return true;
    case kLumpLeafFaces:
      for (const std::uint16_t face : f.leaf_faces) out.U16(face);
      return true;
    default:
      return false;
  }
}

}  // namespace bsp

int FindLeaf(const BspFile& file, const glm::vec3& point) {
  const auto nodes = static_cast<std::int64_t>(file.nodes.size());
  std::int64_t node = 0;
  // A tree visits each node at most once on the way down; more steps mean a cycle.
  for (std::int64_t step = 0; step < nodes && node >= 0 && node < nodes; ++step) {
    const BspNode& n = file.nodes[static_cast<std::size_t>(node)];
    if (n.planenum < 0 || static_cast<std::size_t>(n.planenum) >= file.planes.size()) return -1;
    const BspPlane& plane = file.planes[static_cast<std::size_t>(n.planenum)];
    const std::int32_t child = glm::dot(plane.normal, point) - plane.dist >= 0.0f ? n.children[0] : n.children[1];
    if (child < 0) {
      const std::int64_t leaf = -1 - std::int64_t{child};
      return leaf < static_cast<std::int64_t>(file.leafs.size()) ? static_cast<int>(leaf) : -1;
    }
    node = child;
  }
  return -1;
}

}  // namespace p9
