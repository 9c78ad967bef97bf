# Every dependency is a Debian 12 package (scripts/install-deps), found here once for all targets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 even when OpenCV is not installed;
# drop include paths that do not exist rather than pulling in OpenCV.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(kept "")
    foreach(d ${dirs})
      if(EXISTS "${d}")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
  endif()
endforeach()
find_package(OpenEXR CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# libtinyobjloader-dev ships a CMake config (tinyobjloader::tinyobjloader, float real_t).
find_package(tinyobjloader CONFIG REQUIRED)
# libembree-dev (Embree 3) ships embree-config.cmake (imported target `embree`), for reference/.
find_package(embree 3 REQUIRED)
# libqhull-dev ships QhullConfig.cmake (Qhull::qhull_r, the reentrant C library), for the convex
# hull a concave parallax volume is also corrected by in convex mode.
find_package(Qhull CONFIG REQUIRED)
# liblzma-dev (LZMA-compressed BSP lumps, bspfile/) and libzip-dev (BSP pakfile lumps and zip
# archives, filesystem/): both ship pkg-config files only.
pkg_check_modules(LZMA REQUIRED IMPORTED_TARGET liblzma)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# zlib1g-dev (libzip-dev depends on it): the VPK entries' CRC32 (filesystem/).
find_package(ZLIB REQUIRED)
if(P9_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(P9_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()
