# The ray-traced reflection reference (Embree, the CPU cube sampler) on analytic cases, the
# speed/accuracy trade's expected shape on the bundled scenes, its labelled contact sheet against
# tests/golden/sheets/, and the blending rows (seam metrics by hand, two_rooms' seam and prop path).
p9_test(reference_tests
  SOURCES reference_fixture.h sampler_test.cpp reference_test.cpp oracle_test.cpp tradeoff_test.cpp sheet_golden_test.cpp tradeoff_blend_test.cpp
  LIBS p9::tradeoff p9::reference p9::mathlib p9::bitmap)
add_dependencies(reference_tests stdshaders)

# The command end to end on one small case: exit 0 and its outputs.
if(TARGET parallax9)
  set(P9_TRADEOFF_TEST_OUT ${CMAKE_BINARY_DIR}/reference_tests/tradeoff_command)
  p9_cli_test(NAME tradeoff_command
    CLEAN ${P9_TRADEOFF_TEST_OUT}
    COMMAND $<TARGET_FILE:parallax9> tradeoff ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
            --cubemap-sizes 16 --size 80x60 --frames 10 --warmup 0 --out ${P9_TRADEOFF_TEST_OUT}
    NOT_OUTPUT "error:|warning:"
    FILES ${P9_TRADEOFF_TEST_OUT}/contact_sheet.png
    FILE_MATCHES ${P9_TRADEOFF_TEST_OUT}/report.json "\"psnr_db\""
                 ${P9_TRADEOFF_TEST_OUT}/report.md "\\| aabb \\|"
                 ${P9_TRADEOFF_TEST_OUT}/error_vs_cost.svg "</svg>")
endif()

# --blend and --prop-path: usage errors (exit 2) quote the bad part before anything is compiled or
# written; a prop path naming no prop fails (exit 1) naming it, once the map is open.
if(TARGET parallax9)
  set(P9_TRADEOFF_USAGE_OUT ${CMAKE_BINARY_DIR}/reference_tests/tradeoff_usage)
  set(P9_TRADEOFF_USAGE_ARGS tradeoff ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
      --cubemap-sizes 16 --size 40x30 --frames 10 --warmup 0 --cache ${CMAKE_BINARY_DIR}/reference_tests/tradeoff_usage_cache)
  p9_cli_test(NAME tradeoff_blend_out_of_range EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/blend_out_of_range
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/blend_out_of_range --blend 1,5
    OUTPUT "error: --blend '1,5': '5' is not a sample count 1..4"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/blend_out_of_range/report.json)
  p9_cli_test(NAME tradeoff_blend_twice EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/blend_twice
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/blend_twice --blend 2,1,2
    OUTPUT "error: --blend '2,1,2': '2' is listed twice"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/blend_twice/report.json)
  p9_cli_test(NAME tradeoff_blend_not_a_number EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/blend_not_a_number
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/blend_not_a_number --blend 1,two
    OUTPUT "error: --blend '1,two': 'two' is not a sample count"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/blend_not_a_number/report.json)
  p9_cli_test(NAME tradeoff_prop_path_parts EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/prop_path_parts
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/prop_path_parts --prop-path mover:1,2,3:24
    OUTPUT "error: --prop-path 'mover:1,2,3:24' is not NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS .four parts"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/prop_path_parts/report.json)
  p9_cli_test(NAME tradeoff_prop_path_end EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/prop_path_end
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/prop_path_end --prop-path mover:1,2,3:4,5:24
    OUTPUT "error: --prop-path 'mover:1,2,3:4,5:24': the end '4,5' is not X,Y,Z"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/prop_path_end/report.json)
  p9_cli_test(NAME tradeoff_prop_path_steps EXIT 2 CLEAN ${P9_TRADEOFF_USAGE_OUT}/prop_path_steps
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/prop_path_steps --prop-path mover:1,2,3:4,5,6:1
    OUTPUT "error: --prop-path 'mover:1,2,3:4,5,6:1': STEPS '1' is not a whole number of positions 2..10000"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/prop_path_steps/report.json)
  p9_cli_test(NAME tradeoff_prop_path_no_such_prop EXIT 1 CLEAN ${P9_TRADEOFF_USAGE_OUT}/prop_path_no_such_prop
    COMMAND $<TARGET_FILE:parallax9> ${P9_TRADEOFF_USAGE_ARGS} --out ${P9_TRADEOFF_USAGE_OUT}/prop_path_no_such_prop --prop-path nobody:1,2,3:4,5,6:3
    OUTPUT "box_room.vmf: error: --prop-path: no prop has the targetname 'nobody'"
    NOT_OUTPUT "psnr"
    ABSENT ${P9_TRADEOFF_USAGE_OUT}/prop_path_no_such_prop/report.json)
  # Both end to end on two_rooms: a row per K, the seam fields, the prop path table.
  set(P9_TRADEOFF_BLEND_OUT ${CMAKE_BINARY_DIR}/reference_tests/tradeoff_blend_command)
  p9_cli_test(NAME tradeoff_blend_command
    CLEAN ${P9_TRADEOFF_BLEND_OUT}
    COMMAND $<TARGET_FILE:parallax9> tradeoff ${CMAKE_SOURCE_DIR}/scenes/two_rooms.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
            --camera-entity view_hall --cubemap-sizes 16 --size 80x60 --frames 10 --warmup 0 --blend 1,2
            --prop-path mover:160,256,64:1000,256,64:4 --out ${P9_TRADEOFF_BLEND_OUT}
    OUTPUT "aabb blend 2: psnr" "blend 2: prop step max"
    NOT_OUTPUT "error:|warning:"
    FILE_MATCHES ${P9_TRADEOFF_BLEND_OUT}/report.json "\"blend\": 2,.*\"seam_psnr_db\": [0-9]"
                 ${P9_TRADEOFF_BLEND_OUT}/report.json "\"prop_path\": .*\"max_step\": 0[.][0-9]"
                 ${P9_TRADEOFF_BLEND_OUT}/report.md "## Prop path"
                 ${P9_TRADEOFF_BLEND_OUT}/report.md "\\| aabb \\| 2 \\|")
endif()
