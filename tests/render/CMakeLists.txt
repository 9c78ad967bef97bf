# The bundled scenes rendered end to end: golden images per scene and mode, traces that follow the
# data from the VMF to the constants, queued playback, cubemap face orientation.
p9_test(render_tests
  SOURCES render_fixture.h vmf_text.h golden_test.cpp trace_test.cpp faces_test.cpp blend_test.cpp blend_weights_test.cpp lightmap_test.cpp sky_output_test.cpp
          stamp_test.cpp materials_test.cpp studio_prop_test.cpp worldvertextransition_test.cpp wvt_bsp.h wvt_bsp.cpp
  LIBS p9::engine p9::bitmap p9::shadercompile OpenImageIO::OpenImageIO p9::studio_writer)
add_dependencies(render_tests stdshaders)
target_link_libraries(render_tests PRIVATE p9::stdshaders_headers p9_stdshaders_programs_headers)

# The commands: render (image + trace), its usage errors, demo (every mode of the default scene).
set(P9_SCENES ${CMAKE_SOURCE_DIR}/scenes)
set(P9_RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(P9_BOX ${P9_SCENES}/box_room.vmf --game ${P9_SCENES}/game)
p9_cli_test(NAME cli.render_with_trace
  CLEAN ${P9_RENDER_OUT}/cli_render/box.png ${P9_RENDER_OUT}/cli_render/trace.json
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BOX} --camera-entity view_main --size 64x48 --cubemap-size 16
          -o ${P9_RENDER_OUT}/cli_render/box.png --trace ${P9_RENDER_OUT}/cli_render/trace.json
  NOT_OUTPUT "error"
  FILES ${P9_RENDER_OUT}/cli_render/box.png
  FILE_MATCHES ${P9_RENDER_OUT}/cli_render/trace.json
    "\"material\": \"maps/box_room/parallax9/floor_mirror_-128_64_64\".*\"name\": \"g_EnvmapOrigin\"")
p9_cli_test(NAME cli.render_bad_size
  CLEAN ${P9_RENDER_OUT}/cli_render/x.png
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BOX} --size 64by48 -o ${P9_RENDER_OUT}/cli_render/x.png
  EXIT 2 OUTPUT "--size '64by48' is not WxH")
p9_cli_test(NAME cli.render_unknown_camera
  CLEAN ${P9_RENDER_OUT}/cli_render/y.png
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BOX} --cubemap-size 16 --camera-entity nowhere -o ${P9_RENDER_OUT}/cli_render/y.png
  EXIT 1 OUTPUT "nowhere.*view_main")
p9_cli_test(NAME cli.demo_every_mode
  CLEAN ${P9_RENDER_OUT}/cli_demo
  COMMAND $<TARGET_FILE:parallax9> demo --width 64 --height 48 --out ${P9_RENDER_OUT}/cli_demo
  OUTPUT "box_room_obb\\.png.*box_room_modes\\.png" NOT_OUTPUT "warning|error"
  FILES ${P9_RENDER_OUT}/cli_demo/box_room_auto.png ${P9_RENDER_OUT}/cli_demo/box_room_obb.png
        ${P9_RENDER_OUT}/cli_demo/box_room_modes.png)
p9_cli_test(NAME cli.render_compile_output
  CLEAN ${P9_RENDER_OUT}/cli_out
  BEFORE $<TARGET_FILE:parallax9> compile ${P9_SCENES}/hex_room.vmf --game ${P9_SCENES}/game -o ${P9_RENDER_OUT}/cli_out
  COMMAND $<TARGET_FILE:parallax9> render ${P9_RENDER_OUT}/cli_out --game ${P9_SCENES}/game --size 64x48 --cubemap-size 16
          --mode convex -o ${P9_RENDER_OUT}/cli_out/hex.exr
  OUTPUT "building cubemaps.*wrote .*hex\\.exr" NOT_OUTPUT "error|warning"
  FILES ${P9_RENDER_OUT}/cli_out/hex.exr ${P9_RENDER_OUT}/cli_out/cubemaps/c80_-64_64.exr)
# --blend: a blended render's trace lists its samples; K outside 1..4 is a usage error.
set(P9_TWO_ROOMS ${P9_SCENES}/two_rooms.vmf --game ${P9_SCENES}/game)
p9_cli_test(NAME cli.render_blend_trace
  CLEAN ${P9_RENDER_OUT}/cli_blend/two.png ${P9_RENDER_OUT}/cli_blend/trace.json
  COMMAND $<TARGET_FILE:parallax9> render ${P9_TWO_ROOMS} --camera-entity two_rooms_camera --size 64x48 --cubemap-size 16 --blend 2
          -o ${P9_RENDER_OUT}/cli_blend/two.png --trace ${P9_RENDER_OUT}/cli_blend/trace.json
  NOT_OUTPUT "error|warning"
  FILES ${P9_RENDER_OUT}/cli_blend/two.png
  FILE_MATCHES ${P9_RENDER_OUT}/cli_blend/trace.json
    "\"name\": \"stdshaders_blend_ps20b\".*\"blend\": .*\"sample\": \"maps/two_rooms/c848_256_96\".*\"sample\": \"maps/two_rooms/c256_256_128\"")
p9_cli_test(NAME cli.render_blend_out_of_range
  CLEAN ${P9_RENDER_OUT}/cli_blend/bad.png
  COMMAND $<TARGET_FILE:parallax9> render ${P9_TWO_ROOMS} --blend 5 -o ${P9_RENDER_OUT}/cli_blend/bad.png
  EXIT 2 OUTPUT "--blend '5': not in range 1 to 4"
  ABSENT ${P9_RENDER_OUT}/cli_blend/bad.png)
# Without --camera: a VMF's point_camera, named on the output line with the PNG's transform.
p9_cli_test(NAME cli.render_default_camera
  CLEAN ${P9_RENDER_OUT}/cli_default/box.png
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BOX} --size 64x48 --cubemap-size 16 -o ${P9_RENDER_OUT}/cli_default/box.png
  OUTPUT "wrote .*box\\.png \\(64x48, [0-9]+ draws, camera point_camera 'view_main' id 57, sRGB, tonemap scale 1 \\(default\\)\\)"
  NOT_OUTPUT "error|warning"
  FILES ${P9_RENDER_OUT}/cli_default/box.png)
