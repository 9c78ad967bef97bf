# stability: the shipped parallax-correction functions on the device over a reduced grid of extreme
# inputs (every case, fewer inputs per case), and `parallax9 stability` run in full.
p9_test(stability_tests SOURCES stability_test.cpp LIBS p9::stability nlohmann_json::nlohmann_json)

# The full command (> 10^6 inputs): report.json must exist with total_inputs >= 1000000.
if(TARGET parallax9)
  add_test(NAME stability_command
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:parallax9> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/stability_out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(stability_command PROPERTIES TIMEOUT 900 LABELS slow)
endif()
