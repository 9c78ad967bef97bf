# The bundled scenes rendered end to end: golden images per scene and mode, traces that follow the
# data from the VMF to the constants, queued playback, cubemap face orientation.
p9_test(render_tests
  SOURCES render_fixture.h golden_test.cpp trace_test.cpp faces_test.cpp
  LIBS p9::engine p9::bitmap)
add_dependencies(render_tests stdshaders)
target_link_libraries(render_tests PRIVATE p9::stdshaders_headers)

# The commands: render (image + trace), its usage errors, demo (every mode of the default scene).
set(P9_SCENES ${CMAKE_SOURCE_DIR}/scenes)
add_test(NAME cli.render_with_trace
  COMMAND sh -c "$<TARGET_FILE:parallax9> render ${P9_SCENES}/box_room.vmf --game ${P9_SCENES}/game --camera-entity view_main --size 64x48 --cubemap-size 16 -o '${CMAKE_CURRENT_BINARY_DIR}/cli_render/box.png' --trace '${CMAKE_CURRENT_BINARY_DIR}/cli_render/trace.json' && test -s '${CMAKE_CURRENT_BINARY_DIR}/cli_render/box.png' && cat '${CMAKE_CURRENT_BINARY_DIR}/cli_render/trace.json'")
set_tests_properties(cli.render_with_trace PROPERTIES
  PASS_REGULAR_EXPRESSION "\"material\": \"maps/box_room/parallax9/floor_mirror_-128_64_64\".*\"name\": \"g_EnvmapOrigin\"" FAIL_REGULAR_EXPRESSION "error")
add_test(NAME cli.render_bad_size
  COMMAND sh -c "$<TARGET_FILE:parallax9> render ${P9_SCENES}/box_room.vmf --game ${P9_SCENES}/game --size 64by48 -o '${CMAKE_CURRENT_BINARY_DIR}/cli_render/x.png' 2>&1; test $? -eq 2")
set_tests_properties(cli.render_bad_size PROPERTIES PASS_REGULAR_EXPRESSION "--size '64by48' is not WxH")
add_test(NAME cli.render_unknown_camera
  COMMAND sh -c "$<TARGET_FILE:parallax9> render ${P9_SCENES}/box_room.vmf --game ${P9_SCENES}/game --cubemap-size 16 --camera-entity nowhere -o '${CMAKE_CURRENT_BINARY_DIR}/cli_render/y.png' 2>&1; test $? -eq 1")
set_tests_properties(cli.render_unknown_camera PROPERTIES PASS_REGULAR_EXPRESSION "nowhere.*view_main")
add_test(NAME cli.demo_every_mode
  COMMAND $<TARGET_FILE:parallax9> demo --width 64 --height 48 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_demo)
set_tests_properties(cli.demo_every_mode PROPERTIES PASS_REGULAR_EXPRESSION "box_room_obb\\.png.*box_room_modes\\.png" FAIL_REGULAR_EXPRESSION "warning|error")
add_test(NAME cli.render_compile_output
  COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/cli_out' && $<TARGET_FILE:parallax9> compile ${P9_SCENES}/hex_room.vmf --game ${P9_SCENES}/game -o '${CMAKE_CURRENT_BINARY_DIR}/cli_out' >/dev/null && $<TARGET_FILE:parallax9> render '${CMAKE_CURRENT_BINARY_DIR}/cli_out' --game ${P9_SCENES}/game --size 64x48 --cubemap-size 16 --mode convex -o '${CMAKE_CURRENT_BINARY_DIR}/cli_out/hex.exr' && test -s '${CMAKE_CURRENT_BINARY_DIR}/cli_out/cubemaps/c80_-64_64.exr'")
set_tests_properties(cli.render_compile_output PROPERTIES PASS_REGULAR_EXPRESSION "building cubemaps.*wrote .*hex\\.exr" FAIL_REGULAR_EXPRESSION "error|warning")
