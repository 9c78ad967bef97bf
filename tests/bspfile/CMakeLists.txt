p9_test(bspfile_tests
  SOURCES roundtrip_test.cpp layout_test.cpp faces_test.cpp errors_test.cpp
    tree_lighting_test.cpp tree_lighting_errors_test.cpp lzma_test.cpp
  LIBS p9::bspfile)
target_include_directories(bspfile_tests PRIVATE ${CMAKE_SOURCE_DIR}/bspfile/src)  # lzma_codec.h
