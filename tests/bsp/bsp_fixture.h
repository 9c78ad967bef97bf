// A compiled map made in the test, as VBSP and buildcubemaps would leave it: a 512 x 512 x 256 box
// room (six inward faces, the ceiling a power-2 displacement), one cubemap sample, a pakfile with
// the sample's baked cubemaps (LDR: VTF 7.2 BGR888 with the pre-7.5 sphere-map face; HDR: VTF
// 7.5 RGBA16161616F) and the floor's patched VMT with Mapbase's parallax keys (or the VDC's, in the
// base VMT, in a replace block, sheared: BspFixtureOptions), a static prop, and
// a game folder whose gameinfo.txt mounts a VPK holding the base materials.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "../filesystem/vpk_writer.h"
#include "../materialsystem/vtf_writer.h"
#include "bsp_lighting_fixture.h"
#include "bsp_studio_fixture.h"
#include "bspfile/bspfile.h"
#include "filesystem/zip.h"

namespace p9::test {

struct BspFixtureOptions {
  int version = 20;
  bool l4d2_header = false;
  bool lzma = false;          // compress the geometry lumps
  bool placeholder = false;   // black cubemaps: buildcubemaps never ran
  bool hdr = true;            // the pakfile has the .hdr.vtf
  std::string name = "p9_box";
  // What VRAD and the brush entities add (bsp_lighting_fixture.h). With lighting, the walls are
  // white, so a drawn wall pixel is its lightmap's value.
  FixtureLighting lighting = FixtureLighting::kNone;
  bool tree = false;          // nodes, leaves and (with lighting) their ambient samples
  bool brush_entity = false;  // a func_brush drawing model 1
  bool prop = false;          // a prop_dynamic with an OBJ cube at (100, 100, 32)
  bool spawn = false;         // an info_player_start, a sky_camera, and five of the game's six sky_day01_01 faces
  // The static props are three studio blocks (bsp_studio_fixture.h, in the pakfile): 0 turned by yaw,
  // lit by its sp_hdr_0.vhv (sp_0.vhv black); 1 by pitch, skin 1 (chrome); 2 by roll, its lighting
  // origin given. Otherwise two props of a model the game does not have.
  bool studio = false;
  // The floor's parallax keys (FixtureFloorPatch / FixtureFloorBase):
  std::string parallax_switch = "1";  // "$envmapparallax"'s value (Mapbase); "" writes none (the VDC convention)
  bool replace = false;               // stock VBSP's "replace" block; the base VMT then sets every key replaced
  bool keys_in_base = false;          // the parallax keys in the included base VMT; the patch inserts $envmap only
  bool sheared_rows = false;          // row 1 leans towards row 2 (kFixtureShearedRow1)
};

inline constexpr int kFixtureCubemapPixels = 16;  // dcubemapsample_t size 5

// The floor's OBB rows: the room's world box onto [0,1]^3, as Mapbase's VBSP writes them.
inline constexpr const char* kFixtureObbRows[3] = {"[0.001953125 0 0 0.5]", "[0 0.001953125 0 0.5]", "[0 0 0.00390625 0]"};
inline constexpr const char* kFixtureEnvmapOrigin = "[0 0 64]";
// Row 1 with half of row 2's direction added: 26.6 degrees off square with row 2 (cosine 0.447).
inline constexpr const char* kFixtureShearedRow1 = "[0.001953125 0.0009765625 0 0.5]";
// LDR and HDR cubemaps get different colours, so a render shows which one it sampled.
inline constexpr float kFixtureLdrColour[3] = {0.25f, 0.5f, 0.75f};
inline constexpr float kFixtureHdrColour[3] = {2.0f, 1.0f, 0.5f};

inline std::vector<std::byte> ToBytes(const std::string& s) {
  std::vector<std::byte> out(s.size());
  std::memcpy(out.data(), s.data(), s.size());
  return out;
}

// A cube VTF of kFixtureCubemapPixels faces of one colour (black for placeholders).
inline std::vector<std::byte> CubemapVtf(bool hdr, bool black) {
  const int n = kFixtureCubemapPixels;
  VtfSpec spec;
  spec.minor = hdr ? 5 : 2;
  spec.width = spec.height = n;
  spec.flags = 0x4000 | 0x4 | 0x8;  // TEXTUREFLAGS_ENVMAP | CLAMPS | CLAMPT
  spec.format = hdr ? VtfImageFormat::kRGBA16161616F : VtfImageFormat::kBGR888;
  const int faces = hdr ? 6 : 7;  // 7.1-7.4 cubemaps carry a 7th, sphere-map face
  Bytes b;
  const float* colour = hdr ? kFixtureHdrColour : kFixtureLdrColour;
  for (int f = 0; f < faces; ++f)
    for (int i = 0; i < n * n; ++i) {
      if (hdr) {
        for (int c = 0; c < 4; ++c) {
          const float v = black ? 0.0f : (c < 3 ? colour[c] : 1.0f);
          // float -> IEEE half for the values used here (exact in half precision)
          std::uint32_t bits;
          std::memcpy(&bits, &v, 4);
          const std::uint32_t sign = (bits >> 16) & 0x8000u;
          const int exp = static_cast<int>((bits >> 23) & 0xFF) - 127 + 15;
          const std::uint32_t half = v == 0.0f ? 0u : sign | (static_cast<std::uint32_t>(exp) << 10) | ((bits >> 13) & 0x3FFu);
          b.U16(half);
        }
      } else {
        for (int c : {2, 1, 0}) b.U8(black ? 0u : static_cast<std::uint32_t>(colour[c] * 255.0f + 0.5f));
      }
    }
  return WriteVtf(spec, b.data);
}

// A 16-unit cube standing on its origin (Source model space, faces counter-clockwise from outside,
// as OBJ writes them), its material p9/cube.
inline constexpr const char* kFixtureCubeObj =
    "v -8 -8 0\nv 8 -8 0\nv 8 8 0\nv -8 8 0\nv -8 -8 16\nv 8 -8 16\nv 8 8 16\nv -8 8 16\nvt 0 0\n"
    "vn 0 0 1\nvn 0 0 -1\nvn 1 0 0\nvn -1 0 0\nvn 0 1 0\nvn 0 -1 0\nusemtl p9/cube\n"
    "f 5/1/1 6/1/1 7/1/1 8/1/1\nf 1/1/2 4/1/2 3/1/2 2/1/2\nf 2/1/3 3/1/3 7/1/3 6/1/3\nf 1/1/4 5/1/4 8/1/4 4/1/4\n"
    "f 3/1/5 4/1/5 8/1/5 7/1/5\nf 1/1/6 2/1/6 6/1/6 5/1/6\n";

struct BspFixture {
  std::filesystem::path bsp;
  std::filesystem::path game;  // holds gameinfo.txt and base_dir.vpk
  std::string floor_material;  // the floor's patched material
  std::string cubemap;         // "maps/<name>/c0_0_64"
};

// The parallax keys as the options write them: the VDC's VBSP spells them "$envMapParallaxOBB1"
// and writes no "$envMapParallax"; Mapbase's adds "$envMapParallax" "1" (utils/vbsp/cubemap.cpp).
inline std::string FixtureParallaxKeys(const BspFixtureOptions& o, const std::string& indent) {
  std::string t;
  if (!o.parallax_switch.empty()) t += indent + "\"$envmapparallax\"\t\t\"" + o.parallax_switch + "\"\r\n";
  const std::string spelling = o.parallax_switch.empty() ? "$envMapParallaxOBB" : "$envmapparallaxobb";
  for (int i = 0; i < 3; ++i)
    t += indent + "\"" + spelling + std::to_string(i + 1) + "\"\t\t\"" + (i == 0 && o.sheared_rows ? kFixtureShearedRow1 : kFixtureObbRows[i]) + "\"\r\n";
  t += indent + "\"" + (o.parallax_switch.empty() ? "$envMapOrigin" : "$envmaporigin") + "\"\t\t\"" + kFixtureEnvmapOrigin + "\"\r\n";
  return t;
}

inline std::string FixtureFloorPatch(const BspFixtureOptions& o) {
  std::string t = "\"patch\"\r\n{\r\n\t\"include\"\t\t\"materials/dev/p9_floor.vmt\"\r\n\t\"" + std::string(o.replace ? "replace" : "insert") +
                  "\"\r\n\t{\r\n";
  t += "\t\t\"$envmap\"\t\t\"maps/" + o.name + "/c0_0_64\"\r\n";
  if (!o.keys_in_base) t += FixtureParallaxKeys(o, "\t\t");
  return t + "\t}\r\n}\r\n";
}

// The base material the patch includes (in the game's VPK): a replace patch changes only keys it
// sets, so it then sets them all (placeholder values VBSP replaces); keys_in_base gives it the real ones.
inline std::string FixtureFloorBase(const BspFixtureOptions& o) {
  std::string t = "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_grey\"\n\t\"$envmaptint\" \"[1 1 1]\"\n";
  if (o.replace) {
    t += "\t\"$envmap\" \"env_cubemap\"\n";
    if (!o.parallax_switch.empty()) t += "\t\"$envmapparallax\" \"0\"\n";
    for (int i = 0; i < 3; ++i) t += "\t\"$envmapparallaxobb" + std::to_string(i + 1) + "\" \"[0 0 0 0]\"\n";
    t += "\t\"$envmaporigin\" \"[0 0 0]\"\n";
  }
  if (o.keys_in_base) t += FixtureParallaxKeys(o, "\t");
  return t + "}\n";
}

// The room's faces, planes, edges and texinfo; the ceiling is a displacement bulging 16 units down.
inline void AddRoom(BspFile& f, const std::string& floor_material) {
  const float h = 256.0f;
  struct Quad {
    glm::vec3 normal;
    std::array<glm::vec3, 4> corners;
    std::string material;
  };
  const std::vector<Quad> quads = {
      {{0, 0, 1}, {{{-256, 256, 0}, {256, 256, 0}, {256, -256, 0}, {-256, -256, 0}}}, floor_material},
      {{0, 0, -1}, {{{-256, -256, h}, {256, -256, h}, {256, 256, h}, {-256, 256, h}}}, "dev/p9_wall"},
      {{1, 0, 0}, {{{-256, -256, h}, {-256, 256, h}, {-256, 256, 0}, {-256, -256, 0}}}, "dev/p9_wall"},
      {{-1, 0, 0}, {{{256, 256, h}, {256, -256, h}, {256, -256, 0}, {256, 256, 0}}}, "dev/p9_wall"},
      {{0, 1, 0}, {{{256, -256, h}, {-256, -256, h}, {-256, -256, 0}, {256, -256, 0}}}, "dev/p9_wall"},
      {{0, -1, 0}, {{{-256, 256, h}, {256, 256, h}, {256, 256, 0}, {-256, 256, 0}}}, "dev/p9_wall"},
  };
  f.edges.push_back({});  // edge 0 is never used (a surfedge's sign needs a non-zero index)
  for (const Quad& q : quads) {
    BspPlane plane{q.normal, glm::dot(q.normal, q.corners[0]), 0};
    f.planes.push_back(plane);
    BspTexdata td;
    td.material = q.material;
    td.width = td.height = 64;
    td.view_width = td.view_height = 64;
    f.texdata.push_back(td);
    BspTexinfo ti;
    const glm::vec3 s = std::abs(q.normal.z) > 0.5f ? glm::vec3(1, 0, 0) : std::abs(q.normal.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t = std::abs(q.normal.z) > 0.5f ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, -1);
    ti.texture_vecs = {glm::vec4(s, 0.0f), glm::vec4(t, 0.0f)};
    ti.lightmap_vecs = {glm::vec4(s / 16.0f, 0.0f), glm::vec4(t / 16.0f, 0.0f)};
    ti.texdata = static_cast<std::int32_t>(f.texdata.size() - 1);
    f.texinfo.push_back(ti);
    BspFace face;
    face.planenum = static_cast<std::uint16_t>(f.planes.size() - 1);
    face.firstedge = static_cast<std::int32_t>(f.surfedges.size());
    face.numedges = 4;
    face.texinfo = static_cast<std::int16_t>(f.texinfo.size() - 1);
    const auto base = static_cast<std::uint16_t>(f.vertexes.size());
    for (int i = 0; i < 4; ++i) f.vertexes.push_back(q.corners[static_cast<std::size_t>(i)]);
    for (int i = 0; i < 4; ++i) {
      f.edges.push_back({{static_cast<std::uint16_t>(base + i), static_cast<std::uint16_t>(base + (i + 1) % 4)}});
      f.surfedges.push_back(static_cast<std::int32_t>(f.edges.size() - 1));
    }
    f.faces.push_back(face);
  }
  // The ceiling (face 1) as a power-2 displacement, every vertex pushed down along -z.
  BspDispInfo disp;
  disp.start_position = {-256, -256, h};
  disp.power = 2;
  disp.map_face = 1;
  f.faces[1].dispinfo = 0;
  f.dispinfo.push_back(disp);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) f.disp_verts.push_back({{0, 0, -1}, (r == 2 && c == 2) ? 16.0f : 0.0f, 0.0f});
  f.disp_tris.resize(32);
}

inline BspFixture WriteBspFixture(const std::filesystem::path& dir, const BspFixtureOptions& o = {}) {
  std::filesystem::create_directories(dir);
  BspFixture out{dir / (o.name + ".bsp"), dir / "game", "maps/" + o.name + "/dev/p9_floor_0_0_64", "maps/" + o.name + "/c0_0_64"};
  BspFile f;
  f.version = o.version;
  f.map_revision = 7;
  f.entities.push_back({{{"classname", "worldspawn"}, {"skyname", "sky_day01_01"}, {"hammerid", "1"}}});
  f.entities.push_back({{{"classname", "light"}, {"origin", "0 0 200"}, {"_light", "255 255 255 200"}, {"hammerid", "2"}}});
  f.entities.push_back({{{"classname", "info_target"}, {"targetname", "view_main"}, {"origin", "-200 -200 160"},
                         {"angles", "30 45 0"}, {"hammerid", "3"}}});
  AddRoom(f, out.floor_material);
  AddFixtureLightmaps(f, o.lighting);
  if (o.tree) AddFixtureTree(f, o.lighting);
  if (o.brush_entity) AddFixtureBrushEntity(f);
  if (o.prop)
    f.entities.push_back({{{"classname", "prop_dynamic"}, {"model", "models/p9/cube.obj"}, {"targetname", "p9_cube"}, {"origin", "100 100 24"},
                           {"hammerid", "41"}}});
  if (o.spawn) {
    f.entities.push_back({{{"classname", "info_player_start"}, {"origin", "0 -100 0"}, {"angles", "0 90 0"}, {"hammerid", "42"}}});
    f.entities.push_back({{{"classname", "sky_camera"}, {"origin", "0 0 200"}, {"scale", "16"}, {"hammerid", "43"}}});
  }
  f.entities.push_back({{{"classname", "info_target"}, {"targetname", "view_bumped"}, {"origin", "200 0 128"}, {"angles", "0 180 0"}, {"hammerid", "4"}}});
  f.entities.push_back({{{"classname", "info_target"}, {"targetname", "view_up"}, {"origin", "0 0 64"}, {"angles", "-89 0 0"}, {"hammerid", "5"}}});
  BuildTexdataStrings(f);
  f.cubemaps.push_back({{0, 0, 64}, 5});
  f.static_props.version = 10;
  f.static_props.models = {o.studio ? kBlockModel : "models/props_junk/wood_crate001a.mdl"};
  BspStaticProp prop;
  prop.origin = {100, 100, 0};
  prop.model = f.static_props.models[0];
  f.static_props.props = {prop, prop};
  f.static_props.props[1].origin = {-100, 100, 0};
  if (o.studio) {
    // A camera looking at each block from 60, 60 units back and 40 up (pitch atan(40 / 84.85)).
    const std::array<glm::vec3, 3> centres{{{92, 116, 4}, {-96, 108, 24}, {116, -104, 8}}};
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const glm::vec3 at = centres[i] + glm::vec3(-60, -60, 40);
      f.entities.push_back({{{"classname", "info_target"}, {"targetname", "view_prop" + std::to_string(i)},
                             {"origin", std::to_string(at.x) + " " + std::to_string(at.y) + " " + std::to_string(at.z)},
                             {"angles", "25.2394 45 0"}, {"hammerid", std::to_string(50 + i)}}});
    }
    f.static_props.props[0].angles = {0, 90, 0};
    f.static_props.props[1].origin = {-100, 100, 40}, f.static_props.props[1].angles = {90, 0, 0}, f.static_props.props[1].skin = 1;
    f.static_props.props.push_back(prop);
    f.static_props.props[2].origin = {100, -100, 0}, f.static_props.props[2].angles = {0, 0, 90};
    f.static_props.props[2].flags = 0x2, f.static_props.props[2].lighting_origin = {-200, -200, 100};  // STATIC_PROP_USE_LIGHTING_ORIGIN
  }

  const std::string patch = FixtureFloorPatch(o);
  const std::vector<std::byte> ldr = CubemapVtf(false, o.placeholder), hdr = CubemapVtf(true, o.placeholder), vmt = ToBytes(patch);
  std::vector<ZipInput> pak = {{"materials/maps/" + o.name + "/c0_0_64.vtf", ldr}, {"materials/" + out.floor_material + ".vmt", vmt}};
  if (o.hdr) pak.push_back({"materials/maps/" + o.name + "/c0_0_64.hdr.vtf", hdr});
  const StudioFixture block = BlockFixture();
  const std::vector<std::byte> vhv = BlockVhv(), black_vhv = [&] {
    std::vector<std::byte> b = vhv;
    for (std::size_t i = 512; i + 3 < b.size(); i += 4) b[i] = b[i + 1] = b[i + 2] = std::byte{0};
    return b;
  }();
  if (o.studio) {
    for (const StudioFixtureFile& file : StudioFixtureFiles(kBlockModel, block)) pak.push_back({file.name, *file.bytes});
    pak.push_back({"sp_hdr_0.vhv", vhv});
    pak.push_back({"sp_0.vhv", black_vhv});
  }
  if (const std::string e = BuildZip(pak, ZipCompression::kStore, f.pakfile); !e.empty()) throw std::runtime_error(e);

  BspWriteOptions w;
  w.version = o.version;
  w.l4d2_header = o.l4d2_header;
  if (o.lzma) w.compress = {kLumpEntities, kLumpPlanes, kLumpVertexes, kLumpFaces, kLumpEdges, kLumpSurfedges, kLumpTexinfo};
  const std::vector<std::byte> bytes = WriteBsp(f, w);
  std::ofstream(out.bsp, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));

  // The game: gameinfo.txt mounting base_dir.vpk with the base materials and their texture.
  std::filesystem::create_directories(out.game);
  std::ofstream(out.game / "gameinfo.txt") << "\"GameInfo\"\n{\n\tgame \"p9 fixture\"\n\tFileSystem\n\t{\n\t\tSearchPaths\n\t\t{\n"
                                              "\t\t\tgame\t|gameinfo_path|base.vpk\n\t\t\tgame\t|gameinfo_path|.\n\t\t}\n\t}\n}\n";
  VtfSpec grey;
  grey.format = VtfImageFormat::kRGBA8888;
  Bytes texels;
  for (int i = 0; i < 16; ++i) texels.U8(128), texels.U8(128), texels.U8(128), texels.U8(255);
  const std::vector<std::byte> grey_vtf = WriteVtf(grey, texels.data);
  Bytes white;
  for (int i = 0; i < 64; ++i) white.U8(255);
  const std::vector<std::byte> white_vtf = WriteVtf(grey, white.data);
  const std::string wall_texture = o.lighting != FixtureLighting::kNone ? "dev/p9_white" : "dev/p9_grey";
  WriteVpk(out.game / "base_dir.vpk", 2,
           {{"materials/dev/p9_floor.vmt", FixtureFloorBase(o)},
            {"materials/dev/p9_wall.vmt", "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"" + wall_texture + "\"\n}\n"},
            {"materials/dev/p9_grey.vtf", std::string(reinterpret_cast<const char*>(grey_vtf.data()), grey_vtf.size())},
            {"materials/dev/p9_white.vtf", std::string(reinterpret_cast<const char*>(white_vtf.data()), white_vtf.size())},
            {"materials/p9/cube.vmt", "\"VertexLitGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_white\"\n}\n"},
            {BlockMaterials()[0].first, BlockMaterials()[0].second},
            {BlockMaterials()[1].first, BlockMaterials()[1].second}});
  // Five of the six sky faces (all but "dn"), loose, so a count shows.
  if (o.spawn)
    for (const char* suffix : {"rt", "lf", "bk", "ft", "up"}) {
      std::filesystem::create_directories(out.game / "materials" / "skybox");
      std::ofstream(out.game / "materials" / "skybox" / (std::string("sky_day01_01") + suffix + ".vmt"))
          << "\"Sky\"\n{\n\t\"$basetexture\" \"dev/p9_white\"\n}\n";
    }
  // OBJ models are found as loose files under the game folders (engine/props.h).
  std::filesystem::create_directories(out.game / "models" / "p9");
  std::ofstream(out.game / "models" / "p9" / "cube.obj") << kFixtureCubeObj;
  return out;
}

}  // namespace p9::test
