# engine — maps (Source: engine + vbsp): VMF loading, brush windings, and later the compile step,
# map load, cubemap selection and view rendering.
file(GLOB P9_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(engine TYPE SHARED SOURCES ${P9_ENGINE_SOURCES})
target_link_libraries(engine PUBLIC p9::tier1 p9::materialsystem p9::texturepack glm::glm PRIVATE p9::stdshaders_headers nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
                      tinyobjloader::tinyobjloader Qhull::qhull_r)
target_compile_definitions(engine PRIVATE P9_ENGINE_VERSION="${PROJECT_VERSION}")
