// The child process of the atomicfile interruption tests: stages four files, "new 0".."new 3", over
// a folder (argv[1]) holding "old 0".."old 3" in two sub-folders, and commits. The tests run it with
// P9_FAULT_INJECT set, so it is really killed part-way (SIGKILL: no destructors run). A program of
// its own, not a test, because the fault points read the environment once per process.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tier1/atomicfile.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: atomicfile_child DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  auto target = [&](int i) { return dir / (i % 2 == 0 ? "even" : "odd") / ("f" + std::to_string(i) + ".txt"); };
  p9::StagedFiles staged;
  for (int i = 0; i < 4; ++i) {
    if (i == 1) {
      std::ofstream(staged.StagePath(target(i)), std::ios::binary) << "new " << i;  // flushed at Commit
    } else if (const std::string error = staged.Stage(target(i), "new " + std::to_string(i)); !error.empty()) {
      std::cerr << error << "\n";
      return 1;
    }
  }
  if (const std::string error = staged.Commit(); !error.empty()) {
    std::cerr << error << "\n";
    return 1;
  }
  return 0;
}
