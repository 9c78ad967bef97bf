p9_test(engine_tests
  SOURCES winding_test.cpp vmf_test.cpp brush_test.cpp worldmesh_test.cpp cubemaps_test.cpp vpd_test.cpp mapcompile_test.cpp displacement_test.cpp camera_test.cpp props_test.cpp cubemapselect_test.cpp convexhull_test.cpp
  LIBS p9::engine)
target_compile_definitions(engine_tests PRIVATE P9_ENGINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command line on maps: exit codes and messages (the tool links every library, so these also
# catch clashes between libraries' types).
add_test(NAME cli.inspect_summary
  COMMAND $<TARGET_FILE:parallax9> inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/cube_clip_up.vmf)
set_tests_properties(cli.inspect_summary PROPERTIES PASS_REGULAR_EXPRESSION "8 solids \\(8 compiled\\), 48 sides")
add_test(NAME cli.inspect_missing_map
  COMMAND sh -c "$<TARGET_FILE:parallax9> inspect ${CMAKE_CURRENT_BINARY_DIR}/no_such.vmf 2>&1; test $? -eq 1")
set_tests_properties(cli.inspect_missing_map PROPERTIES PASS_REGULAR_EXPRESSION "no_such.vmf.*cannot read")
add_test(NAME cli.inspect_windings_json
  COMMAND $<TARGET_FILE:parallax9> inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/cube_clip_up.vmf --windings --json)
set_tests_properties(cli.inspect_windings_json PROPERTIES PASS_REGULAR_EXPRESSION "\"solids\".*\"targetname\": \"n32_front\".*\"vertices\"")
add_test(NAME cli.inspect_cubemap_modes
  COMMAND $<TARGET_FILE:parallax9> inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/obb_room.vmf)
set_tests_properties(cli.inspect_cubemap_modes PROPERTIES
  PASS_REGULAR_EXPRESSION "2 cubemap samples.*env_cubemap 4 at \\(0 0 48\\), 32 px: aabb \\(auto\\), volume room.*env_cubemap 5 at \\(512 0 48\\), 32 px: none")
add_test(NAME cli.compile_writes_vpds
  COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/compile_out' && $<TARGET_FILE:parallax9> compile ${CMAKE_CURRENT_SOURCE_DIR}/data/obb_room.vmf -o '${CMAKE_CURRENT_BINARY_DIR}/compile_out' && grep -l 'aabb' '${CMAKE_CURRENT_BINARY_DIR}/compile_out/cubemaps/c0_0_48.vpd' && test -f '${CMAKE_CURRENT_BINARY_DIR}/compile_out/cubemaps/c512_0_48.vpd' && grep -l c512_0_48 '${CMAKE_CURRENT_BINARY_DIR}/compile_out/maps/obb_room.json'")
set_tests_properties(cli.compile_writes_vpds PROPERTIES PASS_REGULAR_EXPRESSION "\\[1/3\\] [^ ]*cubemaps/c0_0_48\\.vpd.*c0_0_48: aabb")
add_test(NAME cli.compile_bad_precision_is_usage
  COMMAND sh -c "$<TARGET_FILE:parallax9> compile ${CMAKE_CURRENT_SOURCE_DIR}/data/obb_room.vmf --precision rgba8 -o '${CMAKE_CURRENT_BINARY_DIR}/unused' 2>&1; test $? -eq 2")
set_tests_properties(cli.compile_bad_precision_is_usage PROPERTIES PASS_REGULAR_EXPRESSION "rgba8")
# Hammer output (srctools' test maps): compiles without errors; the displacement map writes its manifest.
foreach(map test_regression cube_clip_up)
  add_test(NAME cli.compile_${map}
    COMMAND $<TARGET_FILE:parallax9> compile ${CMAKE_CURRENT_SOURCE_DIR}/data/${map}.vmf -o ${CMAKE_CURRENT_BINARY_DIR}/compile_${map})
  set_tests_properties(cli.compile_${map} PROPERTIES PASS_REGULAR_EXPRESSION "maps/${map}\\.json" FAIL_REGULAR_EXPRESSION "error")
endforeach()
