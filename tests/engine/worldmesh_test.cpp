#include "bspfile/bspfaces.h"
#include "vbsp/worldmesh.h"
#include "tier1/toolmaterials.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// A 64-unit box in a VMF with per-side materials and Hammer's default texture axes.
std::string BoxVmf(const std::string& classname, const std::string& top_material) {
  auto side = [](int id, const char* plane, const std::string& material, const char* u, const char* v) {
    return "side { \"id\" \"" + std::to_string(id) + "\" \"plane\" \"" + plane + "\" \"material\" \"" + material +
           "\" \"uaxis\" \"" + u + "\" \"vaxis\" \"" + v + "\" }\n";
  };
  std::string solid = "solid { \"id\" \"2\"\n";
  solid += side(1, "(0 64 64) (64 64 64) (64 0 64)", top_material, "[1 0 0 0] 0.25", "[0 -1 0 0] 0.25");
  solid += side(2, "(0 0 0) (64 0 0) (64 64 0)", "DEV\\DEV_FLOOR", "[1 0 0 16] 0.5", "[0 -1 0 0] 0.5");
  solid += side(3, "(0 64 64) (0 0 64) (0 0 0)", "tools/toolsnodraw", "[0 1 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(4, "(64 64 0) (64 0 0) (64 0 64)", "dev/wall", "[0 1 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(5, "(64 64 64) (0 64 64) (0 64 0)", "dev/wall", "[1 0 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += side(6, "(64 0 0) (0 0 0) (0 0 64)", "dev/wall", "[1 0 0 0] 0.25", "[0 0 -1 0] 0.25");
  solid += "}\n";
  if (classname == "worldspawn") return "world { \"id\" \"1\" \"classname\" \"worldspawn\" " + solid + "}";
  return "world { \"id\" \"1\" \"classname\" \"worldspawn\" }\nentity { \"id\" \"3\" \"classname\" \"" + classname + "\" " + solid + "}";
}

WorldMesh Build(const std::string& vmf, const MaterialSizeFn& sizes = {}) {
  Diagnostics d;
  const auto map = LoadVmfFromBuffer("box.vmf", vmf, d);
  EXPECT_TRUE(map.has_value());
  const auto brushes = BuildMapBrushes(*map, d);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  return BuildWorldMesh(brushes, sizes);
}

TEST(WorldMesh, TriangulatesDrawnFacesAndSkipsToolFaces) {
  const WorldMesh mesh = Build(BoxVmf("worldspawn", "dev/top"));
  // 5 drawn quads (the nodraw face is skipped) = 10 triangles.
  EXPECT_EQ(mesh.indices.size(), 30u);
  ASSERT_EQ(mesh.batches.size(), 3u);  // dev/top, DEV\DEV_FLOOR, dev/wall
  EXPECT_EQ(mesh.batches[2].material, "dev/wall");
  EXPECT_EQ(mesh.batches[2].index_count, 18u);  // three wall quads, contiguous
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto& a = mesh.vertices[mesh.indices[t]];
    const auto& b = mesh.vertices[mesh.indices[t + 1]];
    const auto& c = mesh.vertices[mesh.indices[t + 2]];
    // Clockwise seen from outside: (a - b) x (c - b) points along the outward normal (vbsp's rule).
    EXPECT_GT(glm::dot(glm::cross(a.position - b.position, c.position - b.position), a.normal), 0.0f);
  }
}

TEST(WorldMesh, TextureCoordinatesFollowSourcesAxesScaleShiftAndTextureSize) {
  const WorldMesh mesh = Build(BoxVmf("worldspawn", "dev/top"), [](std::string_view material) {
    return material == "DEV\\DEV_FLOOR" ? glm::ivec2(128, 64) : glm::ivec2(256, 256);
  });
  bool checked_top = false, checked_floor = false;
  for (const auto& batch : mesh.batches) {
    for (std::uint32_t i = batch.first_index; i < batch.first_index + batch.index_count; ++i) {
      const WorldVertex& v = mesh.vertices[mesh.indices[i]];
      if (batch.material == "dev/top" && v.position.x == 64.0f && v.position.y == 0.0f) {
        EXPECT_FLOAT_EQ(v.uv.x, (64.0f / 0.25f) / 256.0f);  // 1.0
        EXPECT_FLOAT_EQ(v.uv.y, 0.0f);
        checked_top = true;
      }
      if (batch.material == "DEV\\DEV_FLOOR" && v.position.x == 64.0f && v.position.y == 64.0f) {
        EXPECT_FLOAT_EQ(v.uv.x, (64.0f / 0.5f + 16.0f) / 128.0f);
        EXPECT_FLOAT_EQ(v.uv.y, (-64.0f / 0.5f) / 64.0f);
        checked_floor = true;
      }
    }
  }
  EXPECT_TRUE(checked_top);
  EXPECT_TRUE(checked_floor);
}

// The tangent frame of mathlib/bumpvects.cpp's GetBumpNormals, by hand: the top (u +x, v -y,
// normal +z: s x t = -z, left-handed) gets tangent +x and sign -1; the +x side (u +y, v -z, normal
// +x: s x t = -x, left-handed too) tangent +y, sign -1; the -x side of the same axes is right-handed.
TEST(WorldMesh, TangentsAreTheTextureSAxisWithSourcesHandedness) {
  EXPECT_EQ(SideTangent({1, 0, 0}, {0, -1, 0}, {0, 0, 1}), glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(SideTangent({0, 1, 0}, {0, 0, -1}, {1, 0, 0}), glm::vec4(0, 1, 0, -1));
  EXPECT_EQ(SideTangent({0, 1, 0}, {0, 0, -1}, {-1, 0, 0}), glm::vec4(0, 1, 0, 1));
  // An s axis not in the face's plane is projected onto it and normalised: (1, 0, 1) on the top -> +x.
  const glm::vec4 projected = SideTangent({1, 0, 1}, {0, -1, 0}, {0, 0, 1});
  EXPECT_NEAR(projected.x, 1.0f, 1e-6f);
  EXPECT_NEAR(projected.z, 0.0f, 1e-6f);
  // An s axis along the normal still gives a unit tangent in the plane, never zero.
  const glm::vec4 degenerate = SideTangent({0, 0, 1}, {0, -1, 0}, {0, 0, 1});
  EXPECT_NEAR(glm::length(glm::vec3(degenerate)), 1.0f, 1e-6f);
  EXPECT_NEAR(degenerate.z, 0.0f, 1e-6f);
  // Every vertex of a built face carries its side's tangent: the box's top is +x, -1.
  const WorldMesh mesh = Build(BoxVmf("worldspawn", "dev/top"));
  bool found_top = false;
  for (const WorldVertex& v : mesh.vertices)
    if (v.normal == glm::vec3(0, 0, 1)) {
      found_top = true;
      EXPECT_EQ(v.tangent, glm::vec4(1, 0, 0, -1));
    }
  EXPECT_TRUE(found_top);
}

TEST(WorldMesh, DetailAndFuncBrushesDrawButTriggersAndParallaxVolumesDoNot) {
  EXPECT_FALSE(Build(BoxVmf("func_detail", "dev/top")).indices.empty());
  EXPECT_FALSE(Build(BoxVmf("FUNC_BRUSH", "dev/top")).indices.empty());
  EXPECT_TRUE(Build(BoxVmf("trigger_multiple", "dev/top")).indices.empty());
  EXPECT_TRUE(Build(BoxVmf("Parallax_obb", "dev/top")).indices.empty());
  EXPECT_TRUE(Build(BoxVmf("cubemap_obb", "dev/top")).indices.empty());
}

TEST(WorldMesh, ToolMaterialsMatchCaseInsensitivelyWithEitherSlash) {
  EXPECT_TRUE(IsNeverDrawnToolMaterial("TOOLS\\TOOLSNODRAW"));
  EXPECT_TRUE(IsNeverDrawnToolMaterial("tools/toolsskybox"));
  EXPECT_TRUE(IsNeverDrawnToolMaterial("Tools/ToolsTrigger"));
  EXPECT_FALSE(IsNeverDrawnToolMaterial("dev/dev_measuregeneric01b"));
  EXPECT_FALSE(IsNeverDrawnToolMaterial("tools/toolsnodraw_extra"));
}

}  // namespace
}  // namespace p9
