// Record sizes of the decoded lumps: Source SDK 2013 public/bspfile.h compiled for x86 (4-byte
// int and float, 2-byte short, natural alignment), confirmed against the Valve Developer wiki's
// "BSP (Source)" and bspsrc's struct sizes. Field offsets are written out in lumps.cpp/writer.cpp.
#pragma once

#include <cstddef>

namespace p9::bsp {

inline constexpr std::size_t kPlaneSize = 20;     // dplane_t: normal, dist, type
inline constexpr std::size_t kTexdataSize = 32;   // dtexdata_t: reflectivity, nameStringTableID, width, height, view_width, view_height
inline constexpr std::size_t kVertexSize = 12;    // dvertex_t
inline constexpr std::size_t kTexinfoSize = 72;   // texinfo_t: float[2][4] x 2, flags, texdata
inline constexpr std::size_t kFaceSize = 56;      // dface_t
inline constexpr std::size_t kEdgeSize = 4;       // dedge_t: unsigned short v[2]
inline constexpr std::size_t kSurfedgeSize = 4;   // int
// ddispinfo_t: 48 bytes of scalars (m_iMapFace padded to 4), m_EdgeNeighbors 4 x 12 (CDispSubNeighbor
// is 6 bytes with its padding), m_CornerNeighbors 4 x 10, m_AllowedVerts 10 x 4 (PAD_NUMBER(289, 32) / 32).
inline constexpr std::size_t kDispInfoSize = 176;
inline constexpr std::size_t kDispInfoNeighborsOffset = 48;
inline constexpr std::size_t kDispVertSize = 20;  // CDispVert: m_vVector, m_flDist, m_flAlpha
inline constexpr std::size_t kDispTriSize = 2;    // CDispTri: m_uiTags
inline constexpr std::size_t kCubemapSize = 16;   // dcubemapsample_t: int origin[3], unsigned char size, 3 padding
inline constexpr std::size_t kStringTableSize = 4;  // int offset into LUMP_TEXDATA_STRING_DATA
inline constexpr std::size_t kGameLumpEntrySize = 16;  // dgamelump_t: id, flags, version, fileofs, filelen
inline constexpr std::size_t kStaticPropNameSize = 128;  // STATIC_PROP_NAME_LENGTH

static_assert(kDispInfoNeighborsOffset + 4 * 12 + 4 * 10 + 10 * 4 == kDispInfoSize);

}  // namespace p9::bsp
