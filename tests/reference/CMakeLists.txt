# The ray-traced reflection reference (Embree, the CPU cube sampler) on analytic cases, the
# speed/accuracy trade's expected shape on the bundled scenes, and its labelled contact sheet
# against tests/golden/sheets/.
p9_test(reference_tests
  SOURCES reference_fixture.h sampler_test.cpp reference_test.cpp tradeoff_test.cpp sheet_golden_test.cpp
  LIBS p9::tradeoff p9::reference p9::mathlib p9::bitmap)
add_dependencies(reference_tests stdshaders)

# The command end to end on one small case: exit 0 and the four outputs (report.json checked by
# a second test that depends on the first).
if(TARGET parallax9)
  set(P9_TRADEOFF_TEST_OUT ${CMAKE_BINARY_DIR}/reference_tests/tradeoff_command)
  add_test(NAME tradeoff_command
    COMMAND $<TARGET_FILE:parallax9> tradeoff ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
            --cubemap-sizes 16 --size 80x60 --frames 10 --warmup 0 --out ${P9_TRADEOFF_TEST_OUT})
  set_tests_properties(tradeoff_command PROPERTIES FIXTURES_SETUP tradeoff_out)
  add_test(NAME tradeoff_command_outputs
    COMMAND ${CMAKE_COMMAND} -E cat ${P9_TRADEOFF_TEST_OUT}/report.json ${P9_TRADEOFF_TEST_OUT}/report.md
            ${P9_TRADEOFF_TEST_OUT}/error_vs_cost.svg)
  set_tests_properties(tradeoff_command_outputs PROPERTIES FIXTURES_REQUIRED tradeoff_out
    PASS_REGULAR_EXPRESSION "\"psnr_db\".*\\| aabb \\|.*</svg>")
endif()
