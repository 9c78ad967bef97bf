// Writes bsp_fixture.h's map for the command-line tests: make_bsp_fixture DIR [--placeholder]
// [--version N] [--l4d2] [--lzma] [--vdc] [--keys-in-base] [--replace] [--sheared] (the floor's
// parallax keys: BspFixtureOptions) [--lit] (VRAD's lumps, the tree, a brush entity, a prop, a spawn point, a
// sky_camera and five of the six sky faces).
// DIR gets p9_box.bsp and game/ (gameinfo.txt + base_dir.vpk).
#include <cstdio>
#include <string>

#include "bsp_fixture.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_bsp_fixture DIR [--placeholder] [--version N] [--l4d2] [--lzma] [--vdc] [--keys-in-base] [--replace] [--sheared] [--lit]\n");
    return 2;
  }
  p9::test::BspFixtureOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--placeholder") options.placeholder = true;
    else if (arg == "--l4d2") options.l4d2_header = true;
    else if (arg == "--lzma") options.lzma = true;
    else if (arg == "--lit") options.lighting = p9::test::FixtureLighting::kBoth, options.tree = true, options.brush_entity = true, options.prop = true, options.spawn = true;
    else if (arg == "--vdc") options.parallax_switch.clear();
    else if (arg == "--keys-in-base") options.keys_in_base = true;
    else if (arg == "--replace") options.replace = true;
    else if (arg == "--sheared") options.sheared_rows = true;
    else if (arg == "--version" && i + 1 < argc) options.version = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "make_bsp_fixture: unknown argument '%s'\n", arg.c_str());
      return 2;
    }
  }
  const p9::test::BspFixture fixture = p9::test::WriteBspFixture(argv[1], options);
  std::printf("wrote %s\n", fixture.bsp.string().c_str());
  return 0;
}
