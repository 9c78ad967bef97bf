# engine — a map ready to draw (Source: engine): map load from the compile output into
# CCubemapTexture's, the scene (world, props, lights), cubemap selection, the camera, buildcubemaps
# and view rendering. The file formats live in vmf/ and bspfile/, the compile step in vbsp/.
file(GLOB P9_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(engine TYPE SHARED SOURCES ${P9_ENGINE_SOURCES})
target_link_libraries(engine PUBLIC p9::vbsp p9::vmf p9::bspfile p9::filesystem p9::studio p9::tier1 p9::materialsystem p9::texturepack glm::glm
                      PRIVATE p9::stdshaders_headers p9::bitmap nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader embree)
target_compile_definitions(engine PRIVATE P9_ENGINE_VERSION="${PROJECT_VERSION}")
