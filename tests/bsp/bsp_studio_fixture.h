// Studio models for the map fixtures: an asymmetric block (x 0..32, y 0..16, z 0..8 in model space,
// so every axis of a turn shows), written by the studiomdl-layout writer (tests/studio), its two
// skins' materials, and the static prop lighting VRAD would put in the pakfile (sp_hdr_N.vhv), with
// one colour per face of the block. The tests know every vertex, face and byte.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "studio_writer.h"

namespace p9::test {

inline constexpr const char* kBlockModel = "models/p9/block.mdl";
inline constexpr glm::vec3 kBlockSize{32, 16, 8};
// Each face's baked colour byte (b, g, r as the .vhv stores them; the same value in all three):
// faces in the writer's CubeMesh order +X, -X, +Y, -Y, +Z, -Z.
inline constexpr std::array<std::uint8_t, 6> kBlockFaceByte{40, 60, 80, 100, 120, 140};

// The block: CubeMesh's unit cube from the origin, scaled; skin family 0 draws "block" (white),
// family 1 "block_chrome" (red with $envmap env_cubemap); $cdmaterials "models/p9/" after a folder
// the game does not have, so the search order shows.
inline StudioFixtureDesc BlockDesc() {
  StudioFixtureMesh mesh = CubeMesh(0.5f, 0, glm::vec3(0.5f));
  for (StudioFixtureVertex& v : mesh.vertices) v.pos *= kBlockSize;
  StudioFixtureDesc desc;
  desc.name = "p9/block.mdl";
  desc.checksum = 0x0B10C;
  desc.flags = 0x10;  // STUDIOHDR_FLAGS_STATIC_PROP
  desc.hull_max = desc.view_max = kBlockSize;
  desc.textures = {"block", "block_chrome"};
  desc.cdmaterials = {"models/p9_missing/", "models/p9/"};
  desc.skins = {{0}, {1}};
  desc.bodyparts = {{"body", {{"block", {mesh}}}}};
  return desc;
}

// The model's three files (StudioFixtureFiles names them under kBlockModel).
inline StudioFixture BlockFixture() { return WriteStudioModel(BlockDesc()); }

// The materials the skins find (white block, chrome block), as VMT text.
inline std::vector<std::pair<std::string, std::string>> BlockMaterials() {
  return {{"materials/models/p9/block.vmt", "\"VertexLitGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_white\"\n}\n"},
          {"materials/models/p9/block_chrome.vmt", "\"VertexLitGeneric\"\n{\n\t\"$basetexture\" \"dev/p9_white\"\n\t\"$envmap\" \"env_cubemap\"\n}\n"}};
}

// sp_hdr_N.vhv for the block as VRAD's SerializeLighting writes it: version 2, the model's
// checksum, VERTEX_COLOR (4) in 4 bytes, one mesh for the one strip group, the colours from the
// 512-byte boundary in the strip group's vertex order (first use by the triangles, as studiomdl's
// optimizer and the writer emit them), b, g, r, a; padded to 512.
inline std::vector<std::byte> BlockVhv() {
  const StudioFixtureDesc desc = BlockDesc();
  const StudioFixtureMesh& mesh = desc.bodyparts[0].models[0].meshes[0];
  std::vector<int> order;  // strip group vertex -> mesh vertex
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (std::find(order.begin(), order.end(), v) == order.end()) order.push_back(v);
  std::vector<std::byte> out(512, std::byte{0});
  auto put = [&](std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFF);
  };
  put(0, 2), put(4, static_cast<std::uint32_t>(desc.checksum)), put(8, 4), put(12, 4), put(16, static_cast<std::uint32_t>(order.size())), put(20, 1);
  put(40, 0), put(44, static_cast<std::uint32_t>(order.size())), put(48, 512);
  for (int v : order) {
    const std::uint8_t c = kBlockFaceByte[static_cast<std::size_t>(v / 4)];  // CubeMesh: 4 vertices per face
    for (std::uint8_t byte : {c, c, c, std::uint8_t{255}}) out.push_back(static_cast<std::byte>(byte));
  }
  out.resize((out.size() + 511) / 512 * 512, std::byte{0});
  return out;
}

// What the vertex shader makes of a stored byte: (2 c / 255)^2.2 (GammaToLinear(c * 2)).
inline double BlockFaceLight(int face) { return std::pow(2.0 * kBlockFaceByte[static_cast<std::size_t>(face)] / 255.0, 2.2); }

}  // namespace p9::test
