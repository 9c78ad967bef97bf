# The compile step on a generated map of ~4,000 sides (docs/performance.md, "compile").
add_executable(compile_bench compile_bench.cpp)
target_link_libraries(compile_bench PRIVATE p9::engine benchmark::benchmark)
p9_warnings(compile_bench)
