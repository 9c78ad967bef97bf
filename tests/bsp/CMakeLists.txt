# Compiled maps (BSP) end to end: read with their pakfiles, rendered with their own baked cubemaps
# and patched materials, inspected and compared from the command line. The maps are written by the
# tests (bsp_fixture.h), with bspfile's writer, libzip and the VTF and VPK test writers.
p9_test(bsp_tests
  SOURCES bsp_map_test.cpp bsp_tradeoff_test.cpp bsp_lighting_test.cpp bsp_parallax_keys_test.cpp bsp_studio_test.cpp
  LIBS p9::engine p9::bspfile p9::filesystem p9::tradeoff p9::studio_writer
  COST 20)
add_dependencies(bsp_tests stdshaders)

# (Regexes avoid an unpaired \\[: CMake does not split a list at a ';' inside square brackets.)
# The fixture as files, for the command-line tests (each test writes its own folder first).
add_executable(make_bsp_fixture make_bsp_fixture.cpp)
target_link_libraries(make_bsp_fixture PRIVATE p9::bspfile p9::filesystem p9::materialsystem p9::studio_writer)
p9_warnings(make_bsp_fixture)
set(P9_BSP_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
set(P9_MAKE_BSP $<TARGET_FILE:make_bsp_fixture>)

p9_cli_test(NAME cli.inspect_bsp_json
  CLEAN ${P9_BSP_OUT}/inspect
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/inspect --version 21 --lzma
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/inspect/p9_box.bsp --json
  OUTPUT "\"format\": \"bsp\",[^}]*\"version\": 21"
         "\"cubemaps\": .[^a-z]*\"origin\": .[^a-z]*0,[^a-z]*0,[^a-z]*64[^a-z]*.,[^a-z]*\"size\": 16,[^a-z]*\"built\": true"
         "\"name\": \"maps/p9_box/dev/p9_floor_0_0_64\",[^}]*\"include\": \"materials/dev/p9_floor.vmt\""
         "\"\\$envmapparallaxobb1\": \"\\[0.001953125 0 0 0.5\\]\""
         "\"pakfile\": .[^{}]*materials/maps/p9_box/c0_0_64.hdr.vtf"
         "\"faces\": 6,[^}]*\"displacements\": 1"
         "\"hdr\": true,[^}]*\"convention\": \"mapbase\""
  NOT_OUTPUT "error")
p9_cli_test(NAME cli.inspect_bsp_lighting
  CLEAN ${P9_BSP_OUT}/lighting
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/lighting --lit
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/lighting/p9_box.bsp --json
  OUTPUT "\"lighting\": {[^}]*\"source\": \"hdr\",[^}]*\"faces_lit\": 5,[^}]*\"styles\": .[^0-9]*0,[^0-9]*5[^0-9]*."
  NOT_OUTPUT "error")
# The sky's faces are counted where render finds them (the pakfile, then --game), and the default
# view is the spawn point (at its origin; the camera sits 64 units above it).
p9_cli_test(NAME cli.inspect_bsp_sky_and_spawn
  CLEAN ${P9_BSP_OUT}/sky
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/sky --lit
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/sky/p9_box.bsp --game ${P9_BSP_OUT}/sky/game --json
  OUTPUT "\"sky\": {[^}]*\"name\": \"sky_day01_01\",[^}]*\"faces_found\": 5,[^}]*\"sky_camera\": true"
         "\"spawn\": {[^}]*\"classname\": \"info_player_start\",[^}]*\"origin\": .[^0-9-]*0.0,[^0-9-]*-100.0,[^0-9-]*0.0[^0-9-]*.,[^}]*\"angles\": .[^0-9-]*0.0,[^0-9-]*90.0,"
  NOT_OUTPUT "error")
p9_cli_test(NAME cli.inspect_bsp_sky_without_game
  CLEAN ${P9_BSP_OUT}/sky_nogame
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/sky_nogame --lit
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/sky_nogame/p9_box.bsp
  OUTPUT "sky: sky_day01_01, 0 of 6 faces found, no sky faces \\(never drawn\\), 3D skybox \\(sky_camera\\)"
         "default view: info_player_start .no targetname. id 42 at \\(0 -100 0\\), angles \\(0 90 0\\)")
p9_cli_test(NAME cli.render_bsp_says_its_lighting
  CLEAN ${P9_BSP_OUT}/render_lit
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/render_lit --lit
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BSP_OUT}/render_lit/p9_box.bsp --game ${P9_BSP_OUT}/render_lit/game --size 32x24
          -o ${P9_BSP_OUT}/render_lit/out.exr
  OUTPUT "world lit by the map's HDR lightmaps \\(5 faces\\)" "wrote .*out.exr"
  FILES ${P9_BSP_OUT}/render_lit/out.exr)
p9_cli_test(NAME cli.inspect_bsp_lighting_text
  CLEAN ${P9_BSP_OUT}/lighting_text
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/lighting_text --lit --version 19
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/lighting_text/p9_box.bsp
  OUTPUT "lighting: hdr, 5 faces lit, light styles 0 5 \\(only style 0 is drawn\\)")
# The parallax-key convention per sample (ReadEnvmapParallaxKeys): the VDC's keys without
# $envMapParallax; keys in the base VMT count only when --game mounts it, as render does.
p9_cli_test(NAME cli.inspect_bsp_convention_vdc
  CLEAN ${P9_BSP_OUT}/vdc
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/vdc --vdc
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/vdc/p9_box.bsp --json
  OUTPUT "\"hdr\": true,[^}]*\"convention\": \"vdc\"" "\"include_found\": false,[^}]*\"convention\": \"vdc\""
  NOT_OUTPUT "error" "warning")
p9_cli_test(NAME cli.inspect_bsp_convention_base_needs_game
  CLEAN ${P9_BSP_OUT}/base
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/base --keys-in-base
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/base/p9_box.bsp
  OUTPUT "c0_0_64 at \\(0 0 64\\), 16 px: built, LDR, HDR, parallax keys: none"
         "patches materials/dev/p9_floor.vmt, not found: its keys are not seen")
p9_cli_test(NAME cli.inspect_bsp_convention_base_with_game
  CLEAN ${P9_BSP_OUT}/base_game
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/base_game --keys-in-base
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/base_game/p9_box.bsp --game ${P9_BSP_OUT}/base_game/game --json
  OUTPUT "\"hdr\": true,[^}]*\"convention\": \"mapbase\"" "\"include_found\": true,[^}]*\"convention\": \"mapbase\""
  NOT_OUTPUT "error" "warning")
p9_cli_test(NAME cli.inspect_bsp_sheared_warns
  CLEAN ${P9_BSP_OUT}/sheared
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/sheared --sheared
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/sheared/p9_box.bsp --game ${P9_BSP_OUT}/sheared/game
  OUTPUT "pakfile materials/maps/p9_box/dev/p9_floor_0_0_64.vmt: warning: .envmapparallaxobb1 and .envmapparallaxobb2 are not orthogonal"
         "parallax keys: mapbase")
p9_cli_test(NAME cli.inspect_bsp_placeholder
  CLEAN ${P9_BSP_OUT}/placeholder
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/placeholder --placeholder --l4d2 --version 21
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/placeholder/p9_box.bsp
  OUTPUT "BSP version 21 \\(Left 4 Dead 2 header\\)" "cubemap maps/p9_box/c0_0_64 at \\(0 0 64\\), 16 px: placeholder")
# A 4-byte file that starts like a BSP: the header's own error, not "cannot open".
p9_cli_test(NAME cli.inspect_bsp_truncated
  CLEAN ${P9_BSP_OUT}/truncated.bsp
  INPUT ${P9_BSP_OUT}/truncated.bsp "VBSP"
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/truncated.bsp
  EXIT 1 OUTPUT "truncated\\.bsp: error: truncated header: 4 bytes, the header is 1036"
  NOT_OUTPUT "cannot (open|read)")
p9_cli_test(NAME cli.render_bsp_trace
  CLEAN ${P9_BSP_OUT}/render
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/render
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BSP_OUT}/render/p9_box.bsp --game ${P9_BSP_OUT}/render/game --camera-entity view_main
          --size 64x48 -o ${P9_BSP_OUT}/render/out.png --trace ${P9_BSP_OUT}/render/trace.json
  OUTPUT "wrote .*out.png" NOT_OUTPUT "error"
  FILES ${P9_BSP_OUT}/render/out.png
  FILE_MATCHES ${P9_BSP_OUT}/render/trace.json
    "\"material\": \"maps/p9_box/dev/p9_floor_0_0_64\".*\"name\": \"g_EnvmapOrigin\"")
# Without --camera a BSP starts at a player spawn; the fixture has none, so at its first info_target.
p9_cli_test(NAME cli.render_bsp_default_camera
  CLEAN ${P9_BSP_OUT}/render_default
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/render_default
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BSP_OUT}/render_default/p9_box.bsp --game ${P9_BSP_OUT}/render_default/game
          --size 64x48 -o ${P9_BSP_OUT}/render_default/out.exr
  OUTPUT "wrote .*out\\.exr \\(64x48, [0-9]+ draws, camera info_target 'view_main' id 3, linear\\)" NOT_OUTPUT "error"
  FILES ${P9_BSP_OUT}/render_default/out.exr)
p9_cli_test(NAME cli.render_bsp_placeholder_warns
  CLEAN ${P9_BSP_OUT}/render_placeholder
  BEFORE ${P9_MAKE_BSP} ${P9_BSP_OUT}/render_placeholder --placeholder
  COMMAND $<TARGET_FILE:parallax9> render ${P9_BSP_OUT}/render_placeholder/p9_box.bsp --game ${P9_BSP_OUT}/render_placeholder/game
          --size 32x24 -o ${P9_BSP_OUT}/render_placeholder/out.png
  OUTPUT "black placeholders.*maps/p9_box/c0_0_64.*--rebuild-cubemaps")
p9_cli_test(NAME cli.render_rebuild_needs_bsp
  COMMAND $<TARGET_FILE:parallax9> render ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --rebuild-cubemaps -o ${P9_BSP_OUT}/x.png
  EXIT 2 OUTPUT "--rebuild-cubemaps is for compiled maps")
p9_cli_test(NAME cli.compile_bsp_is_usage
  COMMAND $<TARGET_FILE:parallax9> compile ${P9_BSP_OUT}/x.bsp -o ${P9_BSP_OUT}/never
  EXIT 2 OUTPUT "is a compiled map \\(.bsp\\); compile takes a Hammer map"
  ABSENT ${P9_BSP_OUT}/never)
p9_cli_test(NAME cli.inspect_bsp_windings_is_usage
  COMMAND $<TARGET_FILE:parallax9> inspect ${P9_BSP_OUT}/x.bsp --windings
  EXIT 2 OUTPUT "--windings lists a VMF's brushes")
