# The bundled scenes (scenes/*.vmf and their game directory scenes/game/, written by
# scenes/generate.py; scenes/README.md): each compiles with no errors or warnings, every cubemap
# sample gets the parallax mode the scene is made for, `parallax9 inspect` sees the solids and
# sides the generator wrote, and every material and model a scene names resolves in scenes/game.
# Run from the repository root with relative paths, as a user would.

# p9_scene(MAP SUMMARY COMPILE_SUMMARY "SAMPLE: MODE"...)
#   SUMMARY: inspect's counts ("E entities, S solids (S compiled), N sides, C cubemap samples")
#   COMPILE_SUMMARY: compile's ("B brushes, C cubemap samples, G geometry rows, P patched materials")
function(p9_scene map summary compile_summary)
  string(REPLACE "(" "\\(" summary_re "${summary}")
  string(REPLACE ")" "\\)" summary_re "${summary_re}")
  string(JOIN ".*" samples_re ${ARGN})
  p9_cli_test(NAME scenes.compile.${map} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    CLEAN ${CMAKE_CURRENT_BINARY_DIR}/scenes_${map}
    COMMAND $<TARGET_FILE:parallax9> compile scenes/${map}.vmf --game scenes/game -o ${CMAKE_CURRENT_BINARY_DIR}/scenes_${map}
    # Compile exits 0 after skipping bad solids (it prints "done with N errors"), so the output decides too.
    OUTPUT "scenes/${map}\\.vmf: ${compile_summary}.*maps/${map}\\.json.*${samples_re}"
    NOT_OUTPUT "error|warning|forced"
    FILES ${CMAKE_CURRENT_BINARY_DIR}/scenes_${map}/maps/${map}.json)
  p9_cli_test(NAME scenes.inspect.${map} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMAND $<TARGET_FILE:parallax9> inspect scenes/${map}.vmf
    OUTPUT "scenes/${map}\\.vmf: ${summary_re}, 0 errors, 0 warnings"
    NOT_OUTPUT "error:|warning:|\\(forced\\)")
  p9_cli_test(NAME scenes.materials.${map} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_files.sh $<TARGET_FILE:parallax9> scenes/game scenes/${map}.vmf
    OUTPUT "^ok: " NOT_OUTPUT "error|missing|resolve")
endfunction()

p9_scene(box_room "9 entities, 7 solids (7 compiled), 42 sides, 1 cubemap samples"
  "7 brushes, 1 cubemap samples, 0 geometry rows, 1 patched materials"
  "c-128_64_64: aabb")
p9_scene(rotated_room "8 entities, 7 solids (7 compiled), 42 sides, 1 cubemap samples"
  "7 brushes, 1 cubemap samples, 0 geometry rows, 1 patched materials"
  "c-143_-9_64: obb")
p9_scene(hex_room "8 entities, 9 solids (9 compiled), 60 sides, 1 cubemap samples"
  "9 brushes, 1 cubemap samples, 1 geometry rows, 1 patched materials"
  "c80_-64_64: convex")
p9_scene(l_room "9 entities, 15 solids (15 compiled), 90 sides, 1 cubemap samples"
  "15 brushes, 1 cubemap samples, 2 geometry rows, 1 patched materials"
  "c-208_-176_64: concave")
p9_scene(curved_corridor "13 entities, 17 solids (17 compiled), 102 sides, 3 cubemap samples"
  "17 brushes, 3 cubemap samples, 0 geometry rows, 3 patched materials"
  "c-199_-334_64: obb" "c123_-149_64: obb" "c308_172_64: obb")
p9_scene(props_room "16 entities, 15 solids (15 compiled), 90 sides, 2 cubemap samples"
  "15 brushes, 2 cubemap samples, 0 geometry rows, 2 patched materials"
  "c-224_64_96: aabb" "c224_-64_96: aabb")
# One floor face across both rooms: the compiler patches it once, with the nearer sample (the hall's).
p9_scene(two_rooms "12 entities, 14 solids (14 compiled), 84 sides, 2 cubemap samples"
  "14 brushes, 2 cubemap samples, 0 geometry rows, 1 patched materials"
  "c256_256_128: aabb" "c848_256_96: aabb")
# Issue 26's materials: four masked / fresnel floor materials, a bumped wall and a WorldVertexTransition mound (patched once each), a striped prop.
p9_scene(materials_room "8 entities, 11 solids (11 compiled), 66 sides, 1 cubemap samples"
  "11 brushes, 1 cubemap samples, 0 geometry rows, 6 patched materials"
  "c-64_64_64: aabb")

# Each room its own floor face, each patched with its own room's sample.
p9_scene(split_rooms "11 entities, 15 solids (15 compiled), 90 sides, 2 cubemap samples"
  "15 brushes, 2 cubemap samples, 0 geometry rows, 2 patched materials"
  "c256_256_128: aabb" "c848_256_96: aabb")

# The props' models: every `usemtl` names an installed material with its texture.
p9_cli_test(NAME scenes.materials.models WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_files.sh $<TARGET_FILE:parallax9> scenes/game
    scenes/game/models/parallax9/sphere.obj scenes/game/models/parallax9/box.obj scenes/game/models/parallax9/torus.obj
    scenes/game/models/parallax9/sphere_striped.obj
  OUTPUT "^ok: 4 materials" NOT_OUTPUT "error|missing|resolve")
