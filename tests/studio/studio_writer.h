// Writes .mdl/.vvd/.dx90.vtx triples as studiomdl lays them out (Source: public/studio.h,
// public/optimize.h; studiomdl's write.cpp and optimize.cpp): structures 4-byte aligned, names
// at relative offsets (the pszName() pattern) in one string table at the end of the .mdl, the
// .vvd's vertices 16-byte aligned after its fixup table, the .vtx packed. The tests know every
// vertex and triangle they describe. Triangles are given as studiomdl stores them: clockwise seen
// from the front (docs/studio.md, "Winding").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace p9::test {

struct StudioFixtureVertex {
  glm::vec3 pos{0}, normal{0, 0, 1};
  glm::vec2 uv{0};
  std::array<float, 3> weights{1, 0, 0};
  std::array<std::uint8_t, 3> bones{0, 0, 0};
  int num_bones = 1;
  glm::vec4 tangent{1, 0, 0, 1};
};

struct StudioFixtureMesh {
  int material = 0;  // skin reference
  std::vector<StudioFixtureVertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // mesh vertex numbers, clockwise from the front
};

struct StudioFixtureModel {
  std::string name;
  std::vector<StudioFixtureMesh> meshes;
};

struct StudioFixtureBodyPart {
  std::string name;
  std::vector<StudioFixtureModel> models;
};

struct StudioFixtureBone {
  std::string name;
  int parent = -1;
  glm::vec3 pos{0};
  glm::quat quat{1, 0, 0, 0};
  // matrix3x4_t rows; nothing: the inverse of the bone's rest bone-to-model, as studiomdl writes.
  std::optional<std::array<float, 12>> pose_to_bone;
};

struct StudioFixtureDesc {
  std::string name = "test/cube.mdl";
  int version = 48;
  std::int32_t checksum = 0x1234ABCD;
  std::int32_t flags = 0;
  glm::vec3 eye_position{0}, illum_position{0}, hull_min{0}, hull_max{0}, view_min{0}, view_max{0};
  std::vector<StudioFixtureBone> bones{StudioFixtureBone{"root", -1, glm::vec3(0), glm::quat(1, 0, 0, 0), std::nullopt}};
  std::vector<std::string> textures{"cube"};
  std::vector<std::string> cdmaterials{"models/test/"};
  std::vector<std::vector<int>> skins;  // family x skin reference; empty: one family, reference i -> texture i
  std::vector<StudioFixtureBodyPart> bodyparts;
  bool tangents = true;
  // The .vvd stores its vertices as two runs in swapped order with a two-entry fixup table
  // ({lod 0: the second run}, {lod 1: the first run}) that puts them back for LOD 0.
  bool lod_fixups = false;
  int num_lods = 1;  // the .vtx LODs (each a copy of LOD 0) and the .vvd's numLODs
  // Each strip group's triangles split into this many triangle-list strips.
  int strips_per_group = 1;
  // The later branches' .vtx records: strip groups and strips with numTopologyIndices and
  // topologyOffset appended (33 and 35 bytes), both zero.
  bool vtx_topology = false;
};

// Where the tests' corruptions go (byte offsets into the files).
struct StudioFixtureLayout {
  std::size_t mdl_bones = 0, mdl_textures = 0, mdl_skins = 0, mdl_bodyparts = 0, mdl_first_model = 0, mdl_first_mesh = 0,
              mdl_strings = 0;
  std::size_t vvd_fixups = 0, vvd_vertices = 0, vvd_tangents = 0;
  // The first strip group (body part 0, model 0, LOD 0, mesh 0), its vertices and its indices.
  std::size_t vtx_bodyparts = 0, vtx_first_strip_group = 0, vtx_first_vertices = 0, vtx_first_indices = 0, vtx_first_strip = 0;
};

struct StudioFixture {
  std::vector<std::byte> mdl, vvd, vtx;
  StudioFixtureLayout layout;
};

StudioFixture WriteStudioModel(const StudioFixtureDesc& desc);

// The three files' names for a model at `mdl_path` ("models/x.mdl" -> models/x.mdl, models/x.vvd,
// models/x.dx90.vtx) with their bytes, for a pakfile (filesystem's ZipInput takes name + bytes) or
// a game folder.
struct StudioFixtureFile {
  std::string name;
  const std::vector<std::byte>* bytes = nullptr;
};
std::vector<StudioFixtureFile> StudioFixtureFiles(const std::string& mdl_path, const StudioFixture& fixture);
// Writes them under `folder` (creating folders); false when a file cannot be written.
[[nodiscard]] bool WriteStudioFixtureFiles(const std::filesystem::path& folder, const std::string& mdl_path, const StudioFixture& fixture);

// A cube of half-size `half` about the origin: 6 faces of 4 vertices (outward normals, uvs 0..1)
// and 2 triangles each, one mesh, one body part "body", one root bone.
StudioFixtureMesh CubeMesh(float half, int material = 0, glm::vec3 center = glm::vec3(0));
StudioFixtureDesc CubeModelDesc(float half = 16.0f);
StudioFixture WriteCubeModel(float half = 16.0f);
// Two body parts ("body": the cube, material 0; "hat": a cube of half 4 at (0,0,24), material 1;
// the hat's second model "none" is empty) and two skin families: family 0 textures {0,1},
// family 1 textures {2,1}. Textures "cube", "hat", "cube_red".
StudioFixtureDesc TwoBodyPartsDesc();
// Two bones: "root" at rest rotated 90 degrees about Z, "arm" its child at (10,0,0) rotated 90
// degrees about Y, with poseToBone of the bind pose (root: identity, arm: translate(-10,0,0)) so
// that the rest pose moves the vertices (the hand-computed positions are in the tests). Two
// triangles: vertices (12,0,0) on arm, (0,2,0) on root, (10,0,5) 0.75 arm + 0.25 root, ...
StudioFixtureDesc TwoBoneDesc();

}  // namespace p9::test
