# tools — the `parallax9` command line (Source: console commands). One file per subcommand.
file(GLOB P9_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(parallax9 ${P9_TOOL_SOURCES})
target_compile_definitions(parallax9 PRIVATE P9_VERSION="${PROJECT_VERSION}"
  P9_DEFAULT_SCENE="${CMAKE_SOURCE_DIR}/scenes/box_room.vmf" P9_DEFAULT_GAME="${CMAKE_SOURCE_DIR}/scenes/game")
# Only shipped libraries: test support (testscene) stays with the tests.
target_link_libraries(parallax9 PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json p9::shaderapi p9::bitmap)
foreach(lib shadercompile tier1 texturepack stability materialsystem studio engine reference tradeoff)
  if(TARGET ${lib})
    target_link_libraries(parallax9 PRIVATE p9::${lib})
  endif()
endforeach()
p9_warnings(parallax9)
# Shader libraries are loaded at run time, not linked; building the tool builds them.
if(TARGET stdshaders)
  add_dependencies(parallax9 stdshaders)
endif()
