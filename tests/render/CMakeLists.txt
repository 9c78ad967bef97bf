# The bundled scenes rendered end to end: golden images per scene and mode, traces that follow the
# data from the VMF to the constants, queued playback, cubemap face orientation.
p9_test(render_tests
  SOURCES render_fixture.h golden_test.cpp trace_test.cpp faces_test.cpp
  LIBS p9::engine p9::testscene)
add_dependencies(render_tests stdshaders)
target_link_libraries(render_tests PRIVATE p9::stdshaders_headers)
