// What every lump decoder shares: the file name for diagnostics and the message form
// "lump N (name): what", so each problem names the file, the lump and the element.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bspfile/bspfile.h"
#include "bytes.h"
#include "tier1/diagnostic.h"

namespace p9::bsp {

struct ParseContext {
  const std::string& name;
  Diagnostics& diagnostics;
  BspFile& file;
  // Decompressed lump bytes by lump number (empty for absent or unusable lumps).
  std::array<std::vector<std::byte>, kBspLumpCount> lumps;
  // Decoded lumps in a layout the reader does not know: kept raw in other_lumps instead.
  std::array<bool, kBspLumpCount> keep_raw{};

  static std::string Where(int lump) { return "lump " + std::to_string(lump) + " (" + std::string(BspLumpName(lump)) + ")"; }
  void Error(int lump, const std::string& message) const { diagnostics.Error({name, 0, 0}, Where(lump) + ": " + message); }
  void Warning(int lump, const std::string& message) const { diagnostics.Warning({name, 0, 0}, Where(lump) + ": " + message); }
  void FileError(const std::string& message) const { diagnostics.Error({name, 0, 0}, message); }
};

// "WHAT VALUE is out of range (COUNT OF)", the form of every index error.
inline std::string OutOfRange(const char* what, std::int64_t value, std::size_t count, const char* of) {
  return std::string(what) + " " + std::to_string(value) + " is out of range (" + std::to_string(count) + " " + of + ")";
}

inline bool InRange(std::int64_t index, std::size_t count) { return index >= 0 && index < static_cast<std::int64_t>(count); }

// Source's MAX_MAP_* limits (public/bspfile.h) by lump; 0 where the library sets none.
std::size_t LumpLimit(int lump);

// The record count of a fixed-size lump: an error when the length is not a multiple of the
// record size (the partial record is dropped) and when the count is over Source's limit (the
// records past it are dropped).
std::size_t RecordCount(const ParseContext& context, int lump, std::size_t record_size, const char* record_name);

// Calls read(reader, offset) for each whole record of a lump (RecordCount's checks first).
template <typename Read>
void ForEachRecord(const ParseContext& context, int lump, std::size_t size, const char* record_name, Read read) {
  const ByteReader in(context.lumps[static_cast<std::size_t>(lump)]);
  const std::size_t count = RecordCount(context, lump, size, record_name);
  for (std::size_t i = 0; i < count; ++i) read(in, i * size);
}

// Header and directory (header.cpp): fills file.version, map_revision, l4d2_header, lumps.
[[nodiscard]] bool ReadHeader(ParseContext& context, std::span<const std::byte> data);
// Copies each usable lump's bytes, decompressing LZMA lumps (header.cpp).
void LoadLumps(ParseContext& context, std::span<const std::byte> data);

void ReadEntities(ParseContext& context);   // entities.cpp
void ReadGeometry(ParseContext& context);   // lumps.cpp: planes ... disp_tris, cubemaps
void ReadTexdataStrings(ParseContext& context);  // lumps.cpp
void ReadGameLump(ParseContext& context, std::span<const std::byte> data);  // gamelump.cpp
void ReadTree(ParseContext& context);      // tree.cpp: models, nodes, leafs, leaf_faces
void ReadLighting(ParseContext& context);  // lighting.cpp: lighting, worldlights, leaf ambient (LDR and HDR)
void ValidateIndices(ParseContext& context);  // validate.cpp
void ValidateTree(const ParseContext& context, BspFile& file);      // validate_tree.cpp: models, nodes, leafs
void ValidateLighting(const ParseContext& context, BspFile& file);  // validate_tree.cpp: lightofs, ambient, worldlights

}  // namespace p9::bsp
