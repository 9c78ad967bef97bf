// Fault injection for crash tests: named points in code that writes files, where a test can make
// the process die as if killed (SIGKILL: no destructors, no atexit handlers, no flushing), to check
// that what is on disk afterwards is still whole.
#pragma once

#include <string_view>

namespace p9 {

// Kills the process with SIGKILL when the environment says so: P9_FAULT_INJECT=name:N makes the
// Nth time (1-based, counted per process) FaultPoint(name) is reached raise SIGKILL; other names
// and other hits return. The variable is read once, on the first call; when it is unset, empty or
// malformed (a malformed value is reported once on stderr) every call returns at the cost of a
// static's guard and a flag test.
//
// Points placed in tier1 (atomicfile.cpp): "stage" after each staged temporary is written and
// flushed, "journal" after StagedFiles::Commit's journal is on disk and before its first rename,
// "commit" after each of Commit's renames.
void FaultPoint(std::string_view name);

}  // namespace p9
