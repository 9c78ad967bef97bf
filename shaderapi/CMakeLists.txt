# shaderapi — the DX9-style device (Source: shaderapidx9) on OSMesa.
file(GLOB P9_SHADERAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(shaderapi TYPE SHARED SOURCES ${P9_SHADERAPI_SOURCES})
# nlohmann-json is public: shaderapi/tracejson.h hands out the trace's JSON objects.
target_link_libraries(shaderapi PUBLIC p9::bitmap_headers Threads::Threads nlohmann_json::nlohmann_json PRIVATE PkgConfig::OSMesa SPIRV-Tools-static ${CMAKE_DL_LIBS})
add_subdirectory(testscene)
