// Writes the files the `parallax9 compare` command-line tests read: DIR/p9_box.bsp (bsp_fixture.h,
// as VBSP would), DIR/p9_box.vmf with DIR/vmfgame (the same room), and DIR/differs/p9_box.vmf, the
// room with a 32 px cubemap and a second sample VBSP's BSP does not have.
#include <cstdio>
#include <exception>

#include "../bsp/bsp_fixture.h"
#include "compare_fixture.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_compare_fixture DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::remove_all(dir);
    (void)p9::test::WriteBspFixture(dir);  // the paths it returns are known to the tests
    (void)p9::test::WriteCompareVmf(dir);
    std::string text = p9::test::CompareVmfText({.cubemapsize = "6"});
    text += "entity\n{\n\t\"id\" \"900\"\n\t\"classname\" \"env_cubemap\"\n\t\"origin\" \"128 128 128\"\n}\n";
    (void)p9::test::WriteCompareVmf(dir / "differs");
    std::ofstream(dir / "differs/p9_box.vmf") << text;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_compare_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
