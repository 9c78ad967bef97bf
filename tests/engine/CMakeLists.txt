p9_test(engine_tests
  SOURCES winding_test.cpp vmf_test.cpp brush_test.cpp worldmesh_test.cpp cubemaps_test.cpp vpd_test.cpp mapcompile_test.cpp displacement_test.cpp camera_test.cpp props_test.cpp cubemapselect_test.cpp cubemapblend_test.cpp convexhull_test.cpp lightmap_test.cpp sky_test.cpp
          tangents_test.cpp staticproplight_test.cpp
  LIBS p9::engine p9::studio_writer)
target_link_libraries(engine_tests PRIVATE p9::stdshaders_headers)
target_include_directories(engine_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/src)  # scenelights.h
target_compile_definitions(engine_tests PRIVATE P9_ENGINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command line on maps: exit codes, messages and files (the tool links every library, so these
# also catch clashes between libraries' types). p9_cli_test checks all three (cmake/P9CliTest.cmake).
set(P9_ENGINE_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(P9_ENGINE_OUT ${CMAKE_CURRENT_BINARY_DIR})
p9_cli_test(NAME cli.inspect_summary
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_ENGINE_DATA}/cube_clip_up.vmf
  OUTPUT "8 solids \\(8 compiled\\), 48 sides")
p9_cli_test(NAME cli.inspect_missing_map
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_ENGINE_OUT}/no_such.vmf
  EXIT 1 OUTPUT "no_such.vmf.*cannot read")
p9_cli_test(NAME cli.inspect_windings_json
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_ENGINE_DATA}/cube_clip_up.vmf --windings --json
  OUTPUT "\"solids\".*\"targetname\": \"n32_front\".*\"vertices\"")
p9_cli_test(NAME cli.inspect_cubemap_modes
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_ENGINE_DATA}/obb_room.vmf
  OUTPUT "2 cubemap samples.*env_cubemap 4 at \\(0 0 48\\), 32 px: aabb \\(auto\\), volume room.*env_cubemap 5 at \\(512 0 48\\), 32 px: none")
p9_cli_test(NAME cli.compile_writes_vpds
  CLEAN ${P9_ENGINE_OUT}/compile_out
  COMMAND $<TARGET_FILE:parallax9> compile ${P9_ENGINE_DATA}/obb_room.vmf -o ${P9_ENGINE_OUT}/compile_out
  OUTPUT "\\[1/3\\] [^ ]*cubemaps/c0_0_48\\.vpd.*c0_0_48: aabb"
  FILES ${P9_ENGINE_OUT}/compile_out/cubemaps/c512_0_48.vpd
  FILE_MATCHES ${P9_ENGINE_OUT}/compile_out/cubemaps/c0_0_48.vpd "aabb"
               ${P9_ENGINE_OUT}/compile_out/maps/obb_room.json "c512_0_48")
p9_cli_test(NAME cli.compile_bad_precision_is_usage
  CLEAN ${P9_ENGINE_OUT}/unused
  COMMAND $<TARGET_FILE:parallax9> compile ${P9_ENGINE_DATA}/obb_room.vmf --precision rgba8 -o ${P9_ENGINE_OUT}/unused
  EXIT 2 OUTPUT "rgba8")
# Hammer output (srctools' test maps): compiles without errors; the displacement map writes its manifest.
foreach(map test_regression cube_clip_up)
  p9_cli_test(NAME cli.compile_${map}
    CLEAN ${P9_ENGINE_OUT}/compile_${map}
    COMMAND $<TARGET_FILE:parallax9> compile ${P9_ENGINE_DATA}/${map}.vmf -o ${P9_ENGINE_OUT}/compile_${map}
    OUTPUT "maps/${map}\\.json" NOT_OUTPUT "error"
    FILES ${P9_ENGINE_OUT}/compile_${map}/maps/${map}.json)
endforeach()
