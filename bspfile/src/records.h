// The lighting and tree records shared by the readers and the writer: ColorRGBExp32 /
// CompressedLightCube coding (public/bspfile.h, mathlib/compressed_light_cube.h) and the
// encoders of the lumps tree.cpp and lighting.cpp read.
#pragma once

#include "bspfile/bspfile.h"
#include "bytes.h"
#include "layout.h"

namespace p9::bsp {

inline BspColorRGBExp32 ReadColor(const ByteReader& in, std::size_t at) {
  return {in.U8(at), in.U8(at + 1), in.U8(at + 2), static_cast<std::int8_t>(in.U8(at + 3))};
}

inline void WriteColor(const BspColorRGBExp32& c, ByteWriter& out) {
  out.U8(c.r), out.U8(c.g), out.U8(c.b), out.U8(static_cast<std::uint8_t>(c.exponent));
}

inline BspCompressedLightCube ReadLightCube(const ByteReader& in, std::size_t at) {
  BspCompressedLightCube cube;
  for (std::size_t i = 0; i < cube.color.size(); ++i) cube.color[i] = ReadColor(in, at + kColorRGBExp32Size * i);
  return cube;
}

inline void WriteLightCube(const BspCompressedLightCube& cube, ByteWriter& out) {
  for (const BspColorRGBExp32& c : cube.color) WriteColor(c, out);
}

// The bytes of `lump` when it is one of the respective file's lumps (false otherwise).
bool EncodeTreeLump(const BspFile& file, int lump, ByteWriter& out);      // tree.cpp: 5, 10, 14, 16
bool EncodeLightingLump(const BspFile& file, int lump, ByteWriter& out);  // lighting.cpp: 8, 15, 51-56

}  // namespace p9::bsp
