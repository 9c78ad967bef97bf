// Compiled maps (bspfile): ParseBsp on the raw bytes; on success every index BuildBspFaces, the
// writer, FindLeaf and the leaf ambient look-ups follow is in range (ParseBsp neutralises bad
// ones), the faces build, and the map writes and reads back.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "bspfile/bspfaces.h"
#include "bspfile/bspfile.h"
#include "fuzz_util.h"

namespace {

template <typename T>
bool InRange(std::int64_t index, const std::vector<T>& v) { return index >= 0 && index < static_cast<std::int64_t>(v.size()); }

void CheckIndices(const p9::BspFile& file) {
  for (const p9::BspFace& face : file.faces) {
    if (face.numedges == 0) continue;
    P9_FUZZ_CHECK(face.texinfo == -1 || InRange(face.texinfo, file.texinfo));
    P9_FUZZ_CHECK(face.dispinfo == -1 || InRange(face.dispinfo, file.dispinfo));
    P9_FUZZ_CHECK(InRange(face.planenum, file.planes));
    P9_FUZZ_CHECK(face.firstedge >= 0 && std::int64_t{face.firstedge} + face.numedges <= static_cast<std::int64_t>(file.surfedges.size()));
  }
  for (const p9::BspTexinfo& t : file.texinfo) P9_FUZZ_CHECK(t.texdata == -1 || InRange(t.texdata, file.texdata));
  for (const p9::BspStaticProp& prop : file.static_props.props) P9_FUZZ_CHECK(InRange(prop.prop_type, file.static_props.models));
  for (const p9::BspCubemap& cubemap : file.cubemaps) P9_FUZZ_CHECK(cubemap.Pixels() >= 1);
}

// A dnode_t child or dmodel_t headnode: a node, or the leaf -(child + 1).
bool ChildInRange(std::int32_t child, const p9::BspFile& file) {
  return child >= 0 ? InRange(child, file.nodes) : InRange(-1 - std::int64_t{child}, file.leafs);
}

bool LightmapInRange(const p9::BspFace& face, const p9::BspFile& file, std::size_t samples) {
  if (face.lightofs == -1) return true;
  int styles = 0;
  while (styles < 4 && face.styles[static_cast<std::size_t>(styles)] != 255) ++styles;
  const bool bump = InRange(face.texinfo, file.texinfo) && (file.texinfo[static_cast<std::size_t>(face.texinfo)].flags & p9::kSurfBumpLight) != 0;
  const std::int64_t luxels = std::int64_t{face.lightmap_texture_size_in_luxels[0] + 1} * (face.lightmap_texture_size_in_luxels[1] + 1);
  return face.lightofs % 4 == 0 && face.lightofs / 4 + luxels * styles * (bump ? 4 : 1) <= static_cast<std::int64_t>(samples);
}

void CheckAmbient(const p9::BspFile& file, const p9::BspLighting& lighting) {
  if (lighting.leaf_ambient_index.empty()) {
    P9_FUZZ_CHECK(lighting.leaf_ambient_lighting.empty() || lighting.leaf_ambient_lighting.size() == file.leafs.size());
    return;
  }
  P9_FUZZ_CHECK(lighting.leaf_ambient_index.size() == file.leafs.size());
  for (const p9::BspLeafAmbientIndex& e : lighting.leaf_ambient_index)
    P9_FUZZ_CHECK(e.ambient_sample_count == 0 ? InRange(e.first_ambient_sample, file.leafs)
                                              : std::size_t{e.first_ambient_sample} + e.ambient_sample_count <= lighting.leaf_ambient_lighting.size());
}

// The tree and lighting indices ParseBsp checks (docs/bspfile.md), and the look-ups on them.
void CheckTreeAndLighting(const p9::BspFile& file) {
  for (const p9::BspNode& n : file.nodes) {
    P9_FUZZ_CHECK(InRange(n.planenum, file.planes));
    P9_FUZZ_CHECK(ChildInRange(n.children[0], file) && ChildInRange(n.children[1], file));
    P9_FUZZ_CHECK(std::size_t{n.firstface} + n.numfaces <= file.faces.size());
  }
  for (const p9::BspModel& m : file.models) {
    P9_FUZZ_CHECK(m.firstface >= 0 && m.numfaces >= 0 && std::int64_t{m.firstface} + m.numfaces <= static_cast<std::int64_t>(file.faces.size()));
    P9_FUZZ_CHECK(ChildInRange(m.headnode, file) || m.headnode == -1);
  }
  for (const p9::BspLeaf& l : file.leafs) {
    P9_FUZZ_CHECK(std::size_t{l.firstleafface} + l.numleaffaces <= file.leaf_faces.size());
    for (std::size_t k = l.firstleafface; k < std::size_t{l.firstleafface} + l.numleaffaces; ++k) P9_FUZZ_CHECK(InRange(file.leaf_faces[k], file.faces));
  }
  const bool shared_hdr = file.hdr.faces.empty() && !file.hdr.samples.empty();
  for (const p9::BspFace& face : file.faces) {
    if (!file.ldr.samples.empty() || !shared_hdr) P9_FUZZ_CHECK(LightmapInRange(face, file, file.ldr.samples.size()));
    if (shared_hdr) P9_FUZZ_CHECK(LightmapInRange(face, file, file.hdr.samples.size()));
  }
  for (const p9::BspFace& face : file.hdr.faces) P9_FUZZ_CHECK(LightmapInRange(face, file, file.hdr.samples.size()));
  for (const p9::BspLighting* lighting : {&file.ldr, &file.hdr}) {
    CheckAmbient(file, *lighting);
    for (const p9::BspWorldLight& w : lighting->worldlights)
      P9_FUZZ_CHECK(static_cast<int>(w.type) >= 0 && static_cast<int>(w.type) <= static_cast<int>(p9::BspEmitType::kSkyAmbient));
  }
  const glm::vec3 point = file.vertexes.empty() ? glm::vec3(0.0f) : file.vertexes.front();
  const int leaf = p9::FindLeaf(file, point);
  P9_FUZZ_CHECK(leaf == -1 || InRange(leaf, file.leafs));
  if (leaf >= 0) {
    (void)p9::LeafAmbientCube(file, file.ldr, leaf, point);
    if (const auto blend = p9::LeafAmbientBlend(file, file.hdr, leaf, point))
      for (const glm::vec3& side : *blend) P9_FUZZ_CHECK(std::isfinite(side.x) && std::isfinite(side.y) && std::isfinite(side.z));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  p9::Diagnostics diagnostics;
  const std::optional<p9::BspFile> file = p9::ParseBsp(std::as_bytes(std::span(data, size)), "fuzz.bsp", diagnostics);
  if (!file) {
    P9_FUZZ_CHECK(diagnostics.HasErrors());
    return 0;
  }
  CheckIndices(*file);
  CheckTreeAndLighting(*file);
  const std::vector<p9::BspDrawFace> faces = p9::BuildBspFaces(*file);
  for (const p9::BspDrawFace& face : faces)
    for (const std::uint32_t index : face.indices) P9_FUZZ_CHECK(index < face.vertices.size());
  p9::BspWriteOptions options;
  options.version = file->version;
  options.l4d2_header = file->l4d2_header;
  p9::Diagnostics again;
  P9_FUZZ_CHECK(p9::ParseBsp(p9::WriteBsp(*file, options), "rewrite.bsp", again).has_value());
  return 0;
}
