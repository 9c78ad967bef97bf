// VRAD's static prop lighting files (sp_N.vhv): the header and mesh records as
// materialsystem/hardwareverts.h lays them out, the byte decoding against the encode VRAD applies
// (mathlib's lineartovertex: min(1, 0.5 x^(1/2.2))), and the walk that puts each colour back on
// its .vvd vertex as vrad/vradstaticprops.cpp wrote it. The bytes are written here, by hand.
#include "engine/staticproplight.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "studio/studiomodel.h"

namespace p9 {
namespace {

struct VhvSpec {
  int version = 2;
  std::uint32_t checksum = 77, flags = 4, size = 4;
  std::vector<std::pair<std::uint32_t, std::vector<std::array<std::uint8_t, 4>>>> meshes;  // lod, b g r a
  std::int64_t vertexes = -1;  // -1: the meshes' sum
};

void Put(std::vector<std::byte>& out, std::size_t at, std::uint32_t v) {
  if (out.size() < at + 4) out.resize(at + 4);
  for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFF);
}

// As SerializeLighting writes it: the colours start on the 512-byte boundary after the headers.
std::vector<std::byte> WriteVhv(const VhvSpec& s) {
  std::vector<std::byte> out(40 + 28 * s.meshes.size());
  std::uint32_t total = 0;
  for (const auto& m : s.meshes) total += static_cast<std::uint32_t>(m.second.size());
  Put(out, 0, static_cast<std::uint32_t>(s.version));
  Put(out, 4, s.checksum);
  Put(out, 8, s.flags);
  Put(out, 12, s.size);
  Put(out, 16, s.vertexes < 0 ? total : static_cast<std::uint32_t>(s.vertexes));
  Put(out, 20, static_cast<std::uint32_t>(s.meshes.size()));
  std::size_t data = 512;
  for (std::size_t m = 0; m < s.meshes.size(); ++m) {
    Put(out, 40 + 28 * m, s.meshes[m].first);
    Put(out, 44 + 28 * m, static_cast<std::uint32_t>(s.meshes[m].second.size()));
    Put(out, 48 + 28 * m, static_cast<std::uint32_t>(data));
    out.resize(std::max(out.size(), data));
    for (const auto& c : s.meshes[m].second) {
      for (std::uint8_t byte : c) out.push_back(static_cast<std::byte>(byte));
      data += 4;
    }
  }
  out.resize((out.size() + 511) / 512 * 512);
  return out;
}

// A model of one body part with two models (the second body group's lit too, as VRAD lights every
// model), two LODs, the first model with two meshes; vertex ids chosen out of order.
StudioModelData TwoModels() {
  StudioModelData m;
  m.mdl_path = "models/p9/lit.mdl";
  m.mdl.checksum = 77;
  StudioBodyPart part;
  part.models.resize(2);
  part.models[0].vertex_index = 0, part.models[0].num_vertices = 5;
  part.models[0].meshes = {{0, 3, 0}, {0, 2, 3}};  // material, count, offset
  part.models[1].vertex_index = 5, part.models[1].num_vertices = 2;
  part.models[1].meshes = {{0, 2, 0}};
  m.mdl.bodyparts = {part};
  m.vvd.vertices.resize(7);
  auto group = [](std::vector<int> ids) {
    VtxStripGroup g;
    for (int id : ids) g.vertices.push_back({{}, 1, id, {}});
    return g;
  };
  VtxBodyPart vtx;
  vtx.models.resize(2);
  for (int lod = 0; lod < 2; ++lod) {
    VtxModelLod a;
    a.meshes.resize(2);
    a.meshes[0].strip_groups = {group({2, 0, 1})};
    a.meshes[1].strip_groups = {group({1, 0})};
    vtx.models[0].lods.push_back(a);
    VtxModelLod b;
    b.meshes.resize(1);
    b.meshes[0].strip_groups = {group(lod == 0 ? std::vector<int>{0, 1} : std::vector<int>{1})};
    vtx.models[1].lods.push_back(b);
  }
  m.vtx.bodyparts = {vtx};
  m.vtx.num_lods = 2;
  return m;
}

std::array<std::uint8_t, 4> Bgra(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return {b, g, r, 255}; }

// VRAD's meshes for TwoModels, in its order: model 0 LOD 0 (mesh 0, mesh 1), model 0 LOD 1, then
// model 1 LOD 0, LOD 1. Vertex k of a strip group gets red = 10 * (its .vvd vertex) + 1.
VhvSpec TwoModelsVhv() {
  VhvSpec s;
  auto colours = [](std::vector<int> vvd) {
    std::vector<std::array<std::uint8_t, 4>> out;
    for (int v : vvd) out.push_back(Bgra(static_cast<std::uint8_t>(10 * v + 1), 20, 30));
    return out;
  };
  s.meshes = {{0, colours({2, 0, 1})}, {0, colours({4, 3})}, {1, colours({2, 0, 1})}, {1, colours({4, 3})}, {0, colours({5, 6})}, {1, colours({6})}};
  return s;
}

TEST(StaticPropLight, BytesDecodeAsTheVertexShaderReadsThem) {
  // The encode VRAD applies, then the decode: the light comes back within a byte's step.
  for (const double linear : {0.0, 0.01, 0.2, 1.0, 2.5, 4.0}) {
    const double stored = std::min(1.0, 0.5 * std::pow(linear, 1 / 2.2));
    const auto byte = static_cast<std::uint8_t>(std::lround(stored * 255));
    const double step = std::pow(2.0 * (byte + 1) / 255.0, 2.2) - std::pow(2.0 * byte / 255.0, 2.2);
    EXPECT_NEAR(VhvByteToLinear(byte), linear, step) << linear;
  }
  EXPECT_FLOAT_EQ(VhvByteToLinear(0), 0.0f);
  EXPECT_NEAR(VhvByteToLinear(255), std::pow(2.0, 2.2), 1e-5) << "a full byte is 2^2.2, the overbright range";
}

TEST(StaticPropLight, TheHeaderAndMeshesAreReadAsWritten) {
  Diagnostics d;
  const auto vhv = ReadVhv(WriteVhv(TwoModelsVhv()), "sp_0.vhv", d);
  ASSERT_TRUE(vhv) << d.ToString();
  EXPECT_EQ(vhv->version, 2);
  EXPECT_EQ(vhv->checksum, 77u);
  ASSERT_EQ(vhv->meshes.size(), 6u);
  EXPECT_EQ(vhv->meshes[2].lod, 1u);
  ASSERT_EQ(vhv->meshes[1].light.size(), 2u);
  EXPECT_FLOAT_EQ(vhv->meshes[1].light[0].r, VhvByteToLinear(41)) << "b, g, r order: red is the third byte";
  EXPECT_FLOAT_EQ(vhv->meshes[1].light[0].g, VhvByteToLinear(20));
  EXPECT_FLOAT_EQ(vhv->meshes[1].light[0].b, VhvByteToLinear(30));
}

TEST(StaticPropLight, EachVvdVertexGetsTheColourVradWroteForIt) {
  Diagnostics d;
  const auto vhv = ReadVhv(WriteVhv(TwoModelsVhv()), "sp_0.vhv", d);
  ASSERT_TRUE(vhv) << d.ToString();
  const auto light = VhvVertexLight(*vhv, TwoModels(), "sp_0.vhv", d);
  ASSERT_TRUE(light) << d.ToString();
  ASSERT_EQ(light->size(), 7u);
  for (int v = 0; v < 7; ++v) EXPECT_FLOAT_EQ((*light)[static_cast<std::size_t>(v)].r, VhvByteToLinear(static_cast<std::uint8_t>(10 * v + 1))) << v;
  EXPECT_TRUE(d.Empty()) << d.ToString();
}

TEST(StaticPropLight, AFileThatDoesNotFitTheModelIsAWarning) {
  struct Case {
    const char* what;
    std::function<void(VhvSpec&)> change;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"checksum", [](VhvSpec& s) { s.checksum = 78; }, "checksum 78, the model's is 77"},
      {"one mesh short", [](VhvSpec& s) { s.meshes.pop_back(); }, "the model needs more at body part 0, model 1, LOD 1"},
      {"a mesh too many", [](VhvSpec& s) { s.meshes.push_back({1, {}}); }, "it has 7 meshes, the model 6"},
      {"a vertex short", [](VhvSpec& s) { s.meshes[1].second.pop_back(); }, "mesh 1 is LOD 0 with 1 colours; body part 0, model 0, LOD 0, mesh 1 has 2"},
      {"LOD swapped", [](VhvSpec& s) { std::swap(s.meshes[0].first, s.meshes[2].first); }, "mesh 0 is LOD 1"},
  };
  for (const Case& c : cases) {
    VhvSpec spec = TwoModelsVhv();
    c.change(spec);
    Diagnostics d;
    const auto vhv = ReadVhv(WriteVhv(spec), "sp_3.vhv", d);
    ASSERT_TRUE(vhv) << c.what << d.ToString();
    EXPECT_FALSE(VhvVertexLight(*vhv, TwoModels(), "sp_3.vhv", d)) << c.what;
    EXPECT_FALSE(d.HasErrors()) << c.what;
    EXPECT_NE(d.ToString().find(c.message), std::string::npos) << c.what << "\n" << d.ToString();
    EXPECT_NE(d.ToString().find("sp_3.vhv: warning: does not fit 'models/p9/lit.mdl'"), std::string::npos) << d.ToString();
  }
}

TEST(StaticPropLight, MalformedFilesAreLocatedErrors) {
  struct Case {
    const char* what;
    std::function<void(std::vector<std::byte>&)> change;
    const char* message;
  };
  auto set = [](std::size_t at, std::uint32_t v) { return [at, v](std::vector<std::byte>& b) { Put(b, at, v); }; };
  const std::vector<Case> cases = {
      {"short", [](std::vector<std::byte>& b) { b.resize(39); }, "the file is 39 bytes, shorter than its 40-byte header"},
      {"version", set(0, 3), "FileHeader_t: version 3 (only version 2 is known)"},
      {"vertex size", set(12, 8), "FileHeader_t: vertex size 8 with flags 4"},
      {"no colour flag", set(8, 2), "FileHeader_t: vertex size 4 with flags 2"},
      {"mesh count", set(20, 1000), "FileHeader_t: 1000 meshes do not fit"},
      {"negative mesh count", set(20, 0xFFFFFFFF), "FileHeader_t: -1 meshes do not fit"},
      {"offset past the end", set(48, 1u << 30), "MeshHeader_t 0: 3 colours at offset 1073741824 run past the end"},
      {"count past the end", set(44, 1u << 28), "MeshHeader_t 0: 268435456 colours at offset 512"},
      {"total", set(16, 99), "FileHeader_t: 99 vertexes, but its meshes hold 13"},
  };
  for (const Case& c : cases) {
    std::vector<std::byte> bytes = WriteVhv(TwoModelsVhv());
    c.change(bytes);
    Diagnostics d;
    EXPECT_FALSE(ReadVhv(bytes, "maps/x.bsp pakfile: sp_hdr_2.vhv", d)) << c.what;
    EXPECT_NE(d.ToString().find(std::string("maps/x.bsp pakfile: sp_hdr_2.vhv: error: ") + c.message), std::string::npos) << c.what << "\n" << d.ToString();
  }
}

}  // namespace
}  // namespace p9
