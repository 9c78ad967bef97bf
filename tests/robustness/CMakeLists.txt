# "Nothing lost" (docs/robustness.md): `parallax9 compile` killed part-way, at each of tier1's
# fault points (P9_FAULT_INJECT) and by SIGKILL from outside, leaves the output folder all-old or,
# after RecoverInterruptedCommit, all-new, never a mix. The test runs the tool as a child process.
p9_test(robustness_tests
  SOURCES kill_compile_test.cpp
  LIBS p9::tier1
  COST 60)
target_compile_definitions(robustness_tests PRIVATE P9_PARALLAX9="$<TARGET_FILE:parallax9>")
add_dependencies(robustness_tests parallax9)
