// FileSystem search order: gameinfo order (loose before VPK when listed so, and the reverse), a
// pakfile first, case-insensitive names with either slash, loose-only lookups.
#include <gtest/gtest.h>

#include "filesystem/filesystem.h"
#include "filesystem/vpk.h"
#include "filesystem/zip.h"
#include "game_fixture.h"

namespace p9 {
namespace {

FileSystem MountGame(const std::filesystem::path& game) {
  FileSystem fs;
  Diagnostics diagnostics;
  EXPECT_TRUE(fs.AddGame(game, diagnostics)) << diagnostics.ToString();
  return fs;
}

TEST(FileSystem, LooseBeforeVpkWhenListedFirst) {
  const auto base = test::MakeGame("fs_loose_first");
  const FileSystem fs = MountGame(base / "mod");
  EXPECT_EQ(fs.SearchPaths(), (std::vector<std::string>{"vpk:" + (base / "mod/custom/a_pack_dir.vpk").string(),
                                                         "dir:" + (base / "mod/custom/b_folder").string(), "dir:" + (base / "mod").string(),
                                                         "vpk:" + (base / "hl2/hl2_misc_dir.vpk").string(), "dir:" + (base / "hl2").string()}));
  const FileData both = fs.ReadFile("materials/shared/both.vmt");
  ASSERT_TRUE(both.Ok()) << both.error;
  EXPECT_EQ(both.Text(), "loose");
  EXPECT_EQ(both.origin, (base / "mod/materials/Shared/Both.vmt").string());
  const FileData vpk_only = fs.ReadFile("materials/vpk_only.vmt");
  EXPECT_EQ(vpk_only.Text(), "vpk only");
  EXPECT_EQ(vpk_only.origin, "vpk:" + (base / "hl2/hl2_misc_dir.vpk").string() + ":materials/vpk_only.vmt");
  EXPECT_EQ(fs.ReadFile("materials/custom.vmt").Text(), "custom");
}

TEST(FileSystem, VpkBeforeLooseWhenListedFirst) {
  std::string text = test::kGameInfo;
  const std::string vpk_line = "\t\t\tgame\t\thl2/hl2_misc.vpk\n";
  text.erase(text.find(vpk_line), vpk_line.size());
  text.insert(text.find("\t\t\tgame+mod\t|gameinfo_path|custom"), vpk_line);
  const auto base = test::MakeGame("fs_vpk_first", text);
  const FileSystem fs = MountGame(base / "mod");
  EXPECT_EQ(fs.ReadFile("materials/shared/both.vmt").Text(), "vpk");
  EXPECT_EQ(fs.ReadFile("materials/loose_only.vmt").Text(), "loose only");
}

TEST(FileSystem, PakfileIsSearchedFirst) {
  const auto base = test::MakeGame("fs_pakfile");
  FileSystem fs = MountGame(base / "mod");
  const std::vector<std::byte> bytes = test::ToBytes("pak");
  const std::vector<ZipInput> files = {{"materials/shared/both.vmt", bytes}};
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip(files, ZipCompression::kStore, zip), "");
  ASSERT_EQ(fs.AddPakfile(zip, "maps/x.bsp"), "");
  EXPECT_EQ(fs.SearchPaths().front(), "pak:maps/x.bsp");
  const FileData data = fs.ReadFile("MATERIALS/SHARED/BOTH.VMT");
  EXPECT_EQ(data.Text(), "pak");
  EXPECT_EQ(data.origin, "pak:maps/x.bsp:materials/shared/both.vmt");
  // PATH_ADD_TO_HEAD: a folder (e.g. rebuilt materials) before everything else.
  test::WriteText(base / "rebuilt/materials/shared/both.vmt", "rebuilt");
  ASSERT_EQ(fs.AddDirectory(base / "rebuilt", FileSystem::kHead), "");
  EXPECT_EQ(fs.ReadFile("materials/shared/both.vmt").Text(), "rebuilt");
  ASSERT_EQ(fs.AddVpk(base / "hl2/hl2_misc_dir.vpk", FileSystem::kHead), "");
  EXPECT_EQ(fs.ReadFile("materials/shared/both.vmt").Text(), "vpk");
  EXPECT_EQ(fs.SearchPaths().size(), 8u);
}

TEST(FileSystem, CaseInsensitiveEitherSlashInEveryKind) {
  const auto base = test::MakeGame("fs_case");
  const FileSystem fs = MountGame(base / "mod");
  EXPECT_EQ(fs.ReadFile("Materials\\SHARED\\both.VMT").Text(), "loose");
  EXPECT_EQ(fs.ReadFile("MATERIALS\\VPK_ONLY.vmt").Text(), "vpk only");
  EXPECT_TRUE(fs.Exists("materials//Custom.vmt"));
  EXPECT_FALSE(fs.Exists("materials/none.vmt"));
  EXPECT_EQ(fs.ReadFile("materials/none.vmt").status, ReadStatus::kNotFound);
  EXPECT_FALSE(fs.Exists("materials/../gameinfo.txt"));  // names stay inside their search path
  EXPECT_EQ(ResolveCaseInsensitive(base / "mod", "MATERIALS/shared/BOTH.vmt"), base / "mod/materials/Shared/Both.vmt");
}

TEST(FileSystem, FindNamesTheLooseFileOnlyForALooseFolder) {
  const auto base = test::MakeGame("fs_loosepath");
  const FileSystem fs = MountGame(base / "mod");
  const auto loose = fs.Find("materials/shared/both.vmt");
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose->loose, base / "mod/materials/Shared/Both.vmt");
  const auto found = fs.Find("materials/vpk_only.vmt");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->search_path, 3u);
  EXPECT_FALSE(found->loose);
}

// NAME.vpk means NAME_dir.vpk by one rule (VpkDirectoryFile) for AddVpk and gameinfo.txt: any
// case in the name given, a single-file VPK when there is no _dir, the _dir named when neither is.
TEST(FileSystem, VpkNamesResolveToTheDirectoryFileIgnoringCase) {
  const auto base = test::MakeGame("fs_vpk_names");
  const auto hl2 = base / "hl2";
  EXPECT_EQ(VpkDirectoryFile(hl2 / "HL2_Misc.VPK"), hl2 / "hl2_misc_dir.vpk");
  EXPECT_EQ(VpkDirectoryFile(hl2 / "hl2_misc_DIR.vpk"), hl2 / "hl2_misc_DIR.vpk") << "a _dir name is itself";
  test::WriteText(hl2 / "single.vpk", "x");
  EXPECT_EQ(VpkDirectoryFile(hl2 / "Single.vpk"), hl2 / "single.vpk");
  EXPECT_EQ(VpkDirectoryFile(hl2 / "absent.vpk"), hl2 / "absent_dir.vpk");
  FileSystem fs = MountGame(hl2);
  ASSERT_EQ(fs.AddVpk(hl2 / "HL2_MISC.vpk"), "");
  EXPECT_EQ(fs.SearchPaths().back(), "vpk:" + (hl2 / "hl2_misc_dir.vpk").string());
  EXPECT_EQ(fs.AddVpk(hl2 / "absent.vpk").find((hl2 / "absent_dir.vpk").string()), 0u);
}

TEST(FileSystem, PlainFolderWithoutGameInfoAndVpkNames) {
  const auto base = test::MakeGame("fs_plain");
  FileSystem fs = MountGame(base / "hl2");  // no gameinfo.txt: the folder itself
  EXPECT_EQ(fs.SearchPaths(), std::vector<std::string>{"dir:" + (base / "hl2").string()});
  ASSERT_EQ(fs.AddVpk(base / "hl2/hl2_misc.vpk"), "");  // gameinfo's spelling: NAME_dir.vpk is opened
  EXPECT_EQ(fs.SearchPaths().back(), "vpk:" + (base / "hl2/hl2_misc_dir.vpk").string());
  EXPECT_EQ(fs.ReadFile("materials/vpk_only.vmt").Text(), "vpk only");
  test::WriteText(base / "bad_dir.vpk", "not a vpk file");
  EXPECT_EQ(fs.AddVpk(base / "bad_dir.vpk"), (base / "bad_dir.vpk").string() + ": bad signature 0x20746f6e (a VPK starts with 0x55aa1234)");
  EXPECT_NE(fs.AddPakfile(test::ToBytes("junk"), "maps/y.bsp"), "");
  EXPECT_EQ(fs.SearchPathCount(), 2u);
  Diagnostics diagnostics;
  EXPECT_FALSE(fs.AddGame(base / "no_such_game", diagnostics));
  EXPECT_NE(diagnostics.ToString().find("no_such_game: error: game folder does not exist"), std::string::npos) << diagnostics.ToString();
}

}  // namespace
}  // namespace p9
