// The fixture writer's bytes at the offsets an independent reader uses (noclip.website's
// src/SourceEngine/Studio.ts, which reads studiohdr_t, mstudiobone_t, the VVD header and the VTX
// records at these constants), so the writer and the readers cannot share one wrong layout.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "studio_writer.h"

namespace p9 {
namespace {

std::int32_t I32(const std::vector<std::byte>& b, std::size_t at) {
  std::uint32_t u = 0;
  for (std::size_t i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(b.at(at + i)) << (8 * i);
  return std::bit_cast<std::int32_t>(u);
}
float F32(const std::vector<std::byte>& b, std::size_t at) { return std::bit_cast<float>(I32(b, at)); }
std::string CString(const std::vector<std::byte>& b, std::size_t at) { return std::string(reinterpret_cast<const char*>(b.data()) + at); }

TEST(StudioLayout, MdlOffsetsMatchNoclip) {
  const auto f = test::WriteStudioModel(test::TwoBoneDesc());
  const auto& m = f.mdl;
  EXPECT_EQ(std::memcmp(m.data(), "IDST", 4), 0);
  EXPECT_EQ(I32(m, 0x04), 48);
  EXPECT_EQ(I32(m, 0x4C), static_cast<std::int32_t>(m.size()));  // length
  EXPECT_EQ(I32(m, 0x9C), 2);                                     // numbones
  const auto bones = static_cast<std::size_t>(I32(m, 0xA0));
  EXPECT_EQ(CString(m, bones + 0xD8 + static_cast<std::size_t>(I32(m, bones + 0xD8))), "arm");  // bone stride 0xD8
  EXPECT_EQ(I32(m, bones + 0xD8 + 0x04), 0);                                                     // parent
  EXPECT_EQ(F32(m, bones + 0xD8 + 0x20), 10.0f);                                                 // pos.x
  EXPECT_EQ(F32(m, bones + 0xD8 + 0x6C), -10.0f);                                                // poseToBone[0][3]
  // quat x y z w at 0x2C: 90 degrees about Y.
  EXPECT_EQ(F32(m, bones + 0xD8 + 0x2C), 0.0f);
  EXPECT_NEAR(F32(m, bones + 0xD8 + 0x30), std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(F32(m, bones + 0xD8 + 0x34), 0.0f);
  EXPECT_NEAR(F32(m, bones + 0xD8 + 0x38), std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(I32(m, 0xCC), 1);                                                                    // numtextures
  const auto texture = static_cast<std::size_t>(I32(m, 0xD0));
  EXPECT_EQ(CString(m, texture + static_cast<std::size_t>(I32(m, texture))), "cube");
  EXPECT_EQ(I32(m, 0xD4), 1);                                                                    // numcdtextures
  EXPECT_EQ(CString(m, static_cast<std::size_t>(I32(m, static_cast<std::size_t>(I32(m, 0xD8))))), "models/test/");
  EXPECT_EQ(I32(m, 0xDC), 1);                                                                    // numskinref
  EXPECT_EQ(I32(m, 0xE0), 1);                                                                    // numskinfamilies
  EXPECT_EQ(I32(m, 0xE8), 1);                                                                    // numbodyparts
  const auto part = static_cast<std::size_t>(I32(m, 0xEC));
  EXPECT_EQ(CString(m, part + static_cast<std::size_t>(I32(m, part))), "body");
  const std::size_t model = part + static_cast<std::size_t>(I32(m, part + 0x0C));
  EXPECT_EQ(CString(m, model), "arm");
  EXPECT_EQ(I32(m, model + 0x48), 1);  // nummeshes
  EXPECT_EQ(I32(m, model + 0x50), 4);  // numvertices
  const std::size_t mesh = model + static_cast<std::size_t>(I32(m, model + 0x4C));
  EXPECT_EQ(I32(m, mesh + 0x04), static_cast<std::int32_t>(model) - static_cast<std::int32_t>(mesh));  // modelindex
  EXPECT_EQ(I32(m, mesh + 0x08), 4);   // numvertices
  EXPECT_EQ(I32(m, mesh + 0x34), 4);   // vertexdata.numLODVertexes[0]
  // studiomdl's alignment: every structure on 4 bytes, the names after all of them.
  for (const std::size_t at : {bones, texture, part, model, mesh}) EXPECT_EQ(at % 4, 0u) << at;
  EXPECT_GT(f.layout.mdl_strings, mesh);
}

TEST(StudioLayout, VvdAndVtxOffsetsMatchNoclip) {
  test::StudioFixtureDesc desc = test::CubeModelDesc();
  desc.lod_fixups = true;
  const auto f = test::WriteStudioModel(desc);
  EXPECT_EQ(std::memcmp(f.vvd.data(), "IDSV", 4), 0);
  EXPECT_EQ(I32(f.vvd, 0x30), 2);                                      // numFixups
  EXPECT_EQ(I32(f.vvd, 0x34), 0x40);                                   // fixupTableStart: after the header
  EXPECT_EQ(I32(f.vvd, 0x38) % 16, 0);                                 // vertexDataStart, 16-aligned
  EXPECT_EQ(I32(f.vvd, 0x3C), I32(f.vvd, 0x38) + 24 * 0x30);           // tangents after 24 vertices of 0x30
  // Stored first: v[12..24), the -Y face's corners (-16,-16,-16), (16,-16,-16), ...; position at 0x10.
  const auto stored = static_cast<std::size_t>(I32(f.vvd, 0x38));
  EXPECT_EQ(F32(f.vvd, stored + 0x10), -16.0f);
  EXPECT_EQ(F32(f.vvd, stored + 0x30 + 0x10), 16.0f);
  EXPECT_EQ(F32(f.vvd, stored + 0x30 + 0x14), -16.0f);
  const auto& x = f.vtx;
  EXPECT_EQ(I32(x, 0x00), 7);
  EXPECT_EQ(I32(x, 0x10), 0x1234ABCD);  // checkSum
  EXPECT_EQ(I32(x, 0x1C), 1);           // numBodyParts
  const auto part = static_cast<std::size_t>(I32(x, 0x20));
  const std::size_t model = part + static_cast<std::size_t>(I32(x, part + 4));
  const std::size_t lod = model + static_cast<std::size_t>(I32(x, model + 4));
  const std::size_t mesh = lod + static_cast<std::size_t>(I32(x, lod + 4));
  const std::size_t group = mesh + static_cast<std::size_t>(I32(x, mesh + 4));
  EXPECT_EQ(group, f.layout.vtx_first_strip_group);
  EXPECT_EQ(I32(x, group + 0x00), 24);  // numVerts
  EXPECT_EQ(I32(x, group + 0x08), 36);  // numIndices
  EXPECT_EQ(static_cast<std::uint8_t>(x.at(group + 0x18)), 0x02u);  // flags: the packed 25-byte header
  const std::size_t strip = group + static_cast<std::size_t>(I32(x, group + 0x14));
  EXPECT_EQ(static_cast<std::uint8_t>(x.at(strip + 0x12)), 0x01u);  // STRIP_IS_TRILIST at 0x12 of the 27-byte strip
  const std::size_t verts = group + static_cast<std::size_t>(I32(x, group + 0x04));
  EXPECT_EQ(static_cast<int>(x.at(verts + 9 + 4)), 2);  // the second Vertex_t (9 bytes): origMeshVertID 2
}

}  // namespace
}  // namespace p9
