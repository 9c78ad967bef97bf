// The game lump (LUMP_GAME_LUMP): dgamelumpheader_t {int lumpCount} then dgamelump_t entries
// whose fileofs are offsets in the whole file. An entry with GAMELUMPFLAG_COMPRESSED holds
// Source's LZMA data; its filelen is the uncompressed size, and its compressed size is the
// next entry's fileofs minus its own, so the compressor ends the list with an empty entry
// (public/bspfile.h's dgamelump_t comment; Valve Developer wiki "BSP (Source)", Lump compression).
#include <string>

#include "bytes.h"
#include "context.h"
#include "layout.h"
#include "lzma_codec.h"
#include "staticprops.h"

namespace p9::bsp {
namespace {

constexpr std::uint16_t kGameLumpCompressed = 0x0001;

struct Entry {
  std::uint32_t id;
  std::uint16_t flags, version;
  std::int64_t offset, length;
};

std::string FourCC(std::uint32_t id) {
  std::string text;
  for (int shift = 24; shift >= 0; shift -= 8) {
    const char c = static_cast<char>((id >> shift) & 0xFF);
    text += c >= 0x20 && c < 0x7F ? c : '?';
  }
  return text;
}

std::string Describe(std::size_t index, const Entry& e) {
  return "game lump " + std::to_string(index) + " ('" + FourCC(e.id) + "' version " + std::to_string(e.version) + ")";
}

std::vector<Entry> ReadDirectory(const ParseContext& context, const ByteReader& in) {
  const std::int32_t count = in.Has(0, 4) ? in.I32(0) : 0;
  std::size_t usable = count > 0 ? static_cast<std::size_t>(count) : 0;
  if (!in.Has(0, 4) || count < 0 || !in.Has(4, usable * kGameLumpEntrySize)) {
    usable = in.Size() >= 4 ? (in.Size() - 4) / kGameLumpEntrySize : 0;
    context.Error(kLumpGameLump, "lumpCount " + std::to_string(count) + " does not fit the lump (" + std::to_string(in.Size()) +
                                     " bytes, room for " + std::to_string(usable) + " entries); those are read");
  }
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < usable; ++i) {
    const std::size_t at = 4 + i * kGameLumpEntrySize;
    entries.push_back({in.U32(at), in.U16(at + 4), in.U16(at + 6), in.I32(at + 8), in.I32(at + 12)});
  }
  return entries;
}

// The entry's bytes, decompressed; nullopt (with an error) when they are unusable.
std::optional<std::vector<std::byte>> EntryData(const ParseContext& context, const ByteReader& file, const std::vector<Entry>& entries, std::size_t i) {
  const Entry& e = entries[i];
  std::int64_t stored = e.length;
  if ((e.flags & kGameLumpCompressed) != 0) {
    if (i + 1 >= entries.size()) {
      context.Error(kLumpGameLump, Describe(i, e) + ": compressed, but no entry follows to give its compressed size; skipped");
      return std::nullopt;
    }
    stored = entries[i + 1].offset - e.offset;
  }
  if (stored < 0 || e.offset < 0 || !file.Has(static_cast<std::size_t>(e.offset), static_cast<std::size_t>(stored))) {
    context.Error(kLumpGameLump, Describe(i, e) + ": fileofs " + std::to_string(e.offset) + " length " + std::to_string(stored) +
                                     " is outside the file (" + std::to_string(file.Size()) + " bytes); skipped");
    return std::nullopt;
  }
  const auto bytes = file.Bytes(static_cast<std::size_t>(e.offset), static_cast<std::size_t>(stored));
  if ((e.flags & kGameLumpCompressed) == 0) return std::vector<std::byte>(bytes.begin(), bytes.end());
  std::string error;
  std::optional<std::vector<std::byte>> decoded = DecodeValveLzma(bytes, error);
  if (!decoded) {
    context.Error(kLumpGameLump, Describe(i, e) + ": LZMA: " + error + "; skipped");
    return std::nullopt;
  }
  if (static_cast<std::int64_t>(decoded->size()) != e.length)
    context.Warning(kLumpGameLump, Describe(i, e) + ": filelen " + std::to_string(e.length) + " differs from the decoded size " +
                                       std::to_string(decoded->size()));
  return decoded;
}

}  // namespace

void ReadGameLump(ParseContext& context, std::span<const std::byte> data) {
  const std::vector<std::byte>& lump = context.lumps[kLumpGameLump];
  if (lump.empty()) return;
  const ByteReader file(data);
  const std::vector<Entry> entries = ReadDirectory(context, ByteReader(lump));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (e.id == 0 && e.length == 0) continue;  // the compressor's terminator
    std::optional<std::vector<std::byte>> bytes = EntryData(context, file, entries, i);
    if (!bytes) continue;
    // A second sprp, or one in a layout not known here, stays raw like any other game lump.
    if (e.id == kGameLumpStaticProps && context.file.static_props.version == 0 &&
        ReadStaticProps(context, e.version, *bytes, context.file.static_props))
      continue;
    context.file.game_lumps.push_back({e.id, static_cast<std::uint16_t>(e.flags & ~kGameLumpCompressed), e.version, std::move(*bytes)});
  }
}

}  // namespace p9::bsp
