// BuildBspFaces on the box room (positions, normals and texture coordinates worked out by hand)
// and on a displacement whose vertices are computed here from the CDispInfo rules.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "bsp_builders.h"
#include "bspfile/bspfaces.h"
#include "tier1/toolmaterials.h"

namespace p9 {
namespace {

std::vector<BspDrawFace> FacesAfterRoundTrip(const BspFile& original) {
  Diagnostics diagnostics;
  const std::optional<BspFile> file = ParseBsp(WriteBsp(original), "test.bsp", diagnostics);
  EXPECT_TRUE(file && diagnostics.Empty()) << diagnostics.ToString();
  return file ? BuildBspFaces(*file) : std::vector<BspDrawFace>{};
}

// Every triangle is clockwise seen from the side `normal` points to: its right-handed normal
// points away from that viewer.
void ExpectClockwise(const BspDrawFace& face) {
  ASSERT_EQ(face.indices.size() % 3, 0u);
  for (std::size_t i = 0; i < face.indices.size(); i += 3) {
    const glm::vec3 a = face.vertices[face.indices[i]].position, b = face.vertices[face.indices[i + 1]].position,
                    c = face.vertices[face.indices[i + 2]].position;
    EXPECT_LT(glm::dot(glm::cross(b - a, c - a), face.normal), 0.0f) << "face " << face.face << " triangle " << i / 3;
  }
}

TEST(BspFaces, BoxRoomDrawsSixFacesFacingInside) {
  const std::vector<BspDrawFace> faces = FacesAfterRoundTrip(test::BoxRoom());
  ASSERT_EQ(faces.size(), 6u);  // nodraw, sky and tools/toolsclip are not drawn
  const glm::vec3 expected_normals[6] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(faces[i].face, static_cast<int>(i));
    EXPECT_EQ(faces[i].normal, expected_normals[i]) << i;
    EXPECT_FALSE(faces[i].displacement);
    ASSERT_EQ(faces[i].vertices.size(), 4u);
    EXPECT_EQ(faces[i].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    ExpectClockwise(faces[i]);
    // Every vertex lies on the face's wall of the box and inside the room's bounds.
    for (const BspFaceVertex& v : faces[i].vertices) {
      EXPECT_EQ(v.normal, expected_normals[i]);
      EXPECT_LE(std::abs(v.position.x), 64.0f);
      EXPECT_LE(std::abs(v.position.y), 64.0f);
    }
  }
  EXPECT_EQ(faces[0].material, "dev/floor");
  EXPECT_EQ(faces[1].material, "dev/ceiling");
  EXPECT_EQ(faces[2].material, "dev/wall");
  // Floor: s = (0.5, 0, 0, 16), t = (0, -0.5, 0, 8), 64 x 32 texels.
  // (-64, 64, 0): u = (-32 + 16) / 64 = -0.25, v = (-32 + 8) / 32 = -0.75.
  // ( 64,-64, 0): u = ( 32 + 16) / 64 =  0.75, v = ( 32 + 8) / 32 =  1.25.
  EXPECT_EQ(faces[0].vertices[0].position, glm::vec3(-64, 64, 0));
  EXPECT_EQ(faces[0].vertices[0].uv, glm::vec2(-0.25f, -0.75f));
  EXPECT_EQ(faces[0].vertices[2].position, glm::vec3(64, -64, 0));
  EXPECT_EQ(faces[0].vertices[2].uv, glm::vec2(0.75f, 1.25f));
  // The negative surfedges (odd edges) give the same polygon order: vertex 1 and 3.
  EXPECT_EQ(faces[0].vertices[1].position, glm::vec3(64, 64, 0));
  EXPECT_EQ(faces[0].vertices[3].position, glm::vec3(-64, -64, 0));
  // Wall x = -64: s = (1,0,0,0), t = (0,0,-1,0), 128 x 128: (-64,-64,128) -> (-0.5, -1).
  EXPECT_EQ(faces[2].vertices[1].uv, glm::vec2(-0.5f, -1.0f));
}

TEST(BspFaces, DisplacementVerticesFromCornerNearestStartPosition) {
  const std::vector<BspDrawFace> faces = FacesAfterRoundTrip(test::Displacement());
  ASSERT_EQ(faces.size(), 1u);
  const BspDrawFace& disp = faces[0];
  EXPECT_TRUE(disp.displacement);
  EXPECT_EQ(disp.material, "nature/grass");
  ASSERT_EQ(disp.vertices.size(), 25u);
  ASSERT_EQ(disp.indices.size(), 32u * 3u);
  // Corner 0 = (64,64,0) (nearest startPosition), corner 1 = (64,0,0), corner 3 = (0,64,0): row r
  // moves y from 64 by -16 r, column c moves x from 64 by -16 c; height 10 r + c.
  EXPECT_EQ(disp.vertices[0].position, glm::vec3(64, 64, 0));
  EXPECT_EQ(disp.vertices[1].position, glm::vec3(48, 64, 1));
  EXPECT_EQ(disp.vertices[5].position, glm::vec3(64, 48, 10));
  EXPECT_EQ(disp.vertices[7].position, glm::vec3(32, 48, 12));
  EXPECT_EQ(disp.vertices[24].position, glm::vec3(0, 0, 44));
  // Texture coordinates of the undisplaced point: s = (1,0,0,0), t = (0,-1,0,0) on 64 x 64.
  EXPECT_EQ(disp.vertices[7].uv, glm::vec2(0.5f, -0.75f));
  // CDispInfo's alternating diagonals: cell 0 (even) splits bottom-left to top-right, cell 1 (odd)
  // top-left to bottom-right.
  EXPECT_EQ(std::vector<std::uint32_t>(disp.indices.begin(), disp.indices.begin() + 12),
            (std::vector<std::uint32_t>{0, 5, 6, 0, 6, 1, 1, 6, 2, 2, 6, 7}));
  ExpectClockwise(disp);
  for (const BspFaceVertex& v : disp.vertices) EXPECT_GT(v.normal.z, 0.5f);
}

// CDispVert::m_flAlpha reaches the drawn vertex as alpha / 255 (WorldVertexTransition's blend),
// in the grid's order, clamped to 0..1 (a NaN reads 0); a brush face's is 0.
TEST(BspFaces, DisplacementAlphaBecomesTheVertexBlend) {
  BspFile file = test::Displacement();
  for (std::size_t k = 0; k < file.disp_verts.size(); ++k) file.disp_verts[k].alpha = static_cast<float>(10 * k);  // 0..240
  file.disp_verts[24].alpha = 300.0f;
  const std::vector<BspDrawFace> faces = FacesAfterRoundTrip(file);
  ASSERT_EQ(faces.size(), 1u);
  ASSERT_EQ(faces[0].vertices.size(), 25u);
  for (std::size_t k = 0; k < 24; ++k) EXPECT_FLOAT_EQ(faces[0].vertices[k].alpha, 10.0f * static_cast<float>(k) / 255.0f) << k;
  EXPECT_EQ(faces[0].vertices[24].alpha, 1.0f) << "300 clamps to 255";
  EXPECT_EQ(DisplacementBlend(-4.0), 0.0f);
  EXPECT_EQ(DisplacementBlend(std::nan("")), 0.0f);
  EXPECT_EQ(DisplacementBlend(127.5), 0.5f);
  for (const BspDrawFace& face : FacesAfterRoundTrip(test::BoxRoom()))
    for (const BspFaceVertex& v : face.vertices) EXPECT_EQ(v.alpha, 0.0f) << "brush face " << face.face;
}

TEST(BspFaces, ToolMaterialsAreRecognised) {
  EXPECT_TRUE(IsNeverDrawnToolMaterial("tools/toolsnodraw"));
  EXPECT_TRUE(IsNeverDrawnToolMaterial("TOOLS\\TOOLSSKYBOX"));
  EXPECT_FALSE(IsNeverDrawnToolMaterial("tools/toolsblack"));
  EXPECT_FALSE(IsNeverDrawnToolMaterial("dev/dev_measuregeneric01"));
}

TEST(BspFaces, SkipsFacesWithoutTexinfoAndHintSkipFlags) {
  BspFile file = test::BoxRoom();
  file.faces[0].texinfo = -1;
  file.texinfo[1].flags = kSurfHint;  // the wall texinfo
  file.texinfo[2].flags = kSurfSkip;  // the ceiling
  const std::vector<BspDrawFace> faces = BuildBspFaces(file);
  EXPECT_TRUE(faces.empty());
}

}  // namespace
}  // namespace p9
