cmake_minimum_required(VERSION 3.25)
project(parallax9 VERSION 0.1.0 DESCRIPTION "DX9-era reflection study tool" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Executables in build/bin, libraries (shared and shader modules) in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)

option(P9_WERROR "Treat warnings in parallax9's own code as errors" OFF)
option(P9_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(P9_BUILD_TESTS "Build the test suite" ON)
option(P9_BUILD_BENCH "Build the benchmarks" ON)
option(P9_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(P9Dependencies)
include(P9Targets)

if(P9_SANITIZE)
  # vptr checks need RTTI for every polymorphic class; Debian's glslang is built without it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(P9_BUILD_TESTS)
  enable_testing()
endif()

# bitmap's image type, header only, which the shader API (added before bitmap) uses.
add_library(bitmap_headers INTERFACE)
add_library(p9::bitmap_headers ALIAS bitmap_headers)
target_include_directories(bitmap_headers INTERFACE ${CMAKE_SOURCE_DIR}/bitmap/include)

# Libraries in dependency order (docs/architecture.md). A folder joins the build once it has code.
foreach(dir tier1 mathlib shaderapi bitmap shadercompile texturepack stability filesystem studio materialsystem stdshaders bspfile vmf vbsp engine reference tools)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(P9_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(P9_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# libFuzzer targets need clang (scripts/fuzz configures a separate clang build with this on).
if(P9_BUILD_FUZZERS AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
