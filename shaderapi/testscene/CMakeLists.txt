# testscene — the shader API's built-in test scene (test support): the shaderapi golden-image and
# convention tests and the shader API benchmark use it; the tool does not link it.
file(GLOB P9_TESTSCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(testscene TYPE STATIC SOURCES ${P9_TESTSCENE_SOURCES})
target_link_libraries(testscene PUBLIC p9::shaderapi PRIVATE p9::shadercompile)
