# The ray-traced reflection reference (Embree, the CPU cube sampler) on analytic cases, the
# speed/accuracy trade's expected shape on the bundled scenes, and its labelled contact sheet
# against tests/golden/sheets/.
p9_test(reference_tests
  SOURCES reference_fixture.h sampler_test.cpp reference_test.cpp tradeoff_test.cpp sheet_golden_test.cpp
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
