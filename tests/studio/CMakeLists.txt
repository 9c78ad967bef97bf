# The studio model fixture writer (a library the engine's tests link too: models in pakfiles and
# game folders) and the readers' tests.
add_library(studio_writer STATIC studio_writer.cpp)
add_library(p9::studio_writer ALIAS studio_writer)
target_include_directories(studio_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(studio_writer PUBLIC glm::glm)
p9_warnings(studio_writer)

p9_test(studio_tests
  SOURCES reader_test.cpp errors_test.cpp drawmesh_test.cpp load_test.cpp layout_test.cpp
  LIBS p9::studio p9::studio_writer)

# `parallax9 inspect MODEL.mdl` (docs/studio.md): the fixtures as files, written by each test first.
add_executable(make_studio_fixture make_studio_fixture.cpp)
target_link_libraries(make_studio_fixture PRIVATE p9::studio_writer)
p9_warnings(make_studio_fixture)
set(P9_STUDIO_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
set(P9_MAKE_STUDIO $<TARGET_FILE:make_studio_fixture>)
p9_cli_test(NAME cli.inspect_mdl_json
  CLEAN ${P9_STUDIO_OUT}/json
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/json
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/json/game/models/test/twoparts.mdl --game ${P9_STUDIO_OUT}/json/game --json
  OUTPUT "\"format\": \"mdl\",[^}]*\"version\": 48,[^}]*\"name\": \"test/twoparts.mdl\",[^}]*\"checksum\": 305441741,[^}]*\"flags\": 16,[^}]*\"bones\": 1,"
         "\"bounds\": .[^a-z]*-16.0,[^a-z]*-16.0,[^a-z]*-16.0[^a-z]*16.0,[^a-z]*16.0,[^a-z]*28.0[^a-z]*\"bodyparts\""
         "\"name\": \"body\",[^a-z]*\"models\": .[^a-z]*\"name\": \"cube\",[^{}]*\"vertices\": 24,[^{}]*\"triangles\": 12,[^{}]*\"meshes\"[^{}]*.[^{}]*\"material\": 0,[^{}]*\"triangles\": 12"
         "\"name\": \"hat\",[^{}]*\"vertices\": 24,[^{}]*\"triangles\": 12,[^{}]*\"meshes\"[^{}]*.[^{}]*\"material\": 1,"
         "\"name\": \"none\",[^{}]*\"vertices\": 0,[^{}]*\"triangles\": 0"
         "\"materials\": .[^a-z]*\"materials/models/test/cube.vmt\",[^a-z]*\"materials/models/test/hat.vmt\",[^{}]*.[^{}]*\"name\": \"cube_red\",[^{}]*\"missing\": true"
         "\"skins\": 2"
         "warning: material 'cube_red' is in none of the 1 \\$cdmaterials folders"
  NOT_OUTPUT "error")
p9_cli_test(NAME cli.inspect_mdl_text
  CLEAN ${P9_STUDIO_OUT}/text
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/text
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/text/game/models/test/twoparts.mdl
  OUTPUT "studio model 'test/twoparts.mdl', version 48, checksum 305441741, flags 0x10, 1 bones, 2 body parts, 3 textures, 2 skins"
         "bounds \\(-16 -16 -16\\) to \\(16 16 28\\)"
         "model 0 'cube': 24 vertices, 12 triangles, 1 meshes"
         "material 0: materials/models/test/cube.vmt"
         "material 2: cube_red \\(missing\\)"
  NOT_OUTPUT "error")
p9_cli_test(NAME cli.inspect_mdl_siblings_from_game
  CLEAN ${P9_STUDIO_OUT}/lone
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/lone
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/lone/lone/models/test/twoparts.mdl --game ${P9_STUDIO_OUT}/lone/game
  OUTPUT "model 0 'hat': 24 vertices, 12 triangles" "material 1: materials/models/test/hat.vmt"
  NOT_OUTPUT "error")
p9_cli_test(NAME cli.inspect_mdl_without_siblings
  CLEAN ${P9_STUDIO_OUT}/nosiblings
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/nosiblings
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/nosiblings/lone/models/test/twoparts.mdl
  EXIT 1
  OUTPUT "models/test/twoparts.vvd: error: not found in the game's search paths")
p9_cli_test(NAME cli.inspect_mdl_checksum_mismatch
  CLEAN ${P9_STUDIO_OUT}/mismatch
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/mismatch
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/mismatch/mismatch/models/test/cube.mdl --json
  EXIT 1
  OUTPUT "models/test/cube.mdl: error: checksums differ: models/test/cube.mdl has 305441741, models/test/cube.vvd has 7, models/test/cube.dx90.vtx has 305441741"
  NOT_OUTPUT "\"format\"")
p9_cli_test(NAME cli.inspect_mdl_bad_file
  CLEAN ${P9_STUDIO_OUT}/bad
  BEFORE ${P9_MAKE_STUDIO} ${P9_STUDIO_OUT}/bad
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/bad/bad/models/test/garbage.mdl
  EXIT 1
  OUTPUT "models/test/garbage.mdl: error: not a Source model \\(the file does not start with \"IDST\"\\)")
p9_cli_test(NAME cli.inspect_mdl_missing_file
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_STUDIO_OUT}/none/models/x.mdl
  EXIT 1
  OUTPUT "none/models/x.mdl: error: cannot read: no such file")
