# CPU tests: packing, limits, precision, EXR files.
p9_test(texturepack_tests
  SOURCES pack_test.cpp fetch_test.cpp precision_test.cpp exr_test.cpp exr_robustness_test.cpp
  LIBS p9::texturepack OpenEXR::OpenEXR)
# materialsystem's headers only, to static_assert the header modes against p9::ParallaxMode.
target_include_directories(texturepack_tests PRIVATE $<TARGET_PROPERTY:materialsystem,INTERFACE_INCLUDE_DIRECTORIES>)

# Device tests: the GLSL fetch through geometry_texel.inc against the CPU mirror (shadercompile
# compiles the GLSL).
p9_test(texturepack_render_tests
  SOURCES render_test.cpp
  LIBS p9::texturepack p9::shaderapi p9::shadercompile)
