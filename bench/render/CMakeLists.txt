# Frame time per correction mode at 1280x720 on the default scene (docs/performance.md, "render").
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE p9::engine benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE P9_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P9_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(render_bench stdshaders)
p9_warnings(render_bench)
