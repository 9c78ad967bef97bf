p9_test(bspfile_tests
  SOURCES roundtrip_test.cpp layout_test.cpp faces_test.cpp errors_test.cpp
    tree_lighting_test.cpp tree_lighting_errors_test.cpp
  LIBS p9::bspfile)
