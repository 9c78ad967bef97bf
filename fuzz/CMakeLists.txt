# libFuzzer targets (issue 8): one executable per parser, built only with -DP9_BUILD_FUZZERS=ON and
# clang. scripts/fuzz configures build-fuzz/ this way (with P9_SANITIZE for ASan + UBSan), builds
# the `p9_fuzzers` target and runs each fuzzer on a copy of fuzz/corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "P9_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++ (scripts/fuzz does)")
endif()

# The libraries the fuzzers reach get coverage instrumentation (-fsanitize=fuzzer-no-link); they
# are otherwise built as usual. shaderapi is linked (materialsystem needs it) but not fuzzed.
set(P9_FUZZED_LIBRARIES tier1 vmf vbsp engine filesystem bspfile studio materialsystem texturepack shadercompile)
foreach(lib ${P9_FUZZED_LIBRARIES})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_custom_target(p9_fuzzers)

# p9_fuzzer(name LIBS ...): fuzz_<name>.cpp -> bin/fuzz_<name>.
function(p9_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  p9_warnings(fuzz_${name})
  add_dependencies(p9_fuzzers fuzz_${name})
endfunction()

p9_fuzzer(keyvalues LIBS p9::tier1)
p9_fuzzer(keyvalues2 LIBS p9::tier1)
p9_fuzzer(vmf LIBS p9::vbsp)
p9_fuzzer(obj LIBS p9::engine)
p9_fuzzer(vpd LIBS p9::engine)
p9_fuzzer(manifest LIBS p9::engine p9::materialsystem p9::shaderapi)
p9_fuzzer(vmt LIBS p9::materialsystem)
p9_fuzzer(vtf LIBS p9::materialsystem)
p9_fuzzer(exr LIBS p9::texturepack)
p9_fuzzer(combo LIBS p9::shadercompile)
p9_fuzzer(validator LIBS p9::shadercompile)
p9_fuzzer(vpk LIBS p9::filesystem)
p9_fuzzer(zip LIBS p9::filesystem)
p9_fuzzer(gameinfo LIBS p9::filesystem)
p9_fuzzer(bsp LIBS p9::bspfile)

# Writes the binary seeds (VTF, EXR) with the project's own writers: run by hand when the formats
# change (`build-fuzz/bin/p9_fuzz_make_seeds fuzz/corpus`); the output is committed.
add_executable(p9_fuzz_make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp)
target_link_libraries(p9_fuzz_make_seeds PRIVATE p9::materialsystem p9::texturepack)
target_include_directories(p9_fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/materialsystem)
p9_warnings(p9_fuzz_make_seeds)

# The BSP seeds, written with bspfile's writer from the test maps (`build-fuzz/bin/p9_fuzz_make_bsp_seeds fuzz/corpus`).
add_executable(p9_fuzz_make_bsp_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_bsp_seeds.cpp)
target_link_libraries(p9_fuzz_make_bsp_seeds PRIVATE p9::bspfile)
target_include_directories(p9_fuzz_make_bsp_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/bspfile)
p9_warnings(p9_fuzz_make_bsp_seeds)

# Studio models: each file fuzzed alone and with the fixture writer's other two (fuzz_studio.h).
foreach(part mdl vvd vtx)
  p9_fuzzer(${part} LIBS p9::studio)
  target_sources(fuzz_${part} PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio/studio_writer.cpp)
  target_include_directories(fuzz_${part} PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio)
endforeach()

# VRAD's static prop lighting, matched to the tests' block model (tests/bsp/bsp_studio_fixture.h).
p9_fuzzer(vhv LIBS p9::engine p9::studio)
target_sources(fuzz_vhv PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio/studio_writer.cpp)
target_include_directories(fuzz_vhv PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio ${CMAKE_SOURCE_DIR}/tests/bsp)

# The studio seeds, written with the fixture writer (`build-fuzz/bin/p9_fuzz_make_studio_seeds fuzz/corpus`).
add_executable(p9_fuzz_make_studio_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_studio_seeds.cpp ${CMAKE_SOURCE_DIR}/tests/studio/studio_writer.cpp)
target_link_libraries(p9_fuzz_make_studio_seeds PRIVATE glm::glm)
target_include_directories(p9_fuzz_make_studio_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio ${CMAKE_SOURCE_DIR}/tests/bsp)
p9_warnings(p9_fuzz_make_studio_seeds)
