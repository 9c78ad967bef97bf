# filesystem: zip, VPK, gameinfo.txt and search paths (tests/filesystem/data: ValvePak's test VPKs,
# MIT, LICENSE-ValvePak.txt).
p9_test(filesystem_tests
  SOURCES zip_test.cpp vpk_test.cpp gameinfo_test.cpp filesystem_test.cpp
  LIBS p9::filesystem)
target_compile_definitions(filesystem_tests PRIVATE P9_FILESYSTEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# `parallax9 material --game`: gameinfo SearchPaths, a material and its texture from a VPK, a
# loose patch over a VPK material, missing paths as warnings, a broken VPK as a located error.
# (An unbalanced "\\[" in a regex would stop CMake splitting the OUTPUT list there: "." stands for it.)
# The game folders are written by filesystem_make_game before each test.
add_executable(filesystem_make_game make_game.cpp)
target_link_libraries(filesystem_make_game PRIVATE p9::materialsystem)
target_include_directories(filesystem_make_game PRIVATE ${CMAKE_SOURCE_DIR}/tests/common ${CMAKE_SOURCE_DIR}/tests/materialsystem)
target_compile_definitions(filesystem_make_game PRIVATE P9_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}" P9_FILESYSTEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
p9_warnings(filesystem_make_game)
set(P9_FS_GAMES ${CMAKE_CURRENT_BINARY_DIR}/games)
p9_cli_test(NAME cli.material_game_vpk
  BEFORE $<TARGET_FILE:filesystem_make_game> ${P9_FS_GAMES}/vpk
  COMMAND $<TARGET_FILE:parallax9> material DEV/VPKWALL --game ${P9_FS_GAMES}/vpk/ok/base/mod
  OUTPUT "DEV/VPKWALL: shader LightmappedGeneric"
         "file: vpk:[^\n]*/hl2/hl2_misc_dir\\.vpk:materials/dev/vpkwall\\.vmt"
         "texture \\$basetexture: vpk:[^\n]*/hl2/hl2_misc_dir\\.vpk:materials/dev/vpkwall\\.vtf"
         "texture \\$bumpmap: not found"
         "gameinfo\\.txt:10:[^\n]*warning: search path '\\|all_source_engine_paths\\|missing'[^\n]*does not exist")
p9_cli_test(NAME cli.material_game_loose_patch_over_vpk_json
  BEFORE $<TARGET_FILE:filesystem_make_game> ${P9_FS_GAMES}/json
  COMMAND $<TARGET_FILE:parallax9> material dev/loose --game ${P9_FS_GAMES}/json/ok/base/mod --json
  OUTPUT "\"\\$envmaptint\": \"\\[\\.5 \\.5 \\.5\\]\""
         "\"files\": .\n[^\n]*/mod/materials/dev/loose\\.vmt\",\n[^\n]*\"vpk:[^\n]*hl2_misc_dir\\.vpk:materials/dev/vpkwall\\.vmt\""
         "\"search_paths\": .\n[^\n]*\"dir:[^\n]*/ok/base/mod\",\n[^\n]*\"vpk:[^\n]*/ok/base/hl2/hl2_misc_dir\\.vpk\"\n")
p9_cli_test(NAME cli.material_game_broken_vpk
  BEFORE $<TARGET_FILE:filesystem_make_game> ${P9_FS_GAMES}/broken
  COMMAND $<TARGET_FILE:parallax9> material dev/vpkwall --game ${P9_FS_GAMES}/broken/broken/base/mod
  EXIT 1
  OUTPUT "broken/base/mod/gameinfo\\.txt:7:0: error: search path 'hl2/bad\\.vpk': [^\n]*/hl2/bad_dir\\.vpk: bad signature 0x20746f6e")
