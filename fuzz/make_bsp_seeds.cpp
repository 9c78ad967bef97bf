// Writes the BSP seeds of the fuzz corpus with bspfile's own writer, from the test maps in
// tests/bspfile/bsp_builders.h: every version and header order, LZMA lumps, a displacement,
// static props, the tree and lighting lumps in each of their layouts, cubemap sizes past the shift.
// Usage: p9_fuzz_make_bsp_seeds CORPUS_DIR (writes bsp/).
#include <cstdio>
#include <filesystem>

#include "bsp_builders.h"
#include "seed_file.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = std::filesystem::path(argv[1]) / "bsp";
  std::filesystem::create_directories(dir);
  p9::BspFile room = p9::test::BoxRoom();
  room.cubemaps = {{{0, 0, 64}, 0}, {{16, 16, 64}, 7}};
  room.static_props = p9::test::Props(10);
  p9::BspFile disp = p9::test::Displacement();
  disp.static_props = p9::test::Props(11, p9::StaticPropV10Layout::kCsgo);
  const std::set<int> lzma = {p9::kLumpEntities, p9::kLumpPlanes, p9::kLumpFaces, p9::kLumpGameLump, p9::kLumpTexdataStringData};
  bool ok = true;
  ok &= p9::fuzz::SaveSeed(dir / "room_v19.bsp", p9::WriteBsp(room, {.version = 19, .l4d2_header = false, .compress = {}}));
  ok &= p9::fuzz::SaveSeed(dir / "room_v20_lzma.bsp", p9::WriteBsp(room, {.version = 20, .l4d2_header = false, .compress = lzma}));
  ok &= p9::fuzz::SaveSeed(dir / "room_v21_l4d2.bsp", p9::WriteBsp(room, {.version = 21, .l4d2_header = true, .compress = {}}));
  ok &= p9::fuzz::SaveSeed(dir / "disp_v21.bsp", p9::WriteBsp(disp, {.version = 21, .l4d2_header = false, .compress = {}}));
  // The tree and lighting lumps: LitBoxRoom as Source 2013 writes it (LZMA on some), and the other
  // layouts: version-0 leaves with inline cubes, CS:GO's 100-byte world lights, per-leaf cubes.
  const p9::BspFile lit = p9::test::LitBoxRoom();
  ok &= p9::fuzz::SaveSeed(dir / "lit_v20_lzma.bsp", p9::WriteBsp(lit, {.version = 20, .l4d2_header = false,
                                                          .compress = {p9::kLumpLeafs, p9::kLumpLighting, p9::kLumpLeafAmbientLighting}}));
  p9::BspFile old_layouts = lit;
  old_layouts.leaf_version = 0;
  for (p9::BspLeaf& leaf : old_layouts.leafs) leaf.ambient = lit.ldr.leaf_ambient_lighting[1].cube;
  old_layouts.ldr.leaf_ambient_index.clear(), old_layouts.ldr.leaf_ambient_lighting.clear();
  old_layouts.hdr.leaf_ambient_index.clear();
  old_layouts.hdr.leaf_ambient_lighting.resize(old_layouts.leafs.size());  // one cube per leaf
  old_layouts.lumps[p9::kLumpWorldlights].version = 1;
  ok &= p9::fuzz::SaveSeed(dir / "lit_v19_old_layouts.bsp", p9::WriteBsp(old_layouts, {.version = 19, .l4d2_header = false, .compress = {}}));
  // Cubemap sizes Pixels() cannot shift (1 << 31, 1 << 38) and the first one over 15: validation's
  // "is over 15" error, never the shift (issue 29).
  p9::BspFile sizes = p9::test::BoxRoom();
  sizes.cubemaps = {{{0, 0, 64}, 16}, {{0, 0, 64}, 32}, {{0, 0, 64}, 39}, {{0, 0, 64}, 255}, {{0, 0, 64}, 15}};
  ok &= p9::fuzz::SaveSeed(dir / "cubemap_sizes_v20.bsp", p9::WriteBsp(sizes, {.version = 20, .l4d2_header = false, .compress = {}}));
  ok &= p9::fuzz::SaveSeed(dir / "disp_v20_lzma.bsp", p9::WriteBsp(disp, {.version = 20, .l4d2_header = false, .compress = {p9::kLumpDispVerts, p9::kLumpGameLump}}));
  if (!ok) std::fprintf(stderr, "make_bsp_seeds: cannot write into %s\n", dir.string().c_str());
  return ok ? 0 : 1;
}
