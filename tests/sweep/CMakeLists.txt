# `parallax9 sweep` (issue 28): plan, run and merge against `parallax9 tradeoff` in one process,
# jobs killed and failing, nonsense plan lines, two jobs sharing a cache. The test runs the tool as
# child processes.
p9_test(sweep_tests
  SOURCES sweep_test.cpp
  LIBS nlohmann_json::nlohmann_json
  COST 60)
target_compile_definitions(sweep_tests PRIVATE P9_PARALLAX9="$<TARGET_FILE:parallax9>" P9_MAKE_BSP_FIXTURE="$<TARGET_FILE:make_bsp_fixture>")
add_dependencies(sweep_tests parallax9 make_bsp_fixture)
# Under the sanitizers only the fault cases run (a killed job, a map that fails, nonsense plan
# lines: the shard and plan code paths). The equality cases render every row twice, in tradeoff
# and in the jobs, which took 213 s under ASan against 45 s for the whole suite in the GCC run,
# where they all run (CI's 20-minute budget, docs/performance.md "CI").
if(P9_SANITIZE AND NOT P9_TEST_PER_CASE)
  set_property(TEST sweep_tests APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=SweepTest.Killed*:SweepTest.MapThatFails*:SweepTest.Nonsense*")
endif()

# The multi-map camera rule tradeoff and sweep plan share: each map takes the named cameras it has
# (box_room has no view_hall, two_rooms has it); a name that no map has is the error, naming it and
# each map's cameras.
set(P9_SWEEP_CLI_OUT ${CMAKE_BINARY_DIR}/sweep_tests/cli)
p9_cli_test(NAME tradeoff_cameras_per_map
  CLEAN ${P9_SWEEP_CLI_OUT}/per_map
  COMMAND $<TARGET_FILE:parallax9> tradeoff ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf ${CMAKE_SOURCE_DIR}/scenes/two_rooms.vmf
          --game ${CMAKE_SOURCE_DIR}/scenes/game --camera-entity view_hall --camera-entity view_corner --cubemap-sizes 8 --size 40x30
          --frames 0 --out ${P9_SWEEP_CLI_OUT}/per_map
  OUTPUT "box_room view_corner cubemap 8 none" "two_rooms view_hall cubemap 8 none"
  NOT_OUTPUT "error:|box_room view_hall|two_rooms view_corner")
p9_cli_test(NAME tradeoff_camera_no_map_has EXIT 1
  CLEAN ${P9_SWEEP_CLI_OUT}/no_map_has
  COMMAND $<TARGET_FILE:parallax9> tradeoff ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf ${CMAKE_SOURCE_DIR}/scenes/two_rooms.vmf
          --game ${CMAKE_SOURCE_DIR}/scenes/game --camera-entity view_hall --camera-entity cam_nowhere --cubemap-sizes 8 --size 40x30
          --frames 10 --warmup 0 --out ${P9_SWEEP_CLI_OUT}/no_map_has
  OUTPUT "error: no map has a camera entity named 'cam_nowhere' .*box_room.vmf: camera entities: .*two_rooms.vmf: camera entities: ")
p9_cli_test(NAME sweep_plan_camera_no_map_has EXIT 1
  CLEAN ${P9_SWEEP_CLI_OUT}/plan_no_map_has
  COMMAND $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf ${CMAKE_SOURCE_DIR}/scenes/two_rooms.vmf
          --game ${CMAKE_SOURCE_DIR}/scenes/game --camera-entity view_hall --camera-entity cam_nowhere -o ${P9_SWEEP_CLI_OUT}/plan_no_map_has.jsonl
  OUTPUT "error: no map has a camera entity named 'cam_nowhere'" "sweep plan: error: no plan written"
  ABSENT ${P9_SWEEP_CLI_OUT}/plan_no_map_has.jsonl)
# A folder of maps: every .vmf under it, sorted, each with the cameras it has.
p9_cli_test(NAME sweep_plan_folder
  CLEAN ${P9_SWEEP_CLI_OUT}/folder.jsonl
  COMMAND $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes --game ${CMAKE_SOURCE_DIR}/scenes/game --camera-entity view_hall
          --camera-entity view_box --cubemap-sizes 8,16 -o ${P9_SWEEP_CLI_OUT}/folder.jsonl
  OUTPUT "wrote 3 jobs .3 maps." "each job up to 12 rows .2 cubemap sizes x 6 modes x 1 blends., 2 reference images ray-traced and about 300 frames of 320x240"
         "in all up to 36 rows, 900 frames .69.1 Mpixel."
  FILE_MATCHES ${P9_SWEEP_CLI_OUT}/folder.jsonl "\"index\":0,\"map\":\"[^\"]*/props_room.vmf\".*\"view\":\"view_box\""
               ${P9_SWEEP_CLI_OUT}/folder.jsonl "\"index\":1,\"map\":\"[^\"]*/split_rooms.vmf\".*\"view\":\"view_hall\""
               ${P9_SWEEP_CLI_OUT}/folder.jsonl "\"index\":2,\"map\":\"[^\"]*/two_rooms.vmf\".*\"view\":\"view_hall\"")

# The Slurm test (needs root, slurm-wlm and munge): built always, registered with CTest only with
# -DP9_SLURM_TESTS=ON; scripts/test runs it when P9_SLURM_TESTS=1 (docs/sweep.md).
option(P9_SLURM_TESTS "Register the test that starts a local Slurm cluster (root)" OFF)
add_executable(sweep_slurm_tests sweep_slurm_test.cpp)
target_link_libraries(sweep_slurm_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(sweep_slurm_tests PRIVATE P9_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" P9_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
  P9_PARALLAX9="$<TARGET_FILE:parallax9>")
target_include_directories(sweep_slurm_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
p9_warnings(sweep_slurm_tests)
add_dependencies(sweep_slurm_tests parallax9)
if(P9_SLURM_TESTS)
  add_test(NAME sweep_slurm_tests COMMAND sweep_slurm_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(sweep_slurm_tests PROPERTIES ENVIRONMENT "P9_SOURCE_DIR=${CMAKE_SOURCE_DIR};P9_BINARY_DIR=${CMAKE_BINARY_DIR}")
endif()

# A cubemap size listed twice would measure the same rows twice (and make the merge's blocks
# ambiguous): a usage error, in tradeoff and sweep plan alike.
p9_cli_test(NAME sweep_plan_size_twice EXIT 2
  CLEAN ${P9_SWEEP_CLI_OUT}/size_twice.jsonl
  COMMAND $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --cubemap-sizes 16,32,16 -o ${P9_SWEEP_CLI_OUT}/size_twice.jsonl
  OUTPUT "parallax9 sweep plan: error: --cubemap-sizes '16,32,16' is not a list of sizes 1..2048 separated by commas, each once"
  ABSENT ${P9_SWEEP_CLI_OUT}/size_twice.jsonl)

# The job index from the engine's variable when --index is not given: Kubernetes' (job 0 runs) and
# Slurm's out of range (named, with the variable it came from).
p9_cli_test(NAME sweep_run_index_from_kubernetes
  CLEAN ${P9_SWEEP_CLI_OUT}/k8s
  BEFORE $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
         --cubemap-sizes 8 --size 40x30 -o ${P9_SWEEP_CLI_OUT}/k8s/plan.jsonl
  COMMAND ${CMAKE_COMMAND} -E env --unset=SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=0
          $<TARGET_FILE:parallax9> sweep run ${P9_SWEEP_CLI_OUT}/k8s/plan.jsonl --out ${P9_SWEEP_CLI_OUT}/k8s
  OUTPUT "sweep run: job 0 .[^)]*box_room.vmf view_main. done"
  FILES ${P9_SWEEP_CLI_OUT}/k8s/shards/0/shard.json ${P9_SWEEP_CLI_OUT}/k8s/shards/0/report.json)
p9_cli_test(NAME sweep_run_index_from_slurm_out_of_range EXIT 2
  CLEAN ${P9_SWEEP_CLI_OUT}/slurm_index
  BEFORE $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf --game ${CMAKE_SOURCE_DIR}/scenes/game
         --cubemap-sizes 8 --size 40x30 -o ${P9_SWEEP_CLI_OUT}/slurm_index/plan.jsonl
  COMMAND ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=3 $<TARGET_FILE:parallax9> sweep run ${P9_SWEEP_CLI_OUT}/slurm_index/plan.jsonl
          --out ${P9_SWEEP_CLI_OUT}/slurm_index
  OUTPUT "parallax9 sweep run: error: .SLURM_ARRAY_TASK_ID '3' is not a job of '[^']*plan.jsonl' .0..0."
  ABSENT ${P9_SWEEP_CLI_OUT}/slurm_index/shards)
p9_cli_test(NAME sweep_run_no_index EXIT 2
  CLEAN ${P9_SWEEP_CLI_OUT}/no_index
  BEFORE $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf -o ${P9_SWEEP_CLI_OUT}/no_index/plan.jsonl
  COMMAND ${CMAKE_COMMAND} -E env --unset=SLURM_ARRAY_TASK_ID --unset=JOB_COMPLETION_INDEX
          $<TARGET_FILE:parallax9> sweep run ${P9_SWEEP_CLI_OUT}/no_index/plan.jsonl --out ${P9_SWEEP_CLI_OUT}/no_index
  OUTPUT "error: no job index: give --index I, or run under a Slurm job array")

# scripts/sweep-local end to end with xargs -P (GNU parallel is optional): every job, then the merge.
p9_cli_test(NAME sweep_local_xargs
  CLEAN ${P9_SWEEP_CLI_OUT}/local
  BEFORE $<TARGET_FILE:parallax9> sweep plan ${CMAKE_SOURCE_DIR}/scenes/box_room.vmf ${CMAKE_SOURCE_DIR}/scenes/two_rooms.vmf
         --game ${CMAKE_SOURCE_DIR}/scenes/game --cubemap-sizes 8 --size 40x30 --frames 0 -o ${P9_SWEEP_CLI_OUT}/local/plan.jsonl
  COMMAND ${CMAKE_COMMAND} -E env P9_SWEEP_RUNNER=xargs P9_PARALLAX9=$<TARGET_FILE:parallax9>
          ${CMAKE_SOURCE_DIR}/scripts/sweep-local ${P9_SWEEP_CLI_OUT}/local/plan.jsonl ${P9_SWEEP_CLI_OUT}/local/out -j 2
  OUTPUT "sweep-local: 2 jobs, 2 at a time" "running them with xargs" "sweep merge: 2 shards into"
  NOT_OUTPUT "error:"
  FILES ${P9_SWEEP_CLI_OUT}/local/out/report.json ${P9_SWEEP_CLI_OUT}/local/out/contact_sheet.png)
