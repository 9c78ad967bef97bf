// The lighting lumps of both kinds (LDR 8, 15, 52, 56; HDR 53, 54, 51, 55): ColorRGBExp32
// samples, dworldlight_t in its two layouts, the leaf ambient index and samples (and the older
// one-cube-per-leaf layout), TexLightToLinear and the leaf ambient look-ups.
#include <cmath>

#include <glm/ext/vector_double3.hpp>
#include <glm/geometric.hpp>

#include "context.h"
#include "records.h"

namespace p9 {
namespace bsp {
namespace {

struct Kind {
  int lighting, worldlights, index, ambient;
  BspLighting BspFile::*member;
};
constexpr Kind kKinds[] = {
    {kLumpLighting, kLumpWorldlights, kLumpLeafAmbientIndex, kLumpLeafAmbientLighting, &BspFile::ldr},
    {kLumpLightingHdr, kLumpWorldlightsHdr, kLumpLeafAmbientIndexHdr, kLumpLeafAmbientLightingHdr, &BspFile::hdr},
};

// dworldlight_t; version 1 (CS:GO) has shadow_cast_offset after normal and every later field 12 bytes on.
BspWorldLight ReadWorldLight(const ByteReader& in, std::size_t at, bool v1) {
  BspWorldLight w;
  w.origin = in.Vec3(at);
  w.intensity = in.Vec3(at + 12);
  w.normal = in.Vec3(at + 24);
  if (v1) w.shadow_cast_offset = in.Vec3(at + 36);
  const std::size_t b = at + (v1 ? 48 : 36);
  w.cluster = in.I32(b);
  w.type = static_cast<BspEmitType>(in.I32(b + 4));
  w.style = in.I32(b + 8);
  w.stopdot = in.F32(b + 12);
  w.stopdot2 = in.F32(b + 16);
  w.exponent = in.F32(b + 20);
  w.radius = in.F32(b + 24);
  w.constant_attn = in.F32(b + 28);
  w.linear_attn = in.F32(b + 32);
  w.quadratic_attn = in.F32(b + 36);
  w.flags = in.I32(b + 40);
  w.texinfo = in.I32(b + 44);
  w.owner = in.I32(b + 48);
  return w;
}

void WriteWorldLight(const BspWorldLight& w, bool v1, ByteWriter& out) {
  out.Vec3(w.origin), out.Vec3(w.intensity), out.Vec3(w.normal);
  if (v1) out.Vec3(w.shadow_cast_offset);
  out.I32(w.cluster), out.I32(static_cast<std::int32_t>(w.type)), out.I32(w.style);
  out.F32(w.stopdot), out.F32(w.stopdot2), out.F32(w.exponent), out.F32(w.radius);
  out.F32(w.constant_attn), out.F32(w.linear_attn), out.F32(w.quadratic_attn);
  out.I32(w.flags), out.I32(w.texinfo), out.I32(w.owner);
}

void ReadWorldLights(ParseContext& context, int lump, BspLighting& lighting) {
  if (context.lumps[static_cast<std::size_t>(lump)].empty()) return;
  const int version = context.file.lumps[static_cast<std::size_t>(lump)].version;
  if (version != 0 && version != 1) {
    context.Warning(lump, "version " + std::to_string(version) +
                              " is not a layout this reader knows (0: 88-byte dworldlight_t, 1: CS:GO's 100 bytes); the lump is kept undecoded");
    context.keep_raw[static_cast<std::size_t>(lump)] = true;
    return;
  }
  const bool v1 = version == 1;
  ForEachRecord(context, lump, v1 ? kWorldLightV1Size : kWorldLightSize, "dworldlight_t",
                [&](const ByteReader& in, std::size_t at) { lighting.worldlights.push_back(ReadWorldLight(in, at, v1)); });
}

// bsplib's LoadLeafAmbientLighting: without the index lump, the lighting lump is one
// CompressedLightCube per leaf (older version-20 maps). bsplib looks only at the LDR index for
// both kinds; each kind here looks at its own, so an HDR-only map keeps its 28-byte samples.
void ReadLeafAmbient(ParseContext& context, const Kind& kind, BspLighting& lighting) {
  if (context.lumps[static_cast<std::size_t>(kind.index)].empty()) {
    ForEachRecord(context, kind.ambient, kLightCubeSize, "CompressedLightCube", [&](const ByteReader& in, std::size_t at) {
      lighting.leaf_ambient_lighting.push_back({ReadLightCube(in, at), 0, 0, 0, 0});
    });
    return;
  }
  ForEachRecord(context, kind.index, kLeafAmbientIndexSize, "dleafambientindex_t", [&](const ByteReader& in, std::size_t at) {
    lighting.leaf_ambient_index.push_back({in.U16(at), in.U16(at + 2)});
  });
  ForEachRecord(context, kind.ambient, kLeafAmbientLightingSize, "dleafambientlighting_t", [&](const ByteReader& in, std::size_t at) {
    lighting.leaf_ambient_lighting.push_back({ReadLightCube(in, at), in.U8(at + 24), in.U8(at + 25), in.U8(at + 26), in.U8(at + 27)});
  });
}

const Kind* KindOf(int lump) {
  for (const Kind& kind : kKinds)
    if (lump == kind.lighting || lump == kind.worldlights || lump == kind.index || lump == kind.ambient) return &kind;
  return nullptr;
}

}  // namespace

void ReadLighting(ParseContext& context) {
  for (const Kind& kind : kKinds) {
    BspLighting& lighting = context.file.*kind.member;
    ForEachRecord(context, kind.lighting, kColorRGBExp32Size, "ColorRGBExp32",
                  [&](const ByteReader& in, std::size_t at) { lighting.samples.push_back(ReadColor(in, at)); });
    ReadWorldLights(context, kind.worldlights, lighting);
    ReadLeafAmbient(context, kind, lighting);
  }
}

bool EncodeLightingLump(const BspFile& f, int lump, ByteWriter& out) {
  const Kind* kind = KindOf(lump);
  if (!kind) return false;
  const BspLighting& lighting = f.*kind->member;
  if (lump == kind->lighting) {
    for (const BspColorRGBExp32& c : lighting.samples) WriteColor(c, out);
  } else if (lump == kind->worldlights) {
    const bool v1 = f.lumps[static_cast<std::size_t>(lump)].version == 1;
    for (const BspWorldLight& w : lighting.worldlights) WriteWorldLight(w, v1, out);
  } else if (lump == kind->index) {
    for (const BspLeafAmbientIndex& i : lighting.leaf_ambient_index) out.U16(i.ambient_sample_count), out.U16(i.first_ambient_sample);
  } else {
    const bool per_leaf = lighting.leaf_ambient_index.empty();  // the older layout, as read
    for (const BspLeafAmbientLighting& s : lighting.leaf_ambient_lighting) {
      WriteLightCube(s.cube, out);
      if (!per_leaf) out.U8(s.x), out.U8(s.y), out.U8(s.z), out.U8(s.pad);
    }
  }
  return true;
}

}  // namespace bsp

// TexLightToLinear (mathlib): c * power2_n[exponent + 128], power2_n[i] = 2^(i - 128) / 255. In
// double, so 255 * 2^127 does not overflow before the division and 2^-128 keeps its precision.
glm::vec3 BspColorRGBExp32::Linear() const {
  const double scale = std::ldexp(1.0, exponent) / 255.0;
  return {static_cast<float>(r * scale), static_cast<float>(g * scale), static_cast<float>(b * scale)};
}

namespace {

// The samples LeafAmbientCube and LeafAmbientBlend choose from, with the leaf whose bounds place
// them; empty when there are none.
struct LeafSamples {
  std::span<const BspLeafAmbientLighting> samples;
  const BspLeaf* bounds = nullptr;
};

LeafSamples SamplesOf(const BspFile& file, const BspLighting& lighting, std::int64_t leaf) {
  const auto in_range = [](std::int64_t i, std::size_t n) { return i >= 0 && i < static_cast<std::int64_t>(n); };
  if (!in_range(leaf, file.leafs.size())) return {};
  const auto& index = lighting.leaf_ambient_index;
  const auto& all = lighting.leaf_ambient_lighting;
  if (index.empty()) {
    if (!in_range(leaf, all.size())) return {};
    return {std::span(all).subspan(static_cast<std::size_t>(leaf), 1), &file.leafs[static_cast<std::size_t>(leaf)]};
  }
  if (!in_range(leaf, index.size())) return {};
  // A leaf without samples (a solid one) names the leaf whose samples it uses (vrad's
  // NearestNeighborWithLight); one step, as the engine's Mod_LeafAmbientColorAtPos.
  if (index[static_cast<std::size_t>(leaf)].ambient_sample_count == 0) leaf = index[static_cast<std::size_t>(leaf)].first_ambient_sample;
  if (!in_range(leaf, index.size()) || !in_range(leaf, file.leafs.size())) return {};
  const BspLeafAmbientIndex& entry = index[static_cast<std::size_t>(leaf)];
  if (entry.ambient_sample_count == 0 || std::size_t{entry.first_ambient_sample} + entry.ambient_sample_count > all.size()) return {};
  return {std::span(all).subspan(entry.first_ambient_sample, entry.ambient_sample_count), &file.leafs[static_cast<std::size_t>(leaf)]};
}

// dleafambientlighting_t's x, y, z: fractions 0..255 of the leaf's mins..maxs (vrad's Fixed8Fraction).
glm::vec3 SamplePosition(const BspLeaf& leaf, const BspLeafAmbientLighting& s) {
  const glm::vec3 mins(leaf.mins[0], leaf.mins[1], leaf.mins[2]);
  const glm::vec3 maxs(leaf.maxs[0], leaf.maxs[1], leaf.maxs[2]);
  return mins + (maxs - mins) * (glm::vec3(s.x, s.y, s.z) / 255.0f);
}

std::optional<BspCompressedLightCube> InlineCube(const BspFile& file, int leaf) {
  if (leaf < 0 || static_cast<std::size_t>(leaf) >= file.leafs.size()) return std::nullopt;
  return file.leafs[static_cast<std::size_t>(leaf)].ambient;
}

}  // namespace

std::optional<BspCompressedLightCube> LeafAmbientCube(const BspFile& file, const BspLighting& lighting, int leaf, const glm::vec3& point) {
  if (lighting.leaf_ambient_index.empty() && lighting.leaf_ambient_lighting.empty()) return InlineCube(file, leaf);
  const LeafSamples found = SamplesOf(file, lighting, leaf);
  if (found.samples.empty()) return std::nullopt;
  std::size_t best = 0;
  float best_distance = 0.0f;
  for (std::size_t i = 0; i < found.samples.size(); ++i) {
    const glm::vec3 d = SamplePosition(*found.bounds, found.samples[i]) - point;
    const float distance = glm::dot(d, d);
    if (i == 0 || distance < best_distance) best = i, best_distance = distance;
  }
  return found.samples[best].cube;
}

std::optional<std::array<glm::vec3, 6>> LeafAmbientBlend(const BspFile& file, const BspLighting& lighting, int leaf, const glm::vec3& point) {
  std::array<glm::vec3, 6> out{};
  if (lighting.leaf_ambient_index.empty() && lighting.leaf_ambient_lighting.empty()) {
    const std::optional<BspCompressedLightCube> cube = InlineCube(file, leaf);
    if (!cube) return std::nullopt;
    for (std::size_t side = 0; side < 6; ++side) out[side] = cube->color[side].Linear();
    return out;
  }
  const LeafSamples found = SamplesOf(file, lighting, leaf);
  if (found.samples.empty() || !std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z)) return std::nullopt;
  // In double: a far point's weights stay above zero and 65535 samples of 2^127 do not overflow,
  // so the result, a weighted mean of the samples, is finite.
  double total = 0.0;
  std::array<glm::dvec3, 6> sum{};
  for (const BspLeafAmbientLighting& s : found.samples) {
    const glm::dvec3 d = glm::dvec3(SamplePosition(*found.bounds, s)) - glm::dvec3(point);
    const double factor = 1.0 / (glm::dot(d, d) + 1.0);
    total += factor;
    for (std::size_t side = 0; side < 6; ++side) sum[side] += glm::dvec3(s.cube.color[side].Linear()) * factor;
  }
  for (std::size_t side = 0; side < 6; ++side) out[side] = glm::vec3(sum[side] / total);
  return out;
}

}  // namespace p9
