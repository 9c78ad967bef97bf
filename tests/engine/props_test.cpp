#include "engine/props.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>

#include <glm/geometric.hpp>

#include "engine/camera.h"
#include "../bsp/bsp_studio_fixture.h"
#include "map_builders.h"
#include "materialsystem/icubemaptexture.h"

namespace p9 {
namespace {

const std::filesystem::path kGame = P9_ENGINE_TEST_DATA;  // has models/crate.obj

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("p9_props_test_" + name + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path Write(const std::string& relative, const std::string& text) const {
    const auto file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

VmfEntity Prop(int id, std::string classname, std::vector<VmfKeyValue> keys) {
  VmfEntity e;
  e.id = id;
  e.classname = std::move(classname);
  e.keys = std::move(keys);
  return e;
}

glm::dvec3 Apply(const std::array<float, 12>& m, const glm::dvec3& p) {
  return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
          m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]};
}

void ExpectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-4) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

ModelMesh LoadCrate() {
  Diagnostics d;
  auto mesh = LoadObjModel(kGame / "models" / "crate.obj", d);
  EXPECT_TRUE(mesh) << d.ToString();
  EXPECT_TRUE(d.Empty()) << d.ToString();
  return mesh ? *mesh : ModelMesh{};
}

// ---- entities --------------------------------------------------------------------------------

TEST(Props, ClassnamesMatchIgnoringCase) {
  EXPECT_TRUE(IsPropClassname("prop_static"));
  EXPECT_TRUE(IsPropClassname("Prop_Dynamic"));
  EXPECT_TRUE(IsPropClassname("PROP_PHYSICS"));
  EXPECT_TRUE(IsPropClassname("prop_dynamic_override"));
  EXPECT_TRUE(IsPropClassname("prop_physics_override"));
  EXPECT_FALSE(IsPropClassname("prop_detail"));
  EXPECT_FALSE(IsPropClassname("env_cubemap"));
}

// The FileSystem over `dirs` in order (a prop's model is found as any game file is).
FileSystem Files(const std::vector<std::filesystem::path>& dirs) {
  FileSystem files;
  for (const auto& dir : dirs) EXPECT_EQ(files.AddDirectory(dir), "");
  return files;
}

TEST(Props, ModelsAreFoundThroughTheFileSystemInSearchOrder) {
  const TempDir first("order");
  first.Write("models/Crate.obj", "v 0 0 0\n");
  VmfMap map = test::EmptyMap("order.vmf");
  for (const char* model : {"MODELS\\CRATE.OBJ", "/models/malformed.obj", "models/none.obj", "models/../models/crate.obj", "models"})
    map.entities.push_back(Prop(static_cast<int>(map.entities.size()) + 1, "prop_static", {{"model", model}, {"origin", "0 0 0"}}));
  Diagnostics d;
  const auto props = CollectProps(map, Files({first.path(), kGame}), d);
  ASSERT_EQ(props.size(), 2u) << d.ToString();
  EXPECT_EQ(props[0].model_file, "MODELS/CRATE.OBJ");
  EXPECT_EQ(props[0].model_origin, (first.path() / "models" / "Crate.obj").string()) << "the first search path wins, ignoring case";
  EXPECT_EQ(props[1].model_file, "models/malformed.obj") << "a leading slash is dropped";
  EXPECT_EQ(props[1].model_origin, (kGame / "models" / "malformed.obj").string());
  EXPECT_EQ(d.ErrorCount(), 2u) << d.ToString();  // none.obj and the ".." name; "models" is skipped as another format
  EXPECT_NE(d.ToString().find("'models/../models/crate.obj' is in no search path"), std::string::npos) << d.ToString();
}

TEST(Props, CollectsObjPropsWithTheirTransform) {
  VmfMap map = test::EmptyMap("props.vmf");
  map.entities.push_back(Prop(10, "prop_static", {{"model", "models/CRATE.obj"}, {"origin", "100 0 0"}, {"angles", "0 90 0"}, {"modelscale", "2"}}));
  map.entities.push_back(Prop(11, "Prop_Dynamic", {{"targetname", "door"}, {"model", "models\\crate.obj"}, {"origin", "0 0 64"}}));
  map.entities.push_back(Prop(12, "prop_physics", {{"model", "models/crate.obj"}, {"origin", "1 2 3"}, {"angles", "30 45 60"}}));
  map.entities.push_back(Prop(13, "env_cubemap", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}}));
  Diagnostics d;
  const auto props = CollectProps(map, Files({kGame}), d);
  EXPECT_TRUE(d.Empty()) << d.ToString();
  ASSERT_EQ(props.size(), 3u);

  const PropInstance& s = props[0];
  EXPECT_EQ(s.entity_id, 10);
  EXPECT_EQ(s.classname, "prop_static");
  EXPECT_EQ(s.model, "models/CRATE.obj");
  EXPECT_EQ(s.model_file, "models/CRATE.obj");
  EXPECT_EQ(s.model_origin, (kGame / "models" / "crate.obj").string());
  EXPECT_TRUE(s.is_static);
  EXPECT_EQ(s.CubemapGeometry(), CUBEMAP_APPLY_STATIC_PROPS);
  EXPECT_DOUBLE_EQ(s.scale, 2);
  // Yaw 90: model X (forward) -> world +Y, model Y (left) -> world -X; scaled by 2.
  ExpectNear(Apply(s.model_to_world, {1, 0, 0}), {100, 2, 0});
  ExpectNear(Apply(s.model_to_world, {0, 1, 0}), {98, 0, 0});
  ExpectNear(Apply(s.model_to_world, {0, 0, 1}), {100, 0, 2});

  const PropInstance& dyn = props[1];
  EXPECT_EQ(dyn.targetname, "door");
  EXPECT_FALSE(dyn.is_static);
  EXPECT_EQ(dyn.CubemapGeometry(), CUBEMAP_APPLY_DYNAMIC_PROPS);
  EXPECT_DOUBLE_EQ(dyn.scale, 1);
  ExpectNear(dyn.angles, {0, 0, 0});
  EXPECT_EQ(dyn.model_to_world, (std::array<float, 12>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 64}));

  // Any angles: the rotation is AngleMatrix's, model axes onto forward / left / up.
  const PropInstance& phys = props[2];
  EXPECT_EQ(phys.CubemapGeometry(), CUBEMAP_APPLY_DYNAMIC_PROPS);
  const AngleBasis b = AngleVectors(phys.angles);
  ExpectNear(Apply(phys.model_to_world, {1, 0, 0}), glm::dvec3(1, 2, 3) + b.forward, 1e-6);
  ExpectNear(Apply(phys.model_to_world, {0, 1, 0}), glm::dvec3(1, 2, 3) - b.right, 1e-6);
  ExpectNear(Apply(phys.model_to_world, {0, 0, 1}), glm::dvec3(1, 2, 3) + b.up, 1e-6);
}

TEST(Props, OtherModelFormatsAreSkippedWithOneWarningPerModel) {
  VmfMap map = test::EmptyMap();
  map.entities.push_back(Prop(10, "prop_static", {{"model", "models/props/barrel.smd"}, {"origin", "0 0 0"}}));
  map.entities.push_back(Prop(11, "prop_static", {{"model", "Models/Props/Barrel.SMD"}, {"origin", "0 0 0"}}));
  map.entities.push_back(Prop(12, "prop_dynamic", {{"model", "models/props/lamp.dmx"}, {"origin", "0 0 0"}}));
  map.entities.push_back(Prop(13, "prop_dynamic", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}}));
  Diagnostics d;
  const auto props = CollectProps(map, Files({kGame}), d);
  ASSERT_EQ(props.size(), 1u);
  EXPECT_EQ(props[0].entity_id, 13);
  EXPECT_FALSE(d.HasErrors()) << d.ToString();
  ASSERT_EQ(d.All().size(), 2u) << d.ToString();
  EXPECT_NE(d.All()[0].message.find("'models/props/barrel.smd' (first used by prop_static entity 10)"), std::string::npos) << d.ToString();
  EXPECT_NE(d.All()[1].message.find("lamp.dmx"), std::string::npos) << d.ToString();
}

TEST(Props, BadKeysAndMissingModelsAreErrorsAndThePropIsLeftOut) {
  VmfMap map = test::EmptyMap("bad.vmf");
  map.entities.push_back(Prop(20, "prop_static", {{"origin", "0 0 0"}}));
  map.entities.push_back(Prop(21, "prop_static", {{"model", "models/crate.obj"}}));
  map.entities.push_back(Prop(22, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 zero"}}));
  map.entities.push_back(Prop(23, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}, {"angles", "0 90"}}));
  map.entities.push_back(Prop(24, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}, {"modelscale", "-1"}}));
  map.entities.push_back(Prop(25, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}, {"modelscale", "big"}}));
  map.entities.push_back(Prop(26, "prop_physics", {{"model", "models/props/missing.obj"}, {"origin", "0 0 0"}}));
  map.entities.push_back(Prop(27, "prop_dynamic_override", {{"model", "models/props/missing.mdl"}, {"origin", "0 0 0"}}));
  map.entities.push_back(Prop(28, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}, {"skin", "1.5"}}));
  map.entities.push_back(Prop(29, "prop_static", {{"model", "models/crate.obj"}, {"origin", "0 0 0"}, {"skin", "-1"}}));
  Diagnostics d;
  EXPECT_TRUE(CollectProps(map, Files({kGame}), d).empty());
  const std::string text = d.ToString();
  EXPECT_EQ(d.ErrorCount(), 10u) << text;
  for (const char* expected : {"bad.vmf", "prop_static entity 20: has no \"model\"", "entity 21: has no \"origin\"", "'0 0 zero'",
                               "'0 90' is not three numbers (pitch yaw roll)", "'-1' is not a positive number", "'big'",
                               "prop_physics entity 26: model 'models/props/missing.obj' is in no search path (searched: ",
                               "prop_dynamic_override entity 27: model 'models/props/missing.mdl' is in no search path",
                               "entity 28: \"skin\" '1.5' is not a whole number from 0", "entity 29: \"skin\" '-1'"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  EXPECT_NE(text.find(kGame.string()), std::string::npos) << "the searched directories are listed";
}

// ---- OBJ models ------------------------------------------------------------------------------

TEST(ObjModel, OneBatchPerMaterialInOrderOfFirstUse) {
  const ModelMesh mesh = LoadCrate();
  ASSERT_EQ(mesh.batches.size(), 2u);
  EXPECT_EQ(mesh.batches[0].material, "props/crate_side");
  EXPECT_EQ(mesh.batches[0].first_index, 0u);
  EXPECT_EQ(mesh.batches[0].index_count, 30u) << "5 quads: four sides and the bottom";
  EXPECT_EQ(mesh.batches[1].material, "props/crate_top");
  EXPECT_EQ(mesh.batches[1].first_index, 30u);
  EXPECT_EQ(mesh.batches[1].index_count, 6u);
  EXPECT_EQ(mesh.indices.size(), 36u);
  EXPECT_EQ(mesh.vertices.size(), 24u) << "corners sharing position, normal and texcoord are shared";
  for (const std::uint32_t i : mesh.indices) EXPECT_LT(i, mesh.vertices.size());
  ExpectNear(glm::dvec3(mesh.bounds_min), {-8, -8, 0});
  ExpectNear(glm::dvec3(mesh.bounds_max), {8, 8, 16});
}

TEST(ObjModel, TrianglesAreClockwiseSeenFromTheFront) {
  const ModelMesh mesh = LoadCrate();
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const ModelVertex& a = mesh.vertices[mesh.indices[t]];
    const ModelVertex& b = mesh.vertices[mesh.indices[t + 1]];
    const ModelVertex& c = mesh.vertices[mesh.indices[t + 2]];
    // Counter-clockwise from the front would make (b - a) x (c - a) point along the normal.
    EXPECT_LT(glm::dot(glm::cross(b.pos - a.pos, c.pos - a.pos), a.normal), 0) << "triangle " << t / 3;
    // vbsp's plane normal of a clockwise triangle, (p0 - p1) x (p2 - p1), is the outward normal.
    EXPECT_GT(glm::dot(glm::cross(a.pos - b.pos, c.pos - b.pos), a.normal), 0) << "triangle " << t / 3;
  }
}

TEST(ObjModel, NormalsAreKeptAndTexturesStayUpright) {
  const ModelMesh mesh = LoadCrate();
  for (const ModelVertex& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1, 1e-6);
    // Outward on this cube: the normal points toward the face the vertex lies on.
    EXPECT_GT(glm::dot(v.normal, v.pos - glm::vec3(0, 0, 8)), 0);
    if (std::abs(v.normal.z) < 0.5f) {
      // Side faces: OBJ v = 1 at the top edge becomes D3D v = 0 (texture row 0 on top).
      EXPECT_FLOAT_EQ(v.uv.y, v.pos.z == 16 ? 0.0f : 1.0f) << v.pos.x << " " << v.pos.y << " " << v.pos.z;
    }
  }
}

TEST(ObjModel, LightingOriginIsTheBoundsCentreInWorldSpace) {
  const ModelMesh mesh = LoadCrate();
  PropInstance prop;
  prop.origin = {100, 50, 0};
  prop.angles = {90, 0, 0};  // pitched down: model up (Z) -> world +X
  prop.scale = 2;
  prop.model_to_world = ModelToWorld(prop.origin, prop.angles, prop.scale);
  ExpectNear(LightingOrigin(prop, mesh), {116, 50, 0});
  prop.model_to_world = ModelToWorld({0, 0, 0}, {0, 0, 0}, 1);
  ExpectNear(LightingOrigin(prop, mesh), {0, 0, 8});
}

TEST(ObjModel, PolygonsAreFannedFacesWithoutNormalsGetFlatOnesAndRelativeIndicesWork) {
  const TempDir dir("fan");
  // A pentagon in the z = 0 plane, counter-clockwise seen from +Z, with relative indices and no
  // normals or texture coordinates; no usemtl.
  const auto file = dir.Write("pentagon.obj", "v 0 0 0\nv 2 0 0\nv 3 2 0\nv 1 3 0\nv -1 2 0\nf -5 -4 -3 -2 -1\n");
  Diagnostics d;
  const auto mesh = LoadObjModel(file, d);
  ASSERT_TRUE(mesh) << d.ToString();
  EXPECT_FALSE(d.HasErrors());
  EXPECT_NE(d.ToString().find("no usemtl"), std::string::npos) << d.ToString();
  ASSERT_EQ(mesh->batches.size(), 1u);
  EXPECT_EQ(mesh->batches[0].material, "");
  EXPECT_EQ(mesh->indices.size(), 9u) << "3 triangles";
  for (const ModelVertex& v : mesh->vertices) {
    ExpectNear(glm::dvec3(v.normal), {0, 0, 1});
    EXPECT_EQ(v.uv, glm::vec2(0, 0));
  }
  for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
    const glm::vec3 a = mesh->vertices[mesh->indices[t]].pos, b = mesh->vertices[mesh->indices[t + 1]].pos,
                    c = mesh->vertices[mesh->indices[t + 2]].pos;
    EXPECT_LT(glm::cross(b - a, c - a).z, 0) << "clockwise seen from +Z";
  }
}

TEST(ObjModel, AnMtllibIsIgnoredAndUsemtlNamesTheVmt) {
  const TempDir dir("mtl");
  const auto file = dir.Write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Metal/Plate01\nf 1 2 3\n");
  Diagnostics d;
  const auto mesh = LoadObjModel(file, d);
  ASSERT_TRUE(mesh) << d.ToString();
  EXPECT_TRUE(d.Empty()) << d.ToString();
  ASSERT_EQ(mesh->batches.size(), 1u);
  EXPECT_EQ(mesh->batches[0].material, "Metal/Plate01");
}

struct BadObj {
  const char* name;
  std::string text;
  std::string expected;  // in the diagnostic, right after the file name
};

TEST(ObjModel, MalformedFilesAreErrorsNamingFileAndLine) {
  {
    Diagnostics d;
    const auto path = kGame / "models" / "malformed.obj";
    EXPECT_FALSE(LoadObjModel(path, d));
    EXPECT_NE(d.ToString().find(path.string() + ":7:0: error: face refers to vertex 5 but the file has 3"), std::string::npos) << d.ToString();
  }
  const TempDir dir("bad");
  const BadObj cases[] = {
      {"number", "v 0 0 0\nv 1 abc 0\n", ":2:0: error: v value 'abc' is not a finite number"},
      {"huge", "v 0 0 1e999\n", ":1:0: error: v value '1e999' is not a finite number"},
      {"count", "v 0 0\n", ":1:0: error: v line with 2 values (expected 3 to 7)"},
      {"normal", "v 0 0 0\nvn 0 1\n", ":2:0: error: vn line with 2 values (expected 3)"},
      {"twovertices", "v 0 0 0\nv 1 0 0\nf 1 2\n", ":3:0: error: face with 2 vertices"},
      {"zeroindex", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# comment\nf 0 1 2\n", ":6:0: error: tinyobjloader: Failed parse `f' line(e.g. zero value for face index. line 6.)"},
      {"normalindex", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", ":5:0: error: face refers to normal 2 but the file has 1"},
      {"texindex", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", ":4:0: error: face refers to texture coordinate 1 but the file has 0"},
      {"relative", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", ":3:0: error: face refers to a vertex before the first but the file has 2"},
      {"crlines", "v 0 0 0\r\nv 1 0 0\rv 0 1 0\r\nf 1 2 9\n", ":4:0: error: face refers to vertex 9"},
      {"empty", "", ": error: the model has no triangles"},
      {"degenerate", "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n", ": error: the model has no triangles"},
      {"nousemtlname", "usemtl\n", ":1:0: error: usemtl without a material name"},
  };
  for (const BadObj& c : cases) {
    const auto file = dir.Write(std::string(c.name) + ".obj", c.text);
    Diagnostics d;
    EXPECT_FALSE(LoadObjModel(file, d)) << c.name;
    EXPECT_NE(d.ToString().find(file.string() + c.expected), std::string::npos) << c.name << "\n" << d.ToString();
  }
  Diagnostics d;
  EXPECT_FALSE(LoadObjModel(dir.path() / "missing.obj", d));
  EXPECT_NE(d.ToString().find("missing.obj: error: cannot read the model"), std::string::npos) << d.ToString();
  Diagnostics d2;
  EXPECT_FALSE(LoadObjModel(dir.path(), d2)) << "a directory";
  EXPECT_TRUE(d2.HasErrors());
}

TEST(ObjModel, RandomTextNeverCrashes) {
  // Bytes an OBJ parser chokes on; under ASan this checks no read goes out of bounds.
  const TempDir dir("random");
  const std::string alphabet = "vftnu/ -0123456789.e\n\n\r\t#usemtl x";
  std::mt19937 random(6);
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int round = 0; round < 300; ++round) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n";
    for (int i = 0; i < 200; ++i) text += alphabet[pick(random)];
    if (round % 3 == 0) text += std::string(1, '\0') + "f 1 2 3\n";
    const auto file = dir.Write("r.obj", text);
    Diagnostics d;
    const auto mesh = LoadObjModel(file, d);
    if (mesh) {
      for (const std::uint32_t i : mesh->indices) ASSERT_LT(i, mesh->vertices.size());
      for (const ModelBatch& b : mesh->batches) ASSERT_LE(b.first_index + b.index_count, mesh->indices.size());
    } else {
      EXPECT_TRUE(d.HasErrors()) << "round " << round;
    }
  }
}

}  // namespace
}  // namespace p9

// ---- studio models and static props ------------------------------------------------------------

namespace p9 {
namespace {

// The block's three files under `dir` (loose, as a game folder holds them); `materials` adds its VMTs.
FileSystem BlockGame(const TempDir& dir, bool materials) {
  EXPECT_TRUE(test::WriteStudioFixtureFiles(dir.path(), test::kBlockModel, test::BlockFixture()));
  if (materials)
    for (const auto& [name, vmt] : test::BlockMaterials()) dir.Write(name, vmt);
  return Files({dir.path()});
}

TEST(StudioProps, StaticPropsTakeTheirLumpsPlacementSkinAndLightingOrigin) {
  const TempDir dir("static_props");
  const FileSystem files = BlockGame(dir, true);
  BspStaticProps lump;
  lump.models = {test::kBlockModel, "models/none.mdl", "models/x.smd"};
  BspStaticProp a;
  a.model = lump.models[0], a.origin = {1, 2, 3}, a.angles = {0, 90, 0}, a.skin = 1, a.uniform_scale = 2;
  a.flags = 0x2, a.lighting_origin = {7, 8, 9};
  BspStaticProp b = a;
  b.flags = 0, b.skin = 0, b.uniform_scale = 1;
  BspStaticProp missing = a, other = a;
  missing.model = lump.models[1], other.model = lump.models[2];
  lump.props = {a, missing, b, missing, other};
  Diagnostics d;
  const auto props = CollectStaticProps(lump, "m.bsp", files, d);
  ASSERT_EQ(props.size(), 2u) << d.ToString();
  EXPECT_EQ(props[0].static_prop, 0);
  EXPECT_EQ(props[1].static_prop, 2) << "indices stay the lump's (sp_2.vhv), past the props left out";
  EXPECT_EQ(props[0].classname, "static_prop");
  EXPECT_TRUE(props[0].is_static);
  EXPECT_EQ(props[0].skin, 1);
  ASSERT_TRUE(props[0].lighting_origin);
  ExpectNear(*props[0].lighting_origin, {7, 8, 9});
  EXPECT_FALSE(props[1].lighting_origin);
  // Yaw 90, scale 2: model +X -> +2Y.
  ExpectNear(Apply(props[0].model_to_world, {1, 0, 0}), {1, 4, 3});
  EXPECT_EQ(d.ErrorCount(), 0u) << d.ToString();
  ASSERT_EQ(d.All().size(), 2u) << d.ToString();
  EXPECT_NE(d.ToString().find("m.bsp: warning: static prop model 'models/none.mdl' (2 props) is not drawn: it is in no search path"),
            std::string::npos) << d.ToString();
  EXPECT_NE(d.ToString().find("'models/x.smd' (1 prop) is not drawn: it is neither an .mdl nor an .obj file"), std::string::npos) << d.ToString();
}

TEST(StudioProps, AModelsMaterialsComeFromItsCdmaterialsInOrder) {
  const TempDir dir("mdl_materials");
  const FileSystem files = BlockGame(dir, true);
  for (const int skin : {0, 1}) {
    Diagnostics d;
    const auto mesh = LoadMdlModel(files, test::kBlockModel, skin, d);
    ASSERT_TRUE(mesh) << d.ToString();
    EXPECT_TRUE(d.Empty()) << d.ToString();
    ASSERT_EQ(mesh->batches.size(), 1u);
    EXPECT_EQ(mesh->batches[0].material, skin == 0 ? "models/p9/block" : "models/p9/block_chrome") << "the second folder has it";
    EXPECT_EQ(mesh->indices.size(), 36u);
    ExpectNear(glm::dvec3(mesh->bounds_max), glm::dvec3(test::kBlockSize));
    for (const ModelVertex& v : mesh->vertices) EXPECT_GE(v.source_vertex, 0);
  }
}

TEST(StudioProps, AMissingMaterialIsOneWarningAndTheFirstCandidate) {
  const TempDir dir("mdl_no_materials");
  const FileSystem files = BlockGame(dir, false);
  Diagnostics d;
  const auto mesh = LoadMdlModel(files, test::kBlockModel, 0, d);
  ASSERT_TRUE(mesh) << d.ToString();
  ASSERT_EQ(d.All().size(), 1u) << d.ToString();
  EXPECT_NE(d.ToString().find("models/p9/block.mdl: warning: materials not found in any $cdmaterials folder (drawn as the error material): "
                              "'models/p9_missing/block'"),
            std::string::npos)
      << d.ToString();
  EXPECT_EQ(mesh->batches[0].material, "models/p9_missing/block");
}

TEST(StudioProps, AStaticPropsLightingOriginIsWhereItIsLit) {
  PropInstance prop;
  prop.model_to_world = ModelToWorld({100, 0, 0}, {0, 0, 0}, 1);
  ModelMesh mesh;
  mesh.bounds_max = {10, 10, 10};
  ExpectNear(LightingOrigin(prop, mesh), {105, 5, 5});
  prop.lighting_origin = glm::dvec3(-1, -2, -3);
  ExpectNear(LightingOrigin(prop, mesh), {-1, -2, -3});
}

}  // namespace
}  // namespace p9
