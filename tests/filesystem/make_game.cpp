// Writes the game folders the `parallax9 material --game` command-line tests read (run as their
// BEFORE step, so no binary fixture is committed):
//   OUT/ok/base/mod/gameinfo.txt     game+mod |gameinfo_path|. ; game hl2/hl2_misc.vpk ; a missing folder
//   OUT/ok/base/mod/materials/dev/loose.vmt   a patch of dev/vpkwall (which is in the VPK)
//   OUT/ok/base/hl2/hl2_misc_dir.vpk + _000   dev/vpkwall.vmt and .vtf
//   OUT/broken/base/mod/gameinfo.txt  lists hl2/bad.vpk, which is not a VPK
#include <cstdio>
#include <string>

#include "fs_test_util.h"
#include "vpk_writer.h"
#include "vtf_writer.h"

namespace {

void WriteOk(const std::filesystem::path& base) {
  using p9::test::WriteText;
  WriteText(base / "mod/gameinfo.txt",
            "\"GameInfo\"\n{\n\tgame \"CLI\"\n\tFileSystem\n\t{\n\t\tSearchPaths\n\t\t{\n"
            "\t\t\tgame+mod\t|gameinfo_path|.\n\t\t\tgame\thl2/hl2_misc.vpk\n\t\t\tgame\t|all_source_engine_paths|missing\n\t\t}\n\t}\n}\n");
  WriteText(base / "mod/materials/dev/loose.vmt", "patch\n{\n\tinclude \"materials/dev/vpkwall.vmt\"\n\tinsert { \"$envmaptint\" \"[.5 .5 .5]\" }\n}\n");
  const std::vector<std::byte> pixels(16 * 4, std::byte{128});
  const std::vector<std::byte> vtf = p9::test::WriteVtf({}, pixels);
  p9::test::WriteVpk(base / "hl2/hl2_misc_dir.vpk", 2,
                     {{"materials/dev/vpkwall.vmt", "\"LightmappedGeneric\"\n{\n\t\"$basetexture\" \"dev/vpkwall\"\n\t\"$bumpmap\" \"dev/none\"\n}\n", 0, 0},
                      {"materials/dev/vpkwall.vtf", p9::test::ToText(vtf), 0, 0}});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: filesystem_make_game OUT\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::remove_all(out);
  WriteOk(out / "ok/base");
  p9::test::WriteText(out / "broken/base/mod/gameinfo.txt",
                      "\"GameInfo\"\n{\n\tFileSystem\n\t{\n\t\tSearchPaths\n\t\t{\n\t\t\tgame\thl2/bad.vpk\n\t\t}\n\t}\n}\n");
  p9::test::WriteText(out / "broken/base/hl2/bad_dir.vpk", "not a vpk file");
  return 0;
}
