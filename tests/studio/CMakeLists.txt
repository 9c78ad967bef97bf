# The studio model fixture writer (a library the engine's tests link too: models in pakfiles and
# game folders) and the readers' tests.
add_library(studio_writer STATIC studio_writer.cpp)
add_library(p9::studio_writer ALIAS studio_writer)
target_include_directories(studio_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(studio_writer PUBLIC glm::glm)
p9_warnings(studio_writer)

p9_test(studio_tests
  SOURCES reader_test.cpp errors_test.cpp drawmesh_test.cpp load_test.cpp
  LIBS p9::studio p9::studio_writer)
