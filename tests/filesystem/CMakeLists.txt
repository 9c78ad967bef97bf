# filesystem: zip, VPK, gameinfo.txt and search paths (tests/filesystem/data: ValvePak's test VPKs,
# MIT, LICENSE-ValvePak.txt).
p9_test(filesystem_tests
  SOURCES zip_test.cpp vpk_test.cpp gameinfo_test.cpp filesystem_test.cpp
  LIBS p9::filesystem)
target_compile_definitions(filesystem_tests PRIVATE P9_FILESYSTEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
