p9_test(materialsystem_tests
  SOURCES vtf_test.cpp texture_test.cpp imagefiles_test.cpp cubemap_test.cpp dxt_test.cpp filesystem_lookup_test.cpp
  LIBS p9::materialsystem p9::bitmap)
# imagefiles_test.cpp checks the cube conversions, which are private to the library;
# filesystem_lookup_test.cpp writes VPKs with the filesystem tests' writer.
target_include_directories(materialsystem_tests PRIVATE ${CMAKE_SOURCE_DIR}/materialsystem/src ${CMAKE_SOURCE_DIR}/tests/filesystem)

# Device sampling of uploaded textures; GLSL shaders are compiled by shadercompile (glslang).
p9_test(materialsystem_render_tests
  SOURCES render_test.cpp
  LIBS p9::materialsystem p9::shadercompile)

# VMT reading (files on disk, no device).
p9_test(materialsystem_vmt_tests
  SOURCES vmt_test.cpp
  LIBS p9::materialsystem)
target_include_directories(materialsystem_vmt_tests PRIVATE ${CMAKE_SOURCE_DIR}/materialsystem/src)

# Materials and the shader system: the test shader library is loaded at run time.
add_subdirectory(shaderlib)
p9_test(materialsystem_material_tests
  SOURCES material_test.cpp
  LIBS p9::materialsystem p9::bitmap)
add_dependencies(materialsystem_material_tests p9_test_shaders)
target_compile_definitions(materialsystem_material_tests PRIVATE
  P9_TEST_SHADER_LIBRARY="$<TARGET_FILE:p9_test_shaders>")

# `parallax9 material`: patches and fallbacks resolved, JSON shape, missing material exit 1.
set(P9_MATERIAL_GAME ${CMAKE_CURRENT_SOURCE_DIR}/data/game)
p9_cli_test(NAME cli.material_json
  COMMAND $<TARGET_FILE:parallax9> material maps/room/DEV_MEASUREGENERIC01B_0_0_48 --game ${P9_MATERIAL_GAME} --json
  OUTPUT "\"shader\": \"LightmappedGeneric\",\n  \"implemented\": true,.*\"\\$envmap\": \"maps/room/c0_0_48\",\n    \"\\$envmaptint\": \"{128 128 128}\".*\"files\": \\[\n[^\n]*dev_measuregeneric01b_0_0_48.vmt\",\n[^\n]*DEV/dev_measuregeneric01b.vmt\"")
p9_cli_test(NAME cli.material_implemented_by_library
  COMMAND $<TARGET_FILE:parallax9> material test/tint --game ${CMAKE_CURRENT_SOURCE_DIR}/data/game --shaders $<TARGET_FILE:p9_test_shaders> --json
  OUTPUT "\"shader\": \"TestTint\",[^}]*\"implemented\": true")
p9_cli_test(NAME cli.material_missing
  COMMAND $<TARGET_FILE:parallax9> material dev/none --game ${P9_MATERIAL_GAME}
  EXIT 1 OUTPUT "materials/dev/none.vmt: error: material 'dev/none' not found")
