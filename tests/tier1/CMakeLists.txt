p9_test(tier1_tests
  SOURCES keyvalues_parse_test.cpp keyvalues_include_test.cpp keyvalues_data_test.cpp
          keyvalues_robustness_test.cpp keyvalues2_test.cpp atomicfile_test.cpp
          fuzz_regression_test.cpp
  LIBS p9::tier1)
target_compile_definitions(tier1_tests PRIVATE P9_TIER1_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
