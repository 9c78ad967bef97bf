# materialsystem — textures (VTF and image files), cubemaps and the material system (Source:
# materialsystem + the texture part of vtf).
file(GLOB P9_MATERIALSYSTEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(materialsystem TYPE SHARED SOURCES ${P9_MATERIALSYSTEM_SOURCES})
target_link_libraries(materialsystem PUBLIC p9::shaderapi p9::tier1 p9::filesystem glm::glm PRIVATE p9::bitmap ${CMAKE_DL_LIBS})
