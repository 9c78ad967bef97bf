// BuildBspLightmap and the summary inspect prints: VRAD's luxels as the engine uploads them.
#include "engine/bsplighting.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/common.hpp>

#include "scenelights.h"
#include "shaderapi/commandbuffer.h"

namespace p9 {
namespace {

constexpr int kMaxPageDimension = 8192;  // as BakeLightmap's page; llvmpipe allows 16384

// The lightmap block index of style 0 among a face's styles (255 ends the list), or -1.
int StyleZeroBlock(const BspFace& face) {
  for (int k = 0; k < 4 && face.styles[static_cast<std::size_t>(k)] != 255; ++k)
    if (face.styles[static_cast<std::size_t>(k)] == 0) return k;
  return -1;
}

bool Bumped(const BspFile& file, const BspFace& face) {
  return face.texinfo >= 0 && static_cast<std::size_t>(face.texinfo) < file.texinfo.size() &&
         (file.texinfo[static_cast<std::size_t>(face.texinfo)].flags & kSurfBumpLight) != 0;
}

bool NoLight(const BspFile& file, const BspFace& face) {
  return face.texinfo >= 0 && static_cast<std::size_t>(face.texinfo) < file.texinfo.size() &&
         (file.texinfo[static_cast<std::size_t>(face.texinfo)].flags & kSurfNoLight) != 0;
}

// The first luxel of a face's style-0 flat lightmap in `samples`, or -1 when it has none there.
// Per style the face stores 1 lightmap (4 when bumped: the flat one first), each (w+1)(h+1) luxels.
std::int64_t FirstLuxel(const BspFile& file, const BspFace& face, const std::vector<BspColorRGBExp32>& samples) {
  if (face.lightofs < 0 || face.lightofs % 4 != 0 || NoLight(file, face)) return -1;
  const int block = StyleZeroBlock(face);
  if (block < 0) return -1;
  const std::int64_t w = std::int64_t{face.lightmap_texture_size_in_luxels[0]} + 1, h = std::int64_t{face.lightmap_texture_size_in_luxels[1]} + 1;
  if (w < 1 || h < 1) return -1;
  const std::int64_t per_style = w * h * (Bumped(file, face) ? 4 : 1);
  const std::int64_t first = face.lightofs / 4 + block * per_style;
  if (first + w * h > static_cast<std::int64_t>(samples.size())) return -1;  // validation reported it
  return first;
}

struct Block {
  int width = 1, height = 1;
  int x = 0, y = 0;
  std::int64_t first = -1;  // luxels in the chosen lump; -1: a shared one-texel block
};

}  // namespace

std::string_view BspLightingSourceName(BspLightingSource source) {
  switch (source) {
    case BspLightingSource::kHdr: return "hdr";
    case BspLightingSource::kLdr: return "ldr";
    case BspLightingSource::kNone: break;
  }
  return "none";
}

const BspLighting* ChosenLighting(const BspFile& file, BspLightingSource source, const std::vector<BspFace>** faces) {
  const BspLighting* lighting = source == BspLightingSource::kHdr ? &file.hdr : source == BspLightingSource::kLdr ? &file.ldr : nullptr;
  if (faces != nullptr)
    *faces = lighting != nullptr && !lighting->faces.empty() && lighting->faces.size() == file.faces.size() ? &lighting->faces : &file.faces;
  return lighting;
}

BspLightingSummary SummarizeBspLighting(const BspFile& file) {
  BspLightingSummary out;
  out.source = !file.hdr.samples.empty() ? BspLightingSource::kHdr : !file.ldr.samples.empty() ? BspLightingSource::kLdr : BspLightingSource::kNone;
  const std::vector<BspFace>* faces = nullptr;
  const BspLighting* lighting = ChosenLighting(file, out.source, &faces);
  std::set<int> styles;
  for (const BspFace& face : *faces) {
    if (lighting != nullptr && FirstLuxel(file, face, lighting->samples) >= 0) ++out.faces_lit;
    if (face.lightofs < 0) continue;
    for (int k = 0; k < 4 && face.styles[static_cast<std::size_t>(k)] != 255; ++k) styles.insert(face.styles[static_cast<std::size_t>(k)]);
  }
  out.styles.assign(styles.begin(), styles.end());
  return out;
}

std::optional<BspLightmapPage> BuildBspLightmap(const BspFile& file, const std::vector<BspDrawFace>& faces, std::string& error) {
  BspLightmapPage out;
  out.summary = SummarizeBspLighting(file);
  const std::vector<BspFace>* records = nullptr;
  const BspLighting* lighting = ChosenLighting(file, out.summary.source, &records);
  // Block 0 is the shared white texel, block 1 the shared black one; then one per lit face.
  std::vector<Block> blocks(2);
  std::vector<std::size_t> block_of(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const BspFace& face = (*records)[static_cast<std::size_t>(faces[f].face)];
    const std::int64_t first = lighting != nullptr ? FirstLuxel(file, face, lighting->samples) : -1;
    if (first < 0) {
      const bool dark = lighting != nullptr && face.lightofs >= 0 && !NoLight(file, face) && StyleZeroBlock(face) < 0;
      block_of[f] = dark ? 1 : 0;
      continue;
    }
    block_of[f] = blocks.size();
    blocks.push_back({face.lightmap_texture_size_in_luxels[0] + 1, face.lightmap_texture_size_in_luxels[1] + 1, 0, 0, first});
  }
  std::vector<ChartSize> sizes;
  for (const Block& b : blocks) sizes.push_back({b.width, b.height});
  const PackedCharts packed = PackCharts(sizes, kMaxPageDimension);  // the one packer, BakeLightmap's
  if (!packed.fits) {
    error = std::to_string(blocks.size() - 2) + " face lightmaps need a " + std::to_string(packed.width) + "x" + std::to_string(packed.height) +
            " page, over the " + std::to_string(kMaxPageDimension) + " limit";
    return std::nullopt;
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) blocks[b].x = packed.corner[b][0], blocks[b].y = packed.corner[b][1];
  Lightmap& page = out.page;
  page.width = packed.width, page.height = std::max(packed.height, 1);
  page.texels.assign(static_cast<std::size_t>(page.width) * static_cast<std::size_t>(page.height) * 4, 0.0f);
  auto texel = [&](int x, int y) { return &page.texels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(page.width) + static_cast<std::size_t>(x)) * 4]; };
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = blocks[b];
    for (int j = 0; j < block.height; ++j)
      for (int i = 0; i < block.width; ++i) {
        // The page is RGBA16F: HDR luxels past half's range are clamped to its largest value.
        const glm::vec3 c = b == 0 ? glm::vec3(1.0f) : b == 1 ? glm::vec3(0.0f)
                            : glm::min(lighting->samples[static_cast<std::size_t>(block.first + j * block.width + i)].Linear(), glm::vec3(65504.0f));
        float* t = texel(block.x + i, block.y + j);
        t[0] = c.x, t[1] = c.y, t[2] = c.z, t[3] = 1.0f;
      }
  }
  out.uvs.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Block& block = blocks[block_of[f]];
    const bool shared = block_of[f] < 2;
    for (const BspFaceVertex& v : faces[f].vertices) {
      // Luxel (i, j) is texel (x + i, y + j), whose centre is at + 0.5 (Source adds the same half luxel).
      const glm::vec2 at = shared ? glm::vec2(0.0f) : glm::clamp(v.luxel, glm::vec2(0.0f), glm::vec2(block.width - 1, block.height - 1));
      out.uvs[f].push_back({(static_cast<float>(block.x) + at.x + 0.5f) / static_cast<float>(page.width),
                            (static_cast<float>(block.y) + at.y + 0.5f) / static_cast<float>(page.height)});
    }
  }
  return out;
}

std::array<std::array<float, 3>, 6> AmbientCubeFromBsp(const BspCompressedLightCube& cube) {
  std::array<std::array<float, 3>, 6> out{};
  for (std::size_t i = 0; i < 6; ++i) {
    const glm::vec3 c = cube.color[i].Linear();
    out[i] = {c.x, c.y, c.z};
  }
  return out;
}

BspModelLighting::BspModelLighting(const BspFile& file, BspLightingSource source) {
  tree_.planes = file.planes, tree_.nodes = file.nodes, tree_.leafs = file.leafs, tree_.leaf_version = file.leaf_version;
  if (const BspLighting* chosen = ChosenLighting(file, source, nullptr)) lighting_ = *chosen;
  // Version 0 leaves carry their cube inline; a map lit in only one kind still has those.
  for (const BspWorldLight& w : lighting_.worldlights)
    if (auto light = InstanceLightFromWorldLight(w)) lights_.push_back(*light);
}

int BspModelLighting::Leaf(const glm::dvec3& origin) const { return FindLeaf(tree_, glm::vec3(origin)); }

void BspModelLighting::Light(const glm::dvec3& origin, const std::array<std::array<float, 3>, 6>& fallback, InstanceContext& instance) const {
  const int leaf = Leaf(origin);
  // The engine blends the leaf's samples (Mod_LeafAmbientColorAtPos) rather than taking the nearest:
  // VRAD drops the samples that blend predicts, so the nearest alone can be far off.
  const auto blend = leaf >= 0 ? LeafAmbientBlend(tree_, lighting_, leaf, glm::vec3(origin)) : std::nullopt;
  instance.ambient_cube = fallback;
  if (blend)
    for (std::size_t i = 0; i < 6; ++i) instance.ambient_cube[i] = {(*blend)[i].x, (*blend)[i].y, (*blend)[i].z};
  instance.lights = StrongestLights(lights_, origin, static_cast<std::size_t>(kMaxInstanceLights));
}

std::optional<InstanceLight> InstanceLightFromWorldLight(const BspWorldLight& w) {
  // dworldlight_t's intensity is in VRAD's 0..255 light units, as its luxels are before
  // TexLightToLinear divides by 255 (shaderapi/instancecontext.h: the colour at falloff 1).
  InstanceLight light;
  light.color = {w.intensity.x / 255.0f, w.intensity.y / 255.0f, w.intensity.z / 255.0f};
  light.position = {w.origin.x, w.origin.y, w.origin.z};
  light.direction = {w.normal.x, w.normal.y, w.normal.z};  // a spot's axis, the sun's direction of travel
  light.attenuation = {w.constant_attn, w.linear_attn, w.quadratic_attn};
  light.range = w.radius > 0 ? w.radius : 0.0f;
  switch (w.type) {
    case BspEmitType::kSkyAmbient: return std::nullopt;  // in the leaf ambient samples already
    case BspEmitType::kSkylight:
      light.kind = LightKind::kDirectional;
      light.attenuation = {1, 0, 0};
      return light;
    case BspEmitType::kSpotlight:
      light.kind = LightKind::kSpot;
      light.inner_cos = w.stopdot, light.outer_cos = w.stopdot2, light.exponent = w.exponent;
      return light;
    default:  // point, surface and quake lights: VRAD stores their falloff in the three terms
      light.kind = LightKind::kPoint;
      return light;
  }
}

}  // namespace p9
