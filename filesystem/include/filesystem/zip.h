// Zip archives in memory through libzip: a map's pakfile lump (Source: CZipPackFile, read by
// filesystem_stdio as the first search path while the map is loaded) and test fixtures.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "filesystem/filedata.h"

struct zip;

namespace p9 {

class ZipArchive {
 public:
  // Opens `bytes` (kept by the archive) as a zip; `name` is what messages call it
  // ("maps/x.bsp pakfile"). Null with `error` naming it and libzip's reason.
  [[nodiscard]] static std::unique_ptr<ZipArchive> Open(std::vector<std::byte> bytes, std::string name, std::string& error);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::string& Name() const { return name_; }
  // Entry names as stored, in archive order (folders, which end in '/', included).
  const std::vector<std::string>& Names() const { return names_; }
  bool Contains(std::string_view entry) const;
  // `entry` matched case-insensitively with either slash. Not thread-safe (one libzip handle).
  [[nodiscard]] FileData Read(std::string_view entry) const;

 private:
  ZipArchive(std::vector<std::byte> bytes, std::string name) : bytes_(std::move(bytes)), name_(std::move(name)) {}
  std::vector<std::byte> bytes_;  // libzip's buffer source reads these in place
  std::string name_;
  ::zip* archive_ = nullptr;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::size_t> index_;  // NormalizeFileKey(name) -> first entry
};

enum class ZipCompression { kStore, kDeflate };

struct ZipInput {
  std::string name;  // "materials/x.vmt" (stored as given)
  std::span<const std::byte> bytes;
};

// Builds a zip of `files` into `out`: stored, as Source's bspzip writes pakfiles (the engine reads
// them without inflating), or deflated. Empty string, or the error naming the entry.
[[nodiscard]] std::string BuildZip(std::span<const ZipInput> files, ZipCompression compression, std::vector<std::byte>& out);

}  // namespace p9
