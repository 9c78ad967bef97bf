# reference — the ray-traced reflection reference (Embree) and the CPU cube sampler the accuracy
# tools (`parallax9 tradeoff`) compare the raster reflections against.
p9_library(reference TYPE SHARED SOURCES src/capture.cpp src/cubesampler.cpp src/oracle.cpp src/raytracer.cpp src/reference.cpp)
target_link_libraries(reference PUBLIC p9::engine p9::shaderapi glm::glm PRIVATE embree OpenImageIO::OpenImageIO)

# The tradeoff run (timing, reference error, validator cost). Static: it links shadercompile (a
# static library), which the shared reference library must not carry.
p9_library(tradeoff TYPE STATIC SOURCES src/tradeoff.cpp src/tradeoffjobs.cpp src/tradeofforacle.cpp src/tradeoffseams.cpp src/tradeoffshape.cpp)
target_link_libraries(tradeoff PUBLIC p9::reference p9::bitmap nlohmann_json::nlohmann_json PRIVATE p9::shadercompile)
target_compile_definitions(tradeoff PRIVATE P9_TRADEOFF_STDSHADERS_DIR="${CMAKE_SOURCE_DIR}/stdshaders/shaders"
  P9_TRADEOFF_TEXTUREPACK_GLSL_DIR="${P9_TEXTUREPACK_GLSL_INCLUDE_DIR}" P9_TRADEOFF_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
