// The indices of the tree and lighting lumps, checked after the faces (validate.cpp) in the same
// located form, each bad element neutralised so later code can index without checks: a model,
// node or leaf range that does not fit lists no faces, a bad child or headnode becomes -1 (leaf
// 0), a lightmap that does not fit its lighting lump becomes lightofs -1 (no lightmap).
#include "context.h"

namespace p9::bsp {
namespace {

std::string Span(std::int64_t first, std::int64_t count) { return std::to_string(first) + "+" + std::to_string(count); }

// A dnode_t child or dmodel_t headnode: >= 0 a node, < 0 the leaf -(value + 1). Empty when valid.
std::string ChildProblem(const char* what, std::int32_t child, const BspFile& f) {
  if (child >= 0) return InRange(child, f.nodes.size()) ? std::string() : OutOfRange(what, child, f.nodes.size(), "nodes");
  const std::int64_t leaf = -1 - std::int64_t{child};
  if (InRange(leaf, f.leafs.size())) return {};
  return std::string(what) + " " + std::to_string(child) + " (leaf " + std::to_string(leaf) + ") is out of range (" +
         std::to_string(f.leafs.size()) + " leafs)";
}

void CheckModels(const ParseContext& c, BspFile& f) {
  for (std::size_t i = 0; i < f.models.size(); ++i) {
    BspModel& m = f.models[i];
    const std::string at = "model " + std::to_string(i) + ": ";
    if (m.firstface < 0 || m.numfaces < 0 || std::int64_t{m.firstface} + m.numfaces > static_cast<std::int64_t>(f.faces.size())) {
      c.Error(kLumpModels, at + "faces " + Span(m.firstface, m.numfaces) + " are out of range (" + std::to_string(f.faces.size()) +
                               " faces); the model lists no faces");
      m.firstface = 0, m.numfaces = 0;
    }
    if (const std::string problem = ChildProblem("headnode", m.headnode, f); !problem.empty()) {
      c.Error(kLumpModels, at + problem + "; headnode -1 (leaf 0) is used");
      m.headnode = -1;
    }
  }
}

void CheckNodes(const ParseContext& c, BspFile& f) {
  if (!f.nodes.empty() && (f.planes.empty() || f.leafs.empty())) {
    c.Error(kLumpNodes, std::to_string(f.nodes.size()) + " nodes with " + std::to_string(f.planes.size()) + " planes and " +
                            std::to_string(f.leafs.size()) + " leafs: a tree needs both; the nodes are dropped");
    f.nodes.clear();
  }
  for (std::size_t i = 0; i < f.nodes.size(); ++i) {
    BspNode& n = f.nodes[i];
    const std::string at = "node " + std::to_string(i) + ": ";
    if (!InRange(n.planenum, f.planes.size())) {
      c.Error(kLumpNodes, at + OutOfRange("planenum", n.planenum, f.planes.size(), "planes") + "; plane 0 is used");
      n.planenum = 0;
    }
    for (std::size_t k = 0; k < 2; ++k)
      if (const std::string problem = ChildProblem(k == 0 ? "children[0]" : "children[1]", n.children[k], f); !problem.empty()) {
        c.Error(kLumpNodes, at + problem + "; leaf 0 is used");
        n.children[k] = -1;
      }
    if (std::size_t{n.firstface} + n.numfaces > f.faces.size()) {
      c.Error(kLumpNodes, at + "faces " + Span(n.firstface, n.numfaces) + " are out of range (" + std::to_string(f.faces.size()) +
                              " faces); the node lists no faces");
      n.firstface = 0, n.numfaces = 0;
    }
  }
}

// Leaf face ranges within leaf_faces, and each entry a face; a leaf using a bad entry lists no faces.
void CheckLeafs(const ParseContext& c, BspFile& f) {
  std::vector<bool> entry_ok(f.leaf_faces.size(), true);
  for (std::size_t i = 0; i < f.leaf_faces.size(); ++i)
    if (!InRange(f.leaf_faces[i], f.faces.size())) {
      c.Error(kLumpLeafFaces, "entry " + std::to_string(i) + ": " + OutOfRange("face", f.leaf_faces[i], f.faces.size(), "faces"));
      entry_ok[i] = false;
    }
  for (std::size_t i = 0; i < f.leafs.size(); ++i) {
    BspLeaf& l = f.leafs[i];
    const std::string at = "leaf " + std::to_string(i) + ": ";
    const std::size_t end = std::size_t{l.firstleafface} + l.numleaffaces;
    if (end > f.leaf_faces.size()) {
      c.Error(kLumpLeafs, at + "leaf faces " + Span(l.firstleafface, l.numleaffaces) + " are out of range (" +
                              std::to_string(f.leaf_faces.size()) + " leaf faces); the leaf lists no faces");
      l.firstleafface = 0, l.numleaffaces = 0;
      continue;
    }
    for (std::size_t k = l.firstleafface; k < end; ++k)
      if (!entry_ok[k]) {
        c.Error(kLumpLeafs, at + "leaf face " + std::to_string(k) + " is invalid; the leaf lists no faces");
        l.firstleafface = 0, l.numleaffaces = 0;
        break;
      }
  }
}

int StyleCount(const BspFace& face) {
  int n = 0;
  while (n < 4 && face.styles[static_cast<std::size_t>(n)] != 255) ++n;  // styles[] ends at the first 255
  return n;
}

constexpr std::int32_t kMaxLightmapDim = 125;  // MAX_LIGHTMAP_DIM_WITHOUT_BORDER (displacements; brushes: 32)

// The face's lightmap within `samples` (lump `samples_lump`): lightofs a multiple of 4, each
// m_LightmapTextureSizeInLuxels 0..125, and lightofs / 4 + (w + 1)(h + 1) x styles x (4 when the
// texinfo has SURF_BUMPLIGHT, else 1) samples inside the lump. Otherwise lightofs = -1.
void CheckLightmap(const ParseContext& c, const BspFile& f, BspFace& face, int lump, std::size_t i, std::size_t samples, int samples_lump) {
  if (face.lightofs == -1) return;
  const std::string at = "face " + std::to_string(i) + ": ";
  const char* unlit = "; the face has no lightmap (lightofs -1)";
  if (face.lightofs < 0 || face.lightofs % 4 != 0) {
    c.Error(lump, at + "lightofs " + std::to_string(face.lightofs) + " is not a non-negative multiple of 4 (4-byte ColorRGBExp32)" + unlit);
    face.lightofs = -1;
    return;
  }
  for (std::size_t k = 0; k < 2; ++k)
    if (const std::int32_t size = face.lightmap_texture_size_in_luxels[k]; size < 0 || size > kMaxLightmapDim) {
      c.Error(lump, at + "m_LightmapTextureSizeInLuxels[" + std::to_string(k) + "] " + std::to_string(size) + " is not 0.." +
                        std::to_string(kMaxLightmapDim) + " (MAX_LIGHTMAP_DIM_WITHOUT_BORDER)" + unlit);
      face.lightofs = -1;
      return;
    }
  const bool bump = InRange(face.texinfo, f.texinfo.size()) && (f.texinfo[static_cast<std::size_t>(face.texinfo)].flags & kSurfBumpLight) != 0;
  const std::int64_t w = face.lightmap_texture_size_in_luxels[0] + 1, h = face.lightmap_texture_size_in_luxels[1] + 1;
  const int styles = StyleCount(face);
  const std::int64_t first = face.lightofs / 4, count = w * h * styles * (bump ? 4 : 1);
  if (first + count <= static_cast<std::int64_t>(samples)) return;
  c.Error(lump, at + "lightofs " + std::to_string(face.lightofs) + ": samples " + Span(first, count) + " (" + std::to_string(w) + " x " +
                    std::to_string(h) + " luxels x " + std::to_string(styles) + " styles x " + (bump ? "4 bumped" : "1") +
                    ") are out of range (" + std::to_string(samples) + " samples in " + ParseContext::Where(samples_lump) + ")" + unlit);
  face.lightofs = -1;
}

// LDR faces light from lump 8; with no LUMP_FACES_HDR they also index lump 53 (bsplib uses dfaces
// for HDR then), so they are checked against each non-empty one (lump 8 when both are empty).
void CheckFaceLighting(const ParseContext& c, BspFile& f) {
  const bool shared_hdr = f.hdr.faces.empty() && !f.hdr.samples.empty();
  for (std::size_t i = 0; i < f.faces.size(); ++i) {
    if (!f.ldr.samples.empty() || !shared_hdr) CheckLightmap(c, f, f.faces[i], kLumpFaces, i, f.ldr.samples.size(), kLumpLighting);
    if (shared_hdr) CheckLightmap(c, f, f.faces[i], kLumpFaces, i, f.hdr.samples.size(), kLumpLightingHdr);
  }
  for (std::size_t i = 0; i < f.hdr.faces.size(); ++i)
    CheckLightmap(c, f, f.hdr.faces[i], kLumpFacesHdr, i, f.hdr.samples.size(), kLumpLightingHdr);
}

void CheckWorldLights(const ParseContext& c, BspLighting& lighting, int lump) {
  for (std::size_t i = 0; i < lighting.worldlights.size(); ++i) {
    BspWorldLight& w = lighting.worldlights[i];
    const auto type = static_cast<std::int32_t>(w.type);
    if (type >= 0 && type <= static_cast<std::int32_t>(BspEmitType::kSkyAmbient)) continue;
    c.Error(lump, "worldlight " + std::to_string(i) + ": type " + std::to_string(type) +
                      " is not an emittype_t (0..5); the light is turned off (a point light of intensity 0)");
    w.type = BspEmitType::kPoint;
    w.intensity = glm::vec3(0.0f);
  }
}

// One index entry per leaf: ambientSampleCount samples from firstAmbientSample, or with count 0
// firstAmbientSample names the leaf whose samples this one uses. Without an index, one cube per leaf.
void CheckLeafAmbient(const ParseContext& c, const BspFile& f, BspLighting& lighting, int index_lump, int ambient_lump) {
  auto& index = lighting.leaf_ambient_index;
  auto& samples = lighting.leaf_ambient_lighting;
  if (index.empty()) {
    if (!samples.empty() && samples.size() != f.leafs.size()) {
      c.Error(ambient_lump, std::to_string(samples.size()) + " CompressedLightCube records for " + std::to_string(f.leafs.size()) + " leafs (" +
                                ParseContext::Where(index_lump) + " is absent: one per leaf); cut or padded with black");
      samples.resize(f.leafs.size());
    }
    return;
  }
  if (index.size() != f.leafs.size()) {
    c.Error(index_lump, std::to_string(index.size()) + " entries for " + std::to_string(f.leafs.size()) +
                            " leafs (one per leaf); cut or padded with entries without samples");
    index.resize(f.leafs.size());
    if (index.empty()) samples.clear();  // no leaves: nothing can use them (and no index would mean per-leaf cubes)
  }
  for (std::size_t i = 0; i < index.size(); ++i) {
    BspLeafAmbientIndex& e = index[i];
    const std::string at = "entry " + std::to_string(i) + ": ";
    if (e.ambient_sample_count == 0) {
      if (InRange(e.first_ambient_sample, f.leafs.size())) continue;
      c.Error(index_lump, at + OutOfRange("firstAmbientSample (a leaf, ambientSampleCount 0)", e.first_ambient_sample, f.leafs.size(), "leafs") +
                              "; leaf 0 is named");
      e.first_ambient_sample = 0;
    } else if (std::size_t{e.first_ambient_sample} + e.ambient_sample_count > samples.size()) {
      c.Error(index_lump, at + "samples " + Span(e.first_ambient_sample, e.ambient_sample_count) + " are out of range (" +
                              std::to_string(samples.size()) + " samples in " + ParseContext::Where(ambient_lump) + "); the leaf has no samples");
      e = {0, 0};
    }
  }
}

}  // namespace

void ValidateTree(const ParseContext& context, BspFile& file) {
  CheckNodes(context, file);  // first: it may drop the nodes the models name
  CheckModels(context, file);
  CheckLeafs(context, file);
}

void ValidateLighting(const ParseContext& context, BspFile& file) {
  CheckFaceLighting(context, file);
  CheckWorldLights(context, file.ldr, kLumpWorldlights);
  CheckWorldLights(context, file.hdr, kLumpWorldlightsHdr);
  CheckLeafAmbient(context, file, file.ldr, kLumpLeafAmbientIndex, kLumpLeafAmbientLighting);
  CheckLeafAmbient(context, file, file.hdr, kLumpLeafAmbientIndexHdr, kLumpLeafAmbientLightingHdr);
}

}  // namespace p9::bsp
