# mathlib — double-precision geometry shared by the tools and tests (Source: mathlib). For now the
# CPU reference of the parallax-correction shader functions (docs/parallax.md).
p9_library(mathlib TYPE SHARED SOURCES src/parallax.cpp)
target_link_libraries(mathlib PUBLIC glm::glm)
