// Writing one seed file of the fuzz corpus, for the seed makers (make_*_seeds.cpp). A seed maker is
// run by hand and its output committed, so a plain write is enough (no atomic replace).
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <vector>

namespace p9::fuzz {

// Creates the folder and writes `bytes`; false when the file cannot be written.
inline bool SaveSeed(const std::filesystem::path& path, const std::vector<std::byte>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

}  // namespace p9::fuzz
