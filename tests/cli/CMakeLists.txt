# The command line's error style and exit codes (issue 8, docs/robustness.md "Error style"): every
# subcommand run on bad input — missing, empty, binary and truncated files, bad option values,
# unknown and missing options, an output folder that cannot be made. Runs the built `parallax9`.
p9_test(cli_tests
  SOURCES cli_errors_test.cpp
  LIBS p9::tier1
  COST 60)
target_compile_definitions(cli_tests PRIVATE P9_CLI="$<TARGET_FILE:parallax9>"
  P9_CLI_ENGINE_DATA="${CMAKE_SOURCE_DIR}/tests/engine/data" P9_CLI_SCENES="${CMAKE_SOURCE_DIR}/scenes"
  P9_CLI_SHADERS="${CMAKE_SOURCE_DIR}/tests/shadercompile/shaders")
add_dependencies(cli_tests parallax9)

# The command-test driver (cmake/P9CheckCommand.cmake) itself: each kind of expectation fails when it
# does not hold. Each case writes a script whose one expectation is false about `cmake -E echo`,
# and a test runs it expecting the driver to fail (exit 1) and name that expectation.
set(P9_DRIVER_ECHO ${CMAKE_COMMAND} -E echo hello)
# p9_driver_case(NAME EXPECTED_MESSAGE COMMAND ... expectation...)
function(p9_driver_case name expected)
  p9_cli_test(NAME cli_driver_case.${name} SCRIPT_ONLY ${ARGN})
  p9_cli_test(NAME cli_driver.rejects_${name}
    COMMAND ${CMAKE_COMMAND} -P ${CMAKE_BINARY_DIR}/cli_tests/cli_driver_case.${name}.cmake
    EXIT 1 OUTPUT "${expected}")
endfunction()
p9_driver_case(exit "FAILED: exit status 0, expected 3" COMMAND ${P9_DRIVER_ECHO} EXIT 3)
p9_driver_case(nonzero_exit "FAILED: exit status 1, expected 0" COMMAND ${CMAKE_COMMAND} -E false)
p9_driver_case(output "FAILED: output does not match: goodbye" COMMAND ${P9_DRIVER_ECHO} OUTPUT goodbye)
p9_driver_case(not_output "FAILED: output matches what it must not: hel\\+o \\(\"hello\"\\)"
  COMMAND ${P9_DRIVER_ECHO} NOT_OUTPUT "hel+o")
p9_driver_case(files "FAILED: file not written: [^\n]*never_written"
  COMMAND ${P9_DRIVER_ECHO} FILES ${CMAKE_CURRENT_BINARY_DIR}/never_written)
p9_driver_case(file_matches "FAILED: [^\n]*cli_errors_test.cpp does not match"
  COMMAND ${P9_DRIVER_ECHO} FILE_MATCHES ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors_test.cpp "no such text here")
p9_driver_case(absent "FAILED: file written although it must not be"
  COMMAND ${P9_DRIVER_ECHO} ABSENT ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
p9_driver_case(before "the step before the command exited 1"
  COMMAND ${P9_DRIVER_ECHO} BEFORE ${CMAKE_COMMAND} -E false)
# Commands run without a shell: a redirection is refused, not passed on as an argument.
p9_driver_case(shell_redirect "the shell metacharacter argument \">\""
  COMMAND ${P9_DRIVER_ECHO} > ${CMAKE_CURRENT_BINARY_DIR}/never_written)
p9_driver_case(shell_pipe "the shell metacharacter argument \"[|]\""
  COMMAND ${P9_DRIVER_ECHO} | ${CMAKE_COMMAND} -E cat)
p9_driver_case(shell_before "the shell metacharacter argument \"2>\""
  COMMAND ${P9_DRIVER_ECHO} BEFORE ${CMAKE_COMMAND} -E echo x 2> ${CMAKE_CURRENT_BINARY_DIR}/never_written)
# INPUT writes its file before the command runs (after CLEAN).
p9_cli_test(NAME cli_driver.input_is_written
  CLEAN ${CMAKE_CURRENT_BINARY_DIR}/driver_input.txt
  INPUT ${CMAKE_CURRENT_BINARY_DIR}/driver_input.txt "written by INPUT"
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/driver_input.txt
  OUTPUT "^written by INPUT")
# And one that holds passes, printing so.
p9_cli_test(NAME cli_driver.accepts_what_holds
  COMMAND ${P9_DRIVER_ECHO} OUTPUT "hello" NOT_OUTPUT "goodbye" FILES ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
  FILE_MATCHES ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt "p9_cli_test" ABSENT ${CMAKE_CURRENT_BINARY_DIR}/never_written)

# Header layering (cmake/P9CheckLayering.cmake): no library includes a header of a library at its
# level or above it. The tree passes; a tree whose tier1 includes an engine header fails, naming
# the file, the line and both libraries.
p9_cli_test(NAME layering.headers_go_down_the_levels
  COMMAND ${CMAKE_COMMAND} -DP9_ROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/P9CheckLayering.cmake
  OUTPUT "every include goes down the levels")
set(P9_LAYERING_BAD ${CMAKE_CURRENT_BINARY_DIR}/layering_bad)
p9_cli_test(NAME layering.rejects_an_include_from_above
  CLEAN ${P9_LAYERING_BAD}
  INPUT ${P9_LAYERING_BAD}/tier1/src/upward.cpp "// a low library reaching up\n#include \"tier1/strtools.h\"\n#include \"engine/scene.h\"\n"
  COMMAND ${CMAKE_COMMAND} -DP9_ROOT=${P9_LAYERING_BAD} -P ${CMAKE_SOURCE_DIR}/cmake/P9CheckLayering.cmake
  EXIT 1 OUTPUT "tier1/src/upward.cpp:3: tier1 \\(level 0\\) includes a header of engine \\(level 7\\)")
