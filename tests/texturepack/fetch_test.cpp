// The CPU mirror of the shader fetch: it returns what was packed, through the shared texel-centre
// macros; edge coordinates (the dissertation's i / width) do not.
#include <gtest/gtest.h>

#include <cmath>

#include "texturepack/fetch.h"
#include "texturepack/glsl.h"
#include "tp_helpers.h"

namespace p9 {
namespace {

GeometryTexture Numbered(int width, int rows) {
  GeometryTexture t;
  t.width = width;
  t.rows = rows;
  t.texels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(rows) * 4);
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < width; ++i) t.Texel(r, i)[0] = static_cast<float>(i), t.Texel(r, i)[1] = static_cast<float>(r);
  return t;
}

TEST(FetchGeometry, DecodesWhatWasPacked) {
  const GeometryRowInput rows[] = {test::BoxPlanes({10, 20, 30}, {-1, -2, -3}, {4, 5, 6}), test::BoxTriangles({7, 8, 9}, {-1, -1, -1}, {2, 2, 2})};
  const auto result = PackGeometry(rows);
  ASSERT_TRUE(result.ok());
  const GeometryTexture& t = *result.texture;
  const GeometryRowHeader h0 = FetchGeometryHeader(t, 0);
  EXPECT_EQ(h0.count, 6);
  EXPECT_EQ(h0.mode, P9_GEOMETRY_MODE_CONVEX);
  EXPECT_EQ(h0.flags, 0);
  EXPECT_EQ(FetchGeometryPlane(t, 0, 5), glm::vec4(0, 0, -1, 3));
  const GeometryRowHeader h1 = FetchGeometryHeader(t, 1);
  EXPECT_EQ(h1.count, 12);
  EXPECT_EQ(h1.mode, P9_GEOMETRY_MODE_CONCAVE);
  const auto tri = FetchGeometryTriangle(t, 1, 0);
  EXPECT_EQ(tri[0], glm::vec3(-1, -1, -1));
  EXPECT_EQ(tri[1], glm::vec3(-1, 2, -1));
  EXPECT_EQ(tri[2], glm::vec3(-1, 2, 2));
}

TEST(FetchGeometry, TexelCentresSelectEveryTexelOfEverySize) {
  // Every texel of rows up to the 4096 limit, and every row of a 2048-row texture.
  for (int width : {1, 2, 3, 7, 37, 255, 1000, 1365, 4095, 4096}) {
    const GeometryTexture t = Numbered(width, 1);
    for (int i = 0; i < width; ++i) ASSERT_EQ(FetchGeometryTexel(t, 0, i).x, static_cast<float>(i)) << "width " << width;
  }
  const GeometryTexture tall = Numbered(2, 2048);
  for (int r = 0; r < 2048; ++r) ASSERT_EQ(FetchGeometryTexel(tall, r, 1).y, static_cast<float>(r));
}

// The dissertation addressed texel i at u = i / width, the texel's left edge. A nearest lookup
// there computes floor(u * width), and float rounding of i / width puts some products just below
// i, selecting texel i - 1: which texel is read depends on rounding, not on the layout.
TEST(FetchGeometry, EdgeSamplingReadsTheWrongTexelForSomeIndices) {
  int wrong = 0, checked = 0;
  int example_width = 0, example_index = 0;
  for (int width = 1; width <= 4096; width += width < 64 ? 1 : 61) {
    const GeometryTexture t = Numbered(width, 1);
    for (int i = 0; i < width; ++i, ++checked) {
      const float edge_u = static_cast<float>(i) / static_cast<float>(width);
      if (SampleGeometryNearest(t, edge_u, 0.5f).x != static_cast<float>(i)) {
        if (!wrong) example_width = width, example_index = i;
        ++wrong;
      }
      ASSERT_EQ(FetchGeometryTexel(t, 0, i).x, static_cast<float>(i));  // centres never miss
    }
  }
  EXPECT_GT(wrong, 0) << "edge addressing happened to work for all " << checked << " texels";
  std::printf("edge sampling i/width selects texel i-1 for %d of %d (width, index) pairs; first: width %d index %d\n", wrong, checked,
              example_width, example_index);
  // Half a texel of slack either way at a centre, none at an edge: the edge is the boundary.
  EXPECT_EQ(P9_GEOMETRY_TEXEL_U(3, 8), 3.5f / 8.0f);
}

TEST(GeometryGlsl, IncludeIsTheSameFileCxxIncludes) {
  const std::string_view text = GeometryGlslInclude();
  EXPECT_NE(text.find("#define P9_GEOMETRY_TEXEL_U(index, width) ((float(index) + float(0.5)) / float(width))"), std::string_view::npos);
  EXPECT_NE(text.find("vec4 p9GeometryTexel(sampler2D geometry"), std::string_view::npos);
  const std::string shader = InlineGeometryGlslInclude("#version 450\n  #  include \"texturepack/geometry_texel.inc\"\nvoid main() {}\n");
  EXPECT_TRUE(shader.starts_with("#version 450\n"));
  EXPECT_NE(shader.find("P9_GEOMETRY_TRIANGLE_TEXEL"), std::string::npos);
  EXPECT_TRUE(shader.ends_with("#line 3\nvoid main() {}\n"));
  EXPECT_EQ(InlineGeometryGlslInclude("#include \"other.inc\"\n"), "#include \"other.inc\"\n");
}

}  // namespace
}  // namespace p9
