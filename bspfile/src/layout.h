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
// dnode_t: planenum, children[2], short mins[3], maxs[3], unsigned short firstface, numfaces, short
// area (30 bytes of fields, 2 of padding).
inline constexpr std::size_t kNodeSize = 32;
// dleaf_t (LUMP_LEAFS version 1): contents, cluster, area:9 flags:7, mins[3], maxs[3], firstleafface,
// numleaffaces, firstleafbrush, numleafbrushes, leafWaterDataID (30 bytes) + 2 padding.
inline constexpr std::size_t kLeafSize = 32;
// dleaf_version_0_t (version 0): the same 30 bytes, CompressedLightCube m_AmbientLighting at 30, 2 padding.
inline constexpr std::size_t kLeafV0Size = 56;
inline constexpr std::size_t kLeafAmbientOffset = 30;
inline constexpr std::size_t kLeafFaceSize = 2;     // unsigned short (dleaffaces)
inline constexpr std::size_t kModelSize = 48;       // dmodel_t: mins, maxs, origin, headnode, firstface, numfaces
inline constexpr std::size_t kColorRGBExp32Size = 4;  // ColorRGBExp32: byte r, g, b; signed char exponent
inline constexpr std::size_t kLightCubeSize = 24;   // CompressedLightCube: ColorRGBExp32 m_Color[6]
// dworldlight_t: origin, intensity, normal, cluster, type, style, stopdot, stopdot2, exponent, radius,
// constant/linear/quadratic_attn, flags, texinfo, owner. CS:GO's lump version 1 inserts
// Vector shadow_cast_offset after normal (at 36).
inline constexpr std::size_t kWorldLightSize = 88;
inline constexpr std::size_t kWorldLightV1Size = 100;
inline constexpr std::size_t kLeafAmbientIndexSize = 4;     // dleafambientindex_t: ambientSampleCount, firstAmbientSample
inline constexpr std::size_t kLeafAmbientLightingSize = 28;  // dleafambientlighting_t: cube, byte x, y, z, pad

static_assert(kDispInfoNeighborsOffset + 4 * 12 + 4 * 10 + 10 * 4 == kDispInfoSize);
static_assert(kLeafAmbientOffset + kLightCubeSize + 2 == kLeafV0Size);
static_assert(kLightCubeSize + 4 == kLeafAmbientLightingSize);
static_assert(kWorldLightSize + 12 == kWorldLightV1Size);

}  // namespace p9::bsp
