# The limits of issue 8 (docs/robustness.md "Limits"): many-sided brushes, 10,000-brush maps, 2048
# cubemap samples, non-finite and huge map values, truncated files, deep and huge KeyValues/DMX,
# 4096x4096 textures and textures too large to load — each handled or refused with a message.
p9_test(limits_tests
  SOURCES limits_test.cpp fuzz_regression_test.cpp
  LIBS p9::engine p9::materialsystem p9::shaderapi p9::bitmap p9::tier1
  COST 15)
target_include_directories(limits_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/materialsystem)  # vtf_writer.h
