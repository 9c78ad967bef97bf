# vbsp — the compile step (Source: utils/vbsp): brush windings, displacements, the world's faces,
# cubemap samples and their modes, face -> cubemap assignment with patched materials, the convex
# hull of concave volumes, VPD files and the compile output a VMF becomes (docs/compile.md).
file(GLOB P9_VBSP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(vbsp TYPE SHARED SOURCES ${P9_VBSP_SOURCES})
target_link_libraries(vbsp PUBLIC p9::vmf p9::tier1 p9::filesystem p9::materialsystem p9::texturepack glm::glm
                      PRIVATE p9::stdshaders_headers nlohmann_json::nlohmann_json Qhull::qhull_r)
