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

# p9_test(name SOURCES ... LIBS ...) — one GoogleTest executable registered with CTest.
function(p9_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Defaults for running a test binary by hand; CTest also sets the environment variables.
  target_compile_definitions(${name} PRIVATE P9_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P9_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
  p9_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "P9_SOURCE_DIR=${CMAKE_SOURCE_DIR};P9_BINARY_DIR=${CMAKE_BINARY_DIR}"
                       DISCOVERY_TIMEOUT 60)
endfunction()
include(GoogleTest)
