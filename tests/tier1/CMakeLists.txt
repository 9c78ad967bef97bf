p9_test(tier1_tests
  SOURCES keyvalues_parse_test.cpp keyvalues_include_test.cpp keyvalues_data_test.cpp
          keyvalues_robustness_test.cpp keyvalues2_test.cpp atomicfile_test.cpp
          fuzz_regression_test.cpp strtools_test.cpp
  LIBS p9::tier1)
target_compile_definitions(tier1_tests PRIVATE P9_TIER1_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The interruption tests' child process (killed part-way at fault points).
add_executable(atomicfile_child atomicfile_child.cpp)
target_link_libraries(atomicfile_child PRIVATE p9::tier1)
p9_warnings(atomicfile_child)
target_compile_definitions(tier1_tests PRIVATE P9_ATOMICFILE_CHILD="$<TARGET_FILE:atomicfile_child>")
add_dependencies(tier1_tests atomicfile_child)
