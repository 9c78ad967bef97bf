# stdshaders — the standard shaders (Source: stdshader_dx9.dll), a shader library the material
# system loads at run time (libp9_stdshaders.so). Its combo archives are compiled at build time
# into lib/p9_stdshaders/ beside it; every combo passes the validator or the build fails.
include(P9Shaders)
file(GLOB P9_STDSHADERS_GLSL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
p9_compile_shaders(TARGET p9_stdshaders_programs
  SOURCES ${P9_STDSHADERS_GLSL}
  OUTPUT_DIR ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/p9_stdshaders
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders ${P9_TEXTUREPACK_GLSL_INCLUDE_DIR})

# The parallax data layout (header-only), for the engine that fills per-instance data.
add_library(stdshaders_headers INTERFACE)
add_library(p9::stdshaders_headers ALIAS stdshaders_headers)
target_include_directories(stdshaders_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stdshaders_headers INTERFACE p9::materialsystem)

file(GLOB P9_STDSHADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stdshaders MODULE ${P9_STDSHADERS_SOURCES})
set_target_properties(stdshaders PROPERTIES OUTPUT_NAME p9_stdshaders)
target_link_libraries(stdshaders PRIVATE p9::stdshaders_headers p9::shaderapi p9::shadercompile p9_stdshaders_programs_headers)
add_dependencies(stdshaders p9_stdshaders_programs)
p9_warnings(stdshaders)
