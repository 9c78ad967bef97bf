// Writes the studio model seeds of the fuzz corpus with the tests' fixture writer
// (tests/studio/studio_writer.h): the cube, two body parts with two skins, two bones, a LOD fixup
// table, a model without tangents, the later branches' VTX records; each file into its target's folder;
// and the block model's static prop lighting (tests/bsp/bsp_studio_fixture.h) for fuzz_vhv.
// Usage: p9_fuzz_make_studio_seeds CORPUS_DIR (writes mdl/, vvd/, vtx/, vhv/).
#include <cstdio>
#include <filesystem>

#include "bsp_studio_fixture.h"
#include "seed_file.h"
#include "studio_writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  p9::test::StudioFixtureDesc fixups = p9::test::CubeModelDesc(8.0f);
  fixups.lod_fixups = true;
  fixups.num_lods = 2;
  p9::test::StudioFixtureDesc bare = p9::test::TwoBoneDesc();
  bare.tangents = false;
  bare.version = 44;
  p9::test::StudioFixtureDesc topology = p9::test::TwoBodyPartsDesc();
  topology.strips_per_group = 2;
  topology.vtx_topology = true;
  const std::pair<const char*, p9::test::StudioFixtureDesc> models[] = {
      {"cube", p9::test::CubeModelDesc(16.0f)}, {"twoparts", p9::test::TwoBodyPartsDesc()},
      {"twobone", p9::test::TwoBoneDesc()}, {"fixups", fixups}, {"notangents", bare},
      {"topology", topology}};
  bool ok = true;
  for (const auto& [name, desc] : models) {
    const p9::test::StudioFixture f = p9::test::WriteStudioModel(desc);
    ok &= p9::fuzz::SaveSeed(dir / "mdl" / (std::string(name) + ".mdl"), f.mdl);
    ok &= p9::fuzz::SaveSeed(dir / "vvd" / (std::string(name) + ".vvd"), f.vvd);
    ok &= p9::fuzz::SaveSeed(dir / "vtx" / (std::string(name) + ".dx90.vtx"), f.vtx);
  }
  ok &= p9::fuzz::SaveSeed(dir / "vhv" / "block.vhv", p9::test::BlockVhv());
  if (!ok) std::fprintf(stderr, "make_studio_seeds: cannot write into %s\n", dir.string().c_str());
  return ok ? 0 : 1;
}
