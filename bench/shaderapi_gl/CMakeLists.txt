add_executable(bench_shaderapi_gl shaderapi_gl_bench.cpp)
target_link_libraries(bench_shaderapi_gl PRIVATE p9::shaderapi p9::shadercompile p9::testscene benchmark::benchmark)
p9_warnings(bench_shaderapi_gl)
