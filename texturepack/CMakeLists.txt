# texturepack — the geometry texture that carries convex planes and concave triangles per cubemap
# sample to the shaders (layout, packing, precision, EXR I/O, CPU mirror of the shader fetch).
set(P9_GEOMETRY_TEXEL_INC_FILE ${CMAKE_CURRENT_SOURCE_DIR}/include/texturepack/geometry_texel.inc)
# The GLSL include's text is embedded from the same file C++ includes, so both sides have one
# definition; editing the file re-runs this step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${P9_GEOMETRY_TEXEL_INC_FILE})
file(READ ${P9_GEOMETRY_TEXEL_INC_FILE} P9_GEOMETRY_TEXEL_INC)
configure_file(src/glsl_include.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/glsl_include.cpp @ONLY)

file(GLOB P9_TEXTUREPACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(texturepack TYPE SHARED SOURCES ${P9_TEXTUREPACK_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/glsl_include.cpp)
# tier1: the one atomic writer (StagedFiles) for EXR files.
target_link_libraries(texturepack PUBLIC glm::glm PRIVATE p9::tier1 p9::mathlib OpenEXR::OpenEXR)
# mathlib: the edges of a convex row (ConvexEdges), which the convex clamp needs.

# Where shader sources find `#include "texturepack/geometry_texel.inc"` (an include directory for
# the GLSL compiler), as a variable and as a property of the target.
set(P9_TEXTUREPACK_GLSL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include CACHE INTERNAL "GLSL include directory of texturepack/geometry_texel.inc")
set_target_properties(texturepack PROPERTIES P9_GLSL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
