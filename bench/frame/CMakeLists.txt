# Frame cost against llvmpipe's own fill floor, per scene, mode and size (docs/performance.md,
# "Frame cost"): `frame_bench [--scenes a,b] [--sizes WxH,...]`, ending with `ratio` lines.
add_executable(frame_bench frame_bench.cpp large_map.cpp large_map.h)
target_link_libraries(frame_bench PRIVATE p9::engine p9::shadercompile p9::shaderapi benchmark::benchmark)
target_compile_definitions(frame_bench PRIVATE P9_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P9_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(frame_bench stdshaders)
p9_warnings(frame_bench)
