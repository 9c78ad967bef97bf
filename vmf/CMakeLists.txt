# vmf — Hammer's map source format as plain data (Source: utils/vbsp map.cpp over utils/common
# chunkfile), read through tier1's KeyValues. The compile step (vbsp/) and the engine's entity
# readers both start from it.
p9_library(vmf TYPE SHARED SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/vmf.cpp)
target_link_libraries(vmf PUBLIC p9::tier1 glm::glm)
