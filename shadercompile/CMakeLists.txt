# shadercompile — the shader compiler (Source: utils/shadercompile + fxc) on glslang.
# It needs only shaderapi's vocabulary header (ShaderStage), not the OSMesa device, so the
# build-time compiler (p9-shadercompile) never waits for shaderapi to build. It writes archives,
# index headers and depfiles through tier1's atomic writer (tier1 depends on nothing).
file(GLOB P9_SHADERCOMPILE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(shadercompile TYPE STATIC SOURCES ${P9_SHADERCOMPILE_SOURCES})
target_include_directories(shadercompile PUBLIC ${CMAKE_SOURCE_DIR}/shaderapi/include)
target_link_libraries(shadercompile
  PUBLIC Threads::Threads p9::bitmap_headers
  PRIVATE p9::tier1 glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt SPIRV-Tools-static
          nlohmann_json::nlohmann_json)

# The build-time shader compiler (cmake/P9Shaders.cmake): small, independent of the parallax9 tool.
add_executable(p9-shadercompile ${CMAKE_CURRENT_SOURCE_DIR}/tool/main.cpp)
target_link_libraries(p9-shadercompile PRIVATE p9::shadercompile CLI11::CLI11)
p9_warnings(p9-shadercompile)
