# parallax: the CPU reference (mathlib/parallax.h) on analytic cases, and the GLSL functions of
# stdshaders/shaders/common/parallax_correct.inc on the device against it.
p9_test(parallax_tests SOURCES reference_test.cpp LIBS p9::mathlib)

# Device tests and profile validation: the GLSL compiled in-process with the include directories
# of the shader tree and of texturepack's geometry_texel.inc.
p9_test(parallax_render_tests
  SOURCES render_test.cpp validate_test.cpp
  LIBS p9::mathlib p9::texturepack p9::shaderapi p9::shadercompile)
target_compile_definitions(parallax_render_tests PRIVATE
  P9_STDSHADERS_GLSL_DIR="${CMAKE_SOURCE_DIR}/stdshaders/shaders"
  P9_TEXTUREPACK_GLSL_DIR="${P9_TEXTUREPACK_GLSL_INCLUDE_DIR}")

# Independent ground truth: the shipped lookup (common/envmap_lookup.inc, the registers of
# stdshaders/envmapparallax.h, PackGeometry's texture) on the device against constructed answers
# and Embree (reference's RayTracer). The truth calls nothing of mathlib, the shader's C++ port
# (which texturepack loads for the edges it packs).
p9_test(parallax_truth_tests
  SOURCES truth_test.cpp
  LIBS p9::stdshaders_headers p9::materialsystem p9::reference p9::texturepack p9::shaderapi p9::shadercompile)
target_compile_definitions(parallax_truth_tests PRIVATE
  P9_STDSHADERS_GLSL_DIR="${CMAKE_SOURCE_DIR}/stdshaders/shaders"
  P9_TEXTUREPACK_GLSL_DIR="${P9_TEXTUREPACK_GLSL_INCLUDE_DIR}")
