// StaticPropLump_t by version. Every version starts with the 56 bytes of StaticPropLumpV4_t
// (Source SDK 2013 public/gamebspfile.h); what follows comes from: v5/v6 gamebspfile.h;
// v7 (v6 + DiffuseModulation) and v8/v9 (CPU/GPU levels, DiffuseModulation, bDisableX360) from
// srctools bsp.py and bspsrc's DStaticPropV7..V9; Source 2013's v10 (m_Flags as int at 64, the
// byte at 31 padding, m_nLightmapResolutionX/Y) from SDK 2013 vrad's StaticPropLump_t and
// bspsrc's DStaticPropV10 (72 bytes); CS:GO's v10 (v9 + m_FlagsEx, 76 bytes) and v11 (+ uniform
// scale, 80 bytes) from bspsrc's DStaticPropV10CSGO/V11CSGO.
#include "staticprops.h"

#include <algorithm>

#include "bytes.h"
#include "layout.h"

namespace p9::bsp {
namespace {

constexpr int kNo = -1;

struct PropLayout {
  int version;
  std::size_t size;
  StaticPropV10Layout v10;
  bool flags8;  // m_Flags as the byte at 31
  int fade_scale, dx_levels, cpu_gpu, diffuse, x360, flags32, flags_ex, lightmap_res, uniform_scale;
};

constexpr StaticPropV10Layout kS13 = StaticPropV10Layout::kSource2013;
constexpr StaticPropV10Layout kCsgo = StaticPropV10Layout::kCsgo;
constexpr PropLayout kLayouts[] = {
    {4, 56, kS13, true, kNo, kNo, kNo, kNo, kNo, kNo, kNo, kNo, kNo},
    {5, 60, kS13, true, 56, kNo, kNo, kNo, kNo, kNo, kNo, kNo, kNo},
    {6, 64, kS13, true, 56, 60, kNo, kNo, kNo, kNo, kNo, kNo, kNo},
    {7, 68, kS13, true, 56, 60, kNo, 64, kNo, kNo, kNo, kNo, kNo},
    {8, 68, kS13, true, 56, kNo, 60, 64, kNo, kNo, kNo, kNo, kNo},
    {9, 72, kS13, true, 56, kNo, 60, 64, 68, kNo, kNo, kNo, kNo},
    {10, 72, kS13, false, 56, 60, kNo, kNo, kNo, 64, kNo, 68, kNo},
    {10, 76, kCsgo, true, 56, kNo, 60, 64, 68, kNo, 72, kNo, kNo},
    {11, 80, kCsgo, true, 56, kNo, 60, 64, 68, kNo, 72, kNo, 76},
};

const PropLayout* FindBySize(int version, std::size_t size) {
  for (const PropLayout& layout : kLayouts)
    if (layout.version == version && layout.size == size) return &layout;
  return nullptr;
}

const PropLayout* FindForWrite(const BspStaticProps& props) {
  for (const PropLayout& layout : kLayouts)
    if (layout.version == props.version && (props.version != 10 || layout.v10 == props.v10_layout)) return &layout;
  return nullptr;
}

std::size_t At(int offset) { return static_cast<std::size_t>(offset); }

BspStaticProp ReadProp(const ByteReader& in, std::size_t at, const PropLayout& l) {
  BspStaticProp p;
  p.origin = in.Vec3(at);
  p.angles = in.Vec3(at + 12);
  p.prop_type = in.U16(at + 24);
  p.first_leaf = in.U16(at + 26);
  p.leaf_count = in.U16(at + 28);
  p.solid = in.U8(at + 30);
  if (l.flags8) p.flags = in.U8(at + 31);
  p.skin = in.I32(at + 32);
  p.fade_min_dist = in.F32(at + 36);
  p.fade_max_dist = in.F32(at + 40);
  p.lighting_origin = in.Vec3(at + 44);
  if (l.fade_scale != kNo) p.forced_fade_scale = in.F32(at + At(l.fade_scale));
  if (l.dx_levels != kNo) p.min_dx_level = in.U16(at + At(l.dx_levels)), p.max_dx_level = in.U16(at + At(l.dx_levels) + 2);
  if (l.cpu_gpu != kNo)
    for (std::size_t i = 0; i < 4; ++i) p.cpu_gpu_levels[i] = in.U8(at + At(l.cpu_gpu) + i);
  if (l.diffuse != kNo)
    for (std::size_t i = 0; i < 4; ++i) p.diffuse_modulation[i] = in.U8(at + At(l.diffuse) + i);
  if (l.x360 != kNo) p.disable_x360 = in.U8(at + At(l.x360)) != 0;
  if (l.flags32 != kNo) p.flags = in.U32(at + At(l.flags32));
  if (l.flags_ex != kNo) p.flags_ex = in.U32(at + At(l.flags_ex));
  if (l.lightmap_res != kNo) p.lightmap_resolution_x = in.U16(at + At(l.lightmap_res)), p.lightmap_resolution_y = in.U16(at + At(l.lightmap_res) + 2);
  if (l.uniform_scale != kNo) p.uniform_scale = in.F32(at + At(l.uniform_scale));
  return p;
}

void WriteProp(ByteWriter& out, const BspStaticProp& p, const PropLayout& l) {
  const std::size_t base = out.Size();
  out.Zeros(l.size);
  std::vector<std::byte>& b = out.Bytes();
  const auto put8 = [&](std::size_t at, std::uint8_t v) { b[base + at] = static_cast<std::byte>(v); };
  const auto put16 = [&](std::size_t at, std::uint16_t v) { put8(at, static_cast<std::uint8_t>(v & 0xFF)), put8(at + 1, static_cast<std::uint8_t>(v >> 8)); };
  const auto put32 = [&](std::size_t at, std::uint32_t v) { out.PatchU32(base + at, v); };
  const auto putf = [&](std::size_t at, float v) { put32(at, std::bit_cast<std::uint32_t>(v)); };
  const auto putv = [&](std::size_t at, const glm::vec3& v) { putf(at, v.x), putf(at + 4, v.y), putf(at + 8, v.z); };
  putv(0, p.origin);
  putv(12, p.angles);
  put16(24, p.prop_type);
  put16(26, p.first_leaf);
  put16(28, p.leaf_count);
  put8(30, p.solid);
  if (l.flags8) put8(31, static_cast<std::uint8_t>(p.flags & 0xFF));
  put32(32, std::bit_cast<std::uint32_t>(p.skin));
  putf(36, p.fade_min_dist);
  putf(40, p.fade_max_dist);
  putv(44, p.lighting_origin);
  if (l.fade_scale != kNo) putf(At(l.fade_scale), p.forced_fade_scale);
  if (l.dx_levels != kNo) put16(At(l.dx_levels), p.min_dx_level), put16(At(l.dx_levels) + 2, p.max_dx_level);
  if (l.cpu_gpu != kNo)
    for (std::size_t i = 0; i < 4; ++i) put8(At(l.cpu_gpu) + i, p.cpu_gpu_levels[i]);
  if (l.diffuse != kNo)
    for (std::size_t i = 0; i < 4; ++i) put8(At(l.diffuse) + i, p.diffuse_modulation[i]);
  if (l.x360 != kNo) put8(At(l.x360), p.disable_x360 ? 1 : 0);
  if (l.flags32 != kNo) put32(At(l.flags32), p.flags);
  if (l.flags_ex != kNo) put32(At(l.flags_ex), p.flags_ex);
  if (l.lightmap_res != kNo) put16(At(l.lightmap_res), p.lightmap_resolution_x), put16(At(l.lightmap_res) + 2, p.lightmap_resolution_y);
  if (l.uniform_scale != kNo) putf(At(l.uniform_scale), p.uniform_scale);
}

// A count followed by that many records; false (with an error) when they do not fit.
bool ReadCount(const ParseContext& context, const ByteReader& in, std::size_t& at, std::size_t record, const char* what, std::size_t& count) {
  if (!in.Has(at, 4)) {
    context.Error(kLumpGameLump, "sprp: the " + std::string(what) + " count at byte " + std::to_string(at) + " is past the end (" +
                                     std::to_string(in.Size()) + " bytes)");
    return false;
  }
  const std::int32_t n = in.I32(at);
  at += 4;
  if (n < 0 || !in.Has(at, static_cast<std::size_t>(n) * record)) {
    context.Error(kLumpGameLump, "sprp: " + std::string(what) + " count " + std::to_string(n) + " needs " +
                                     std::to_string(static_cast<std::int64_t>(n) * static_cast<std::int64_t>(record)) + " bytes, " +
                                     std::to_string(in.Size() - at) + " remain");
    return false;
  }
  count = static_cast<std::size_t>(n);
  return true;
}

// False when the records are in a layout this reader does not know (the caller keeps the lump raw).
bool ReadPropRecords(const ParseContext& context, int version, const ByteReader& in, std::size_t at, std::size_t count, BspStaticProps& out) {
  const std::size_t bytes = in.Size() - at;
  if (bytes % count != 0) {
    context.Error(kLumpGameLump, "sprp version " + std::to_string(version) + ": " + std::to_string(count) + " props do not divide " +
                                     std::to_string(bytes) + " bytes; " + std::to_string(count) + " props skipped");
    return true;
  }
  const PropLayout* layout = FindBySize(version, bytes / count);
  if (!layout) {
    context.Warning(kLumpGameLump, "sprp version " + std::to_string(version) + " with " + std::to_string(bytes / count) +
                                       "-byte props is not a layout this reader knows; its " + std::to_string(count) +
                                       " props are not drawn, and the game lump is kept raw and written back unchanged");
    return false;
  }
  out.v10_layout = layout->v10;
  for (std::size_t i = 0; i < count; ++i) {
    BspStaticProp prop = ReadProp(in, at + i * layout->size, *layout);
    if (prop.prop_type >= out.models.size()) {
      context.Error(kLumpGameLump, "sprp: static prop " + std::to_string(i) + ": prop type " + std::to_string(prop.prop_type) +
                                       " is out of range (" + std::to_string(out.models.size()) + " models); the prop is dropped");
      continue;
    }
    if (std::size_t{prop.first_leaf} + prop.leaf_count > out.leaves.size()) {
      context.Error(kLumpGameLump, "sprp: static prop " + std::to_string(i) + ": leaves " + std::to_string(prop.first_leaf) + "+" +
                                       std::to_string(prop.leaf_count) + " are out of range (" + std::to_string(out.leaves.size()) +
                                       " leaves); the prop is dropped");
      continue;
    }
    prop.model = out.models[prop.prop_type];
    out.props.push_back(std::move(prop));
  }
  return true;
}

}  // namespace

bool ReadStaticProps(const ParseContext& context, int version, std::span<const std::byte> data, BspStaticProps& out) {
  out = {};
  out.version = version;
  const ByteReader in(data);
  std::size_t at = 0, count = 0;
  if (!ReadCount(context, in, at, kStaticPropNameSize, "model dictionary", count)) return true;
  for (std::size_t i = 0; i < count; ++i, at += kStaticPropNameSize) {
    const auto* name = reinterpret_cast<const char*>(data.data() + at);
    out.models.emplace_back(name, std::find(name, name + kStaticPropNameSize, '\0'));
  }
  if (!ReadCount(context, in, at, 2, "leaf", count)) return true;
  for (std::size_t i = 0; i < count; ++i, at += 2) out.leaves.push_back(in.U16(at));
  if (!ReadCount(context, in, at, 0, "prop", count) || count == 0) return true;
  if (ReadPropRecords(context, version, in, at, count, out)) return true;
  out = {};
  return false;
}

bool CanEncodeStaticProps(const BspStaticProps& props) { return FindForWrite(props) != nullptr; }

std::vector<std::byte> EncodeStaticProps(const BspStaticProps& props) {
  const PropLayout* layout = FindForWrite(props);
  if (!layout) return {};
  ByteWriter out;
  out.I32(static_cast<std::int32_t>(props.models.size()));
  for (const std::string& model : props.models) {
    std::array<std::byte, kStaticPropNameSize> name{};
    std::copy_n(reinterpret_cast<const std::byte*>(model.data()), std::min(model.size(), kStaticPropNameSize - 1), name.begin());
    out.Append(name);
  }
  out.I32(static_cast<std::int32_t>(props.leaves.size()));
  for (const std::uint16_t leaf : props.leaves) out.U16(leaf);
  out.I32(static_cast<std::int32_t>(props.props.size()));
  for (const BspStaticProp& prop : props.props) WriteProp(out, prop, *layout);
  return std::move(out.Bytes());
}

}  // namespace p9::bsp
