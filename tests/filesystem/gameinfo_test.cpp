// gameinfo.txt SearchPaths: file order, |gameinfo_path| and |all_source_engine_paths|, NAME.vpk ->
// NAME_dir.vpk, custom/* expansion, non-content IDs dropped, missing paths as located warnings.
#include <gtest/gtest.h>

#include <cstdlib>

#include "filesystem/gameinfo.h"
#include "game_fixture.h"

namespace p9 {
namespace {

TEST(GameInfo, SearchPathsInFileOrder) {
  const auto base = test::MakeGame("gameinfo_order");
  GameInfo info;
  Diagnostics diagnostics;
  ASSERT_TRUE(ReadGameInfo(base / "mod", info, diagnostics)) << diagnostics.ToString();
  EXPECT_EQ(info.game, "Test Mod");
  struct Expected { SearchPathKind kind; std::filesystem::path path; int line; const char* ids; };
  const std::vector<Expected> expected = {
      {SearchPathKind::kVpk, base / "mod/custom/a_pack_dir.vpk", 8, "game+mod"},
      {SearchPathKind::kDirectory, base / "mod/custom/b_folder", 8, "game+mod"},
      {SearchPathKind::kDirectory, base / "mod", 9, "game+mod"},
      {SearchPathKind::kVpk, base / "hl2/hl2_misc_dir.vpk", 11, "game"},
      {SearchPathKind::kDirectory, base / "hl2", 12, "game"}};
  ASSERT_EQ(info.search_paths.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(info.search_paths[i].kind, expected[i].kind) << i;
    EXPECT_EQ(info.search_paths[i].path, expected[i].path.lexically_normal()) << i;
    EXPECT_EQ(info.search_paths[i].line, expected[i].line) << i;
    EXPECT_EQ(info.search_paths[i].path_ids, expected[i].ids) << i;
  }
}

TEST(GameInfo, MissingPathsAreLocatedWarnings) {
  const auto base = test::MakeGame("gameinfo_missing");
  GameInfo info;
  Diagnostics diagnostics;
  ASSERT_TRUE(ReadGameInfo(base / "mod", info, diagnostics));
  ASSERT_EQ(diagnostics.All().size(), 2u) << diagnostics.ToString();
  const std::string file = (base / "mod" / "gameinfo.txt").string();
  EXPECT_EQ(diagnostics.All()[0].severity, Severity::Warning);
  EXPECT_EQ(diagnostics.All()[0].ToString().substr(0, file.size() + 4), file + ":13:");
  EXPECT_NE(diagnostics.All()[0].message.find("'missing_folder': folder '" + (base / "missing_folder").string() + "' does not exist"),
            std::string::npos) << diagnostics.ToString();
  EXPECT_EQ(diagnostics.All()[1].where.line, 14);
  EXPECT_NE(diagnostics.All()[1].message.find("VPK '" + (base / "hl2/missing_dir.vpk").string() + "' does not exist"), std::string::npos)
      << diagnostics.ToString();
}

// |appid_N| is the folder Steam installed app N in, found as Steam's own files say: a library
// listed in the home Steam folder's libraryfolders.vdf, its appmanifest_N.acf's installdir under
// steamapps/common/. An app no library holds is a located warning and the path is skipped. The
// SteamAppId of FileSystem makes that app's folder the base folder, as for a sourcemod.
TEST(GameInfo, AppIdPathsResolveThroughTheSteamLibraries) {
  const auto home = test::ScratchDir("filesystem_tests", "steam_home");
  const auto library = home / "games";
  test::WriteText(home / ".steam/steam/steamapps/libraryfolders.vdf",
                  "\"libraryfolders\"\n{\n\t\"0\"\n\t{\n\t\t\"path\"\t\"" + library.string() + "\"\n\t}\n}\n");
  test::WriteText(library / "steamapps/appmanifest_243730.acf",
                  "\"AppState\"\n{\n\t\"appid\"\t\"243730\"\n\t\"installdir\"\t\"Source SDK Base 2013 Singleplayer\"\n}\n");
  const auto sdk_hl2 = library / "steamapps/common/Source SDK Base 2013 Singleplayer/hl2";
  std::filesystem::create_directories(sdk_hl2 / "custom");
  test::WriteText(home / "mod/gameinfo.txt",
                  "\"GameInfo\"\n{\n\tFileSystem\n\t{\n\t\tSteamAppId\t243730\n\t\tSearchPaths\n\t\t{\n\t\t\tgame\t\"|appid_243730|hl2\"\n"
                  "\t\t\tgame\t\"|appid_440|tf\"\n\t\t\tgame\t\"|all_source_engine_paths|hl2/custom\"\n\t\t}\n\t}\n}\n");
  const char* old_home = std::getenv("HOME");
  const std::string saved = old_home ? old_home : "";
  ASSERT_EQ(::setenv("HOME", home.c_str(), 1), 0);
  GameInfo info;
  Diagnostics diagnostics;
  const bool ok = ReadGameInfo(home / "mod", info, diagnostics);
  if (old_home) ::setenv("HOME", saved.c_str(), 1);
  ASSERT_TRUE(ok) << diagnostics.ToString();
  // A sourcemod: its SteamAppId's folder is the base |all_source_engine_paths| names.
  ASSERT_EQ(info.search_paths.size(), 2u) << diagnostics.ToString();
  EXPECT_EQ(info.search_paths[0].path, std::filesystem::weakly_canonical(sdk_hl2));
  EXPECT_EQ(info.search_paths[1].path, std::filesystem::weakly_canonical(sdk_hl2 / "custom"));
  ASSERT_EQ(diagnostics.All().size(), 1u) << diagnostics.ToString();
  EXPECT_EQ(diagnostics.All()[0].where.line, 9);
  EXPECT_NE(diagnostics.All()[0].message.find("search path '|appid_440|tf': no Steam library on this machine holds the app"),
            std::string::npos) << diagnostics.ToString();
}

TEST(GameInfo, StructureAndSyntaxErrorsNameFileAndLine) {
  Diagnostics diagnostics;
  GameInfo info;
  EXPECT_FALSE(ParseGameInfo("mod/gameinfo.txt", "\"GameInfo\"\n{\n\tgame \"x\"\n\tFileSystem\n\t{\n\t}\n}\n", info, diagnostics));
  ASSERT_EQ(diagnostics.All().size(), 1u);
  EXPECT_EQ(diagnostics.All()[0].ToString(), "mod/gameinfo.txt:1:1: error: expected a \"SearchPaths\" block in FileSystem");
  Diagnostics syntax;
  EXPECT_FALSE(ParseGameInfo("mod/gameinfo.txt", "\"GameInfo\"\n{\n\tFileSystem\n\t{\n", info, syntax));
  ASSERT_TRUE(syntax.HasErrors());
  EXPECT_TRUE(syntax.All()[0].ToString().starts_with("mod/gameinfo.txt:")) << syntax.ToString();
  EXPECT_GT(syntax.All()[0].where.line, 0);
  Diagnostics missing;
  EXPECT_FALSE(ReadGameInfo("/nonexistent/folder", info, missing));
  EXPECT_EQ(missing.All().at(0).ToString(), "/nonexistent/folder/gameinfo.txt: error: cannot open gameinfo.txt");
}

}  // namespace
}  // namespace p9
