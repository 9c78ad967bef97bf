# shadercompile tests: validator rules, trip counts, combos, index classes, archives, build step.
include(P9Shaders)

# The build step under test: compiles every combo of these shaders at build time.
p9_compile_shaders(TARGET p9_shadercompile_test_shaders
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/shaders/example_model_ps20b.glsl
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/tinted_ps30.glsl
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/included_ps20b.glsl
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/include)

file(GLOB P9_SHADERCOMPILE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
p9_test(shadercompile_tests SOURCES ${P9_SHADERCOMPILE_TEST_SOURCES} LIBS p9::shadercompile p9_shadercompile_test_shaders_headers)
target_compile_definitions(shadercompile_tests PRIVATE
  P9_TEST_SHADER_DIR="$<TARGET_PROPERTY:p9_shadercompile_test_shaders,P9_SHADER_DIR>"
  P9_TEST_SHADER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  P9_TEST_SHADER_INCLUDE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders/include")

# A combo that breaks its profile fails the build step (exit 1) with compiler-style diagnostics
# naming the file, and writes no archive.
p9_cli_test(NAME shadercompile_rejects_broken_combo
  CLEAN ${CMAKE_CURRENT_BINARY_DIR}/broken
  COMMAND $<TARGET_FILE:p9-shadercompile> ${CMAKE_CURRENT_SOURCE_DIR}/shaders/broken/broken_ps20.glsl -o ${CMAKE_CURRENT_BINARY_DIR}/broken
  EXIT 1 OUTPUT "broken_ps20\\.glsl:[0-9]+:[0-9]+: error P9[0-9]+"
  ABSENT ${CMAKE_CURRENT_BINARY_DIR}/broken/broken_ps20.p9ca)
