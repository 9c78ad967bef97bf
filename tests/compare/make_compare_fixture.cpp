// Writes the files the `parallax9 compare` command-line tests read: DIR/p9_box.bsp (bsp_fixture.h,
// as VBSP would), DIR/p9_box.vmf with DIR/vmfgame (the same room), and DIR/differs/p9_box.vmf, the
// room with a 32 px cubemap and a second sample VBSP's BSP does not have. With --truncated also
// DIR/truncated.bsp: the BSP's first 2000 bytes, its cubemap and pakfile lumps past the end.
#include <cstdio>
#include <exception>
#include <string>

#include "../bsp/bsp_fixture.h"
#include "compare_fixture.h"

int main(int argc, char** argv) {
  const bool truncated = argc == 3 && std::string(argv[2]) == "--truncated";
  if (argc != 2 && !truncated) {
    std::fprintf(stderr, "usage: make_compare_fixture DIR [--truncated]\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::remove_all(dir);
    const auto fixture = p9::test::WriteBspFixture(dir);
    if (truncated) {
      std::ifstream in(fixture.bsp, std::ios::binary);
      std::string bytes(2000, '\0');
      in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      std::ofstream(dir / "truncated.bsp", std::ios::binary) << bytes;
    }
    p9::test::WriteCompareVmf(dir);
    std::string text = p9::test::CompareVmfText({.cubemapsize = "6"});
    text += "entity\n{\n\t\"id\" \"900\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"128 128 128\"\n}\n";
    p9::test::WriteCompareVmf(dir / "differs");
    std::ofstream(dir / "differs/p9_box.vmf") << text;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_compare_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
