include(P9Shaders)
# A shader library built only for tests: a third party's shader and per-instance command, added
# through IShaderDLL and RegisterInstanceCommand alone. Its shader archives sit beside it in
# lib/p9_test_shaders/, as a shipped library's would.
p9_compile_shaders(TARGET p9_test_shaders_programs
  SOURCES test_tint_vs30.glsl test_tint_ps30.glsl
  OUTPUT_DIR ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/p9_test_shaders)
add_library(p9_test_shaders MODULE test_shaders.cpp)
target_link_libraries(p9_test_shaders PRIVATE p9::materialsystem p9::shaderapi p9::shadercompile)
add_dependencies(p9_test_shaders p9_test_shaders_programs)
p9_warnings(p9_test_shaders)
