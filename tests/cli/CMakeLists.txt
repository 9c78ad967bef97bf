# The command line's error style and exit codes (issue 8, docs/robustness.md "Error style"): every
# subcommand run on bad input — missing, empty, binary and truncated files, bad option values,
# unknown and missing options, an output folder that cannot be made. Runs the built `parallax9`.
p9_test(cli_tests
  SOURCES cli_errors_test.cpp
  LIBS p9::tier1)
target_compile_definitions(cli_tests PRIVATE P9_CLI="$<TARGET_FILE:parallax9>"
  P9_CLI_ENGINE_DATA="${CMAKE_SOURCE_DIR}/tests/engine/data" P9_CLI_SCENES="${CMAKE_SOURCE_DIR}/scenes"
  P9_CLI_SHADERS="${CMAKE_SOURCE_DIR}/tests/shadercompile/shaders")
add_dependencies(cli_tests parallax9)
