# Every folder under tests/ with a CMakeLists.txt is one library's tests.
include(P9CliTest)
# P9_EXCLUDE_TEST_DIRS (folder names) leaves some out of a local build while they are edited.
set(P9_EXCLUDE_TEST_DIRS "" CACHE STRING "Test folders to leave out of this build")
file(GLOB P9_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${P9_TEST_DIRS})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name IN_LIST P9_EXCLUDE_TEST_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
