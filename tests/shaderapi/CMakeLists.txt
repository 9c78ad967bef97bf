p9_test(shaderapi_unit_tests
  SOURCES register_file_test.cpp shadowstate_test.cpp spirvreflect_test.cpp
  LIBS p9::shaderapi p9::shadercompile)
target_include_directories(shaderapi_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/shaderapi/src)

p9_test(shaderapi_gl_tests
  SOURCES device_test.cpp conventions_test.cpp trace_test.cpp golden_test.cpp queued_gl_test.cpp archive_draw_test.cpp
  LIBS p9::shaderapi p9::shadercompile p9::testscene p9::bitmap nlohmann_json::nlohmann_json)
