# Helpers that give every parallax9 target the same layout and warning set.

set(P9_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-qual -Wformat=2 -Wimplicit-fallthrough
    -Wmissing-declarations)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND P9_WARNINGS -Wduplicated-cond -Wlogical-op)  # GCC only (clang: the sanitizer build)
endif()

# p9_warnings(target): strict warnings on our own sources only (never on dependencies' headers,
# which are included as SYSTEM by their imported targets).
function(p9_warnings target)
  target_compile_options(${target} PRIVATE ${P9_WARNINGS})
  if(P9_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(P9_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (std::function, regex)
    # when instrumented; the plain build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# p9_library(name TYPE SHARED|STATIC|MODULE SOURCES ... ) — public headers in name/include/name/.
function(p9_library name)
  cmake_parse_arguments(ARG "" "TYPE" "SOURCES" ${ARGN})
  add_library(${name} ${ARG_TYPE} ${ARG_SOURCES})
  add_library(p9::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set_target_properties(${name} PROPERTIES OUTPUT_NAME p9_${name} CXX_VISIBILITY_PRESET default)
  p9_warnings(${name})
endfunction()

# How CTest runs a GoogleTest executable. By default one CTest test per executable, all its cases
# in one process: each process loads Mesa's llvmpipe and LLVM (about 0.35 s of CPU before the
# first case, more under the sanitizers), and 600 cases one process each spent most of the test
# phases' time starting up (docs/performance.md, "CI"). P9_TEST_PER_CASE=ON registers one CTest
# test per case instead (gtest_discover_tests), for `ctest -R Case` while working on one test;
# without it, run `build/bin/<exe> --gtest_filter=Case`.
option(P9_TEST_PER_CASE "One CTest test per GoogleTest case (slower: a process per case)" OFF)

# p9_test(name SOURCES ... LIBS ... [COST seconds]) — one GoogleTest executable registered with
# CTest. COST (about how long the executable runs) makes CTest start the long ones first, so two
# long executables do not end a parallel run one after the other.
function(p9_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Defaults for running a test binary by hand; CTest also sets the environment variables.
  target_compile_definitions(${name} PRIVATE P9_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P9_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)  # helpers every suite may use
  p9_warnings(${name})
  set(environment "P9_SOURCE_DIR=${CMAKE_SOURCE_DIR};P9_BINARY_DIR=${CMAKE_BINARY_DIR}")
  if(P9_TEST_PER_CASE)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                         PROPERTIES ENVIRONMENT "${environment}" DISCOVERY_TIMEOUT 60)
  else()
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}")
    if(ARG_COST)
      set_tests_properties(${name} PROPERTIES COST ${ARG_COST})
    endif()
  endif()
endfunction()
include(GoogleTest)
