# studio — Source's studio models (Source: public/studio.h, public/optimize.h, the mdlcache and
# studiorender readers): the .mdl header, bones, textures, skins and body parts, the .vvd vertices
# with the LOD fixup table, the .dx90.vtx strips, the three files loaded together through the game
# filesystem, and LOD 0 drawn at the bind pose as one triangle list. docs/studio.md.
file(GLOB P9_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(studio TYPE SHARED SOURCES ${P9_STUDIO_SOURCES})
target_link_libraries(studio PUBLIC p9::tier1 p9::filesystem glm::glm)
