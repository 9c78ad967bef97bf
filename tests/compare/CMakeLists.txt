# parallax9's compile next to VBSP's: CompareCompiles on the room of tests/bsp/bsp_fixture.h (the
# BSP as VBSP and Mapbase would write it) and its VMF (compare_fixture.h), and `parallax9 compare`
# on the files make_compare_fixture writes.
p9_test(compare_tests
  SOURCES compare_test.cpp
  LIBS p9::engine p9::bspfile p9::filesystem p9::studio_writer)

add_executable(compare_make_fixture make_compare_fixture.cpp)
target_link_libraries(compare_make_fixture PRIVATE p9::bspfile p9::filesystem p9::materialsystem glm::glm p9::studio_writer)
p9_warnings(compare_make_fixture)

# Each test writes its own folder, so tests run in parallel never share (or remove) each other's files.
set(P9_CMP_ROOT ${CMAKE_CURRENT_BINARY_DIR}/files)
p9_cli_test(NAME cli.compare_text
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_text
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_text/p9_box.vmf ${P9_CMP_ROOT}/compare_text/p9_box.bsp --game ${P9_CMP_ROOT}/compare_text/vmfgame
  OUTPUT "sample \\(0 0 64\\): same\n"
         "size +parallax9 16 px +VBSP 16 px"
         "material +parallax9 maps/p9_box/dev/p9_floor_0_0_64\n"
         "material +VBSP +maps/p9_box/dev/p9_floor_0_0_64\n"
         "obb row 1 +parallax9 .0\\.001953125 0 0 0\\.5. +VBSP .0\\.001953125 0 0 0\\.5."
         "1 samples: 1 same, 0 differ, 0 only in parallax9's compile, 0 only in VBSP's BSP"
  NOT_OUTPUT "error|warning")
p9_cli_test(NAME cli.compare_differs
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_differs
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_differs/differs/p9_box.vmf ${P9_CMP_ROOT}/compare_differs/p9_box.bsp --game ${P9_CMP_ROOT}/compare_differs/differs/vmfgame
  OUTPUT "sample \\(0 0 64\\): differs\n"
         "differs: size: parallax9 32 px, VBSP 16 px"
         "sample \\(128 128 128\\): only in parallax9's compile"
         "2 samples: 0 same, 1 differ, 1 only in parallax9's compile, 0 only in VBSP's BSP")
p9_cli_test(NAME cli.compare_json
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_json
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_json/p9_box.vmf ${P9_CMP_ROOT}/compare_json/p9_box.bsp --game ${P9_CMP_ROOT}/compare_json/vmfgame --json
  OUTPUT "\"origin\": .\n +0,\n +0,\n +64\n +.,\n +\"verdict\": \"same\""
         "\"vbsp\": .\n +\"index\": 0,"
         "\"obb_row_difference\": 0\\.0,"
         "\"summary\": .\n +\"same\": 1,\n +\"differ\": 0,\n +\"only_parallax9\": 0,\n +\"only_vbsp\": 0")
p9_cli_test(NAME cli.compare_missing_bsp
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_missing_bsp
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_missing_bsp/p9_box.vmf ${P9_CMP_ROOT}/compare_missing_bsp/missing.bsp
  EXIT 1
  OUTPUT "parallax9 compare: error: '[^']*/missing\\.bsp': no such file")
p9_cli_test(NAME cli.compare_unreadable_bsp
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_unreadable_bsp
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_unreadable_bsp/p9_box.vmf ${P9_CMP_ROOT}/compare_unreadable_bsp/p9_box.vmf
  EXIT 1
  OUTPUT "parallax9 compare: error: '[^']*/p9_box\\.vmf': cannot be read as a BSP")
p9_cli_test(NAME cli.compare_bad_option
  COMMAND $<TARGET_FILE:parallax9> compare a.vmf b.bsp --frobnicate
  EXIT 2
  OUTPUT "frobnicate")
p9_cli_test(NAME cli.compare_help
  COMMAND $<TARGET_FILE:parallax9> compare --help
  OUTPUT "Compile a VMF the parallax9 way and set it next to the BSP VBSP made from it" "--json" "--game")
p9_cli_test(NAME cli.compare_missing_vmf
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/nowhere/room.vmf ${P9_CMP_ROOT}/nowhere/room.bsp --json
  EXIT 1
  OUTPUT "parallax9 compare: error: '[^']*/nowhere/room\\.vmf': no such file"
  NOT_OUTPUT "room\\.bsp")
p9_cli_test(NAME cli.compare_truncated_bsp
  BEFORE $<TARGET_FILE:compare_make_fixture> ${P9_CMP_ROOT}/compare_truncated_bsp --truncated
  COMMAND $<TARGET_FILE:parallax9> compare ${P9_CMP_ROOT}/compare_truncated_bsp/p9_box.vmf ${P9_CMP_ROOT}/compare_truncated_bsp/truncated.bsp
  EXIT 1
  OUTPUT "truncated\\.bsp: error: lump 42 \\(cubemaps\\)[^\n]*runs past the end"
         "sample \\(0 0 64\\): only in parallax9's compile"
         "parallax9 compare: error: '[^']*/truncated\\.bsp': read with [0-9]+ errors")
