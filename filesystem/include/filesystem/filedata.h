// The result of reading one file from a search path, an archive or a folder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace p9 {

enum class ReadStatus : std::uint8_t { kOk, kNotFound, kError };

struct FileData {
  ReadStatus status = ReadStatus::kNotFound;
  std::vector<std::byte> bytes;
  // Where the bytes came from: a loose file's path, "vpk:<dir file>:<entry>" or
  // "pak:<archive name>:<entry>" (Source's `path` console command shows the same three kinds).
  std::string origin;
  std::string error;  // kError: the file, the entry and the offending value

  bool Ok() const { return status == ReadStatus::kOk; }
  std::string_view Text() const { return {reinterpret_cast<const char*>(bytes.data()), bytes.size()}; }
};

// "A\\b//C.txt" -> "a/b/c.txt": slashes forward, runs of slashes and leading "/" or "./" dropped,
// ASCII lowercase. Archive lookups compare these keys (Source's filesystem is case-insensitive
// and accepts either slash, as Windows does).
std::string NormalizeFileKey(std::string_view path);

}  // namespace p9
