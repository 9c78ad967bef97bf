# bspfile — compiled Source maps (Source: public/bspfile.h + utils/common/bsplib): the lump
# directory, LZMA lumps, the lumps the renderer needs decoded and checked, the writer, and the
# drawable world faces. docs/bspfile.md.
file(GLOB P9_BSPFILE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(bspfile TYPE SHARED SOURCES ${P9_BSPFILE_SOURCES})
target_link_libraries(bspfile PUBLIC p9::tier1 glm::glm PRIVATE PkgConfig::LZMA)
