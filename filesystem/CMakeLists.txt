# filesystem — search paths over loose folders, VPK archives and zip pakfiles (Source:
# filesystem_stdio), and gameinfo.txt's SearchPaths. zlib gives the VPK entries' CRC32 (libzip
# links it too); zip archives are read and written through libzip only.
file(GLOB P9_FILESYSTEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(filesystem TYPE SHARED SOURCES ${P9_FILESYSTEM_SOURCES})
target_link_libraries(filesystem PUBLIC p9::tier1 PRIVATE PkgConfig::LIBZIP ZLIB::ZLIB)
