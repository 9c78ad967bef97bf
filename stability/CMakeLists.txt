# stability — the GLSL parallax-correction functions run on OSMesa over grids of extreme inputs and
# compared with the double-precision CPU reference (issue 7, `parallax9 stability`, docs/accuracy.md).
file(GLOB P9_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(stability TYPE STATIC SOURCES ${P9_STABILITY_SOURCES})
target_link_libraries(stability
  PUBLIC p9::mathlib p9::texturepack
  PRIVATE p9::shaderapi p9::shadercompile p9::stdshaders_headers nlohmann_json::nlohmann_json)
# The shader sources are compiled in-process from the source tree (as tests/parallax does).
target_compile_definitions(stability PRIVATE
  P9_STABILITY_STDSHADERS_GLSL_DIR="${CMAKE_SOURCE_DIR}/stdshaders/shaders"
  P9_STABILITY_TEXTUREPACK_GLSL_DIR="${P9_TEXTUREPACK_GLSL_INCLUDE_DIR}")

