// Helpers shared by the fuzz targets: a private scratch folder for targets whose parser reads
// files, and splitting one input into several files.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace p9::fuzz {

// $TMPDIR/p9-fuzz-<tag>-<pid>/, created on first use and removed when the process exits normally
// (a crashing run leaves it behind, with the file that crashed it).
inline const std::filesystem::path& ScratchDir(std::string_view tag) {
  static const std::filesystem::path dir = [tag] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("p9-fuzz-" + std::string(tag) + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  static const int registered = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return 0;
  }();
  (void)registered;
  return dir;
}

inline void WriteFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Splits `text` at each line that is exactly `separator` (e.g. "//==next==") into at most `max`
// parts; the last part keeps any further separators.
inline std::vector<std::string_view> SplitFiles(std::string_view text, std::string_view separator, std::size_t max) {
  std::vector<std::string_view> parts;
  const std::string marker = "\n" + std::string(separator) + "\n";
  while (parts.size() + 1 < max) {
    const std::size_t at = text.find(marker);
    if (at == std::string_view::npos) break;
    parts.push_back(text.substr(0, at));
    text.remove_prefix(at + marker.size());
  }
  parts.push_back(text);
  return parts;
}

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Stops the run with a message libFuzzer shows beside the reproducer: an invariant of the parser
// did not hold (as opposed to a crash the sanitizers report themselves).
[[noreturn]] inline void Fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant failed: %s\n", what);
  std::abort();
}
#define P9_FUZZ_CHECK(cond) \
  do {                      \
    if (!(cond)) ::p9::fuzz::Fail(#cond); \
  } while (0)

}  // namespace p9::fuzz
