# Command-line tests that check everything they claim: the exit code, the output and the files.
#
#   p9_cli_test(NAME name COMMAND exe args...
#               [EXIT code]                  expected exit status (default 0)
#               [OUTPUT regex...]            each must match stdout+stderr (CMake regex; `.` spans lines)
#               [NOT_OUTPUT regex...]        none may match stdout+stderr
#               [FILES path...]              each must exist and be non-empty afterwards
#               [FILE_MATCHES path regex ...]  pairs: the file's text must match the regex
#               [ABSENT path...]             none may exist afterwards (a failed run writes nothing)
#               [CLEAN path...]              removed before the run (a fresh output folder)
#               [INPUT path text ...]        pairs: written after CLEAN, before BEFORE (an input file;
#                                            commands run without a shell, so `>` is refused)
#               [BEFORE exe args...]         run first; must exit 0 (a compile before a render)
#               [WORKING_DIRECTORY dir]
#               [PROPERTIES prop value ...]  passed to set_tests_properties
#               [SCRIPT_ONLY])               write the script, register no test (the driver's own tests)
#
# CTest's PASS_REGULAR_EXPRESSION ignores the exit code, and WILL_FAIL accepts any failure, a
# missing executable included, so neither is used for commands. Each test's expectations are
# written (with generator expressions evaluated) to <build>/cli_tests/<name>.cmake and checked by
# cmake/P9CheckCommand.cmake under `cmake -P`, which prints the output and then every expectation
# that failed.
set(P9_CHECK_COMMAND_DRIVER ${CMAKE_CURRENT_LIST_DIR}/P9CheckCommand.cmake)

function(p9_cli_test)
  cmake_parse_arguments(ARG "SCRIPT_ONLY" "NAME;EXIT;WORKING_DIRECTORY"
    "COMMAND;OUTPUT;NOT_OUTPUT;FILES;FILE_MATCHES;ABSENT;CLEAN;INPUT;BEFORE;PROPERTIES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_COMMAND)
    message(FATAL_ERROR "p9_cli_test: NAME and COMMAND are required")
  endif()
  if(NOT DEFINED ARG_EXIT)
    set(ARG_EXIT 0)
  endif()
  list(LENGTH ARG_FILE_MATCHES pairs)
  math(EXPR odd "${pairs} % 2")
  if(odd)
    message(FATAL_ERROR "p9_cli_test(${ARG_NAME}): FILE_MATCHES takes path/regex pairs")
  endif()
  list(LENGTH ARG_INPUT pairs)
  math(EXPR odd "${pairs} % 2")
  if(odd)
    message(FATAL_ERROR "p9_cli_test(${ARG_NAME}): INPUT takes path/text pairs")
  endif()
  # Bracket arguments keep every value as written (regex backslashes and quotes; a value must not
  # hold a semicolon, the list separator).
  set(script "set(P9_EXIT ${ARG_EXIT})\n")
  foreach(var COMMAND OUTPUT NOT_OUTPUT FILES FILE_MATCHES ABSENT CLEAN INPUT BEFORE)
    string(APPEND script "set(P9_${var})\n")
    foreach(item IN LISTS ARG_${var})
      string(APPEND script "list(APPEND P9_${var} [==[${item}]==])\n")
    endforeach()
  endforeach()
  string(APPEND script "include([==[${P9_CHECK_COMMAND_DRIVER}]==])\n")
  set(file ${CMAKE_BINARY_DIR}/cli_tests/${ARG_NAME}.cmake)
  file(GENERATE OUTPUT ${file} CONTENT "${script}")
  if(ARG_SCRIPT_ONLY)
    return()
  endif()
  set(wd)
  if(ARG_WORKING_DIRECTORY)
    set(wd WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${CMAKE_COMMAND} -P ${file} ${wd})
  if(ARG_PROPERTIES)
    set_tests_properties(${ARG_NAME} PROPERTIES ${ARG_PROPERTIES})
  endif()
endfunction()
