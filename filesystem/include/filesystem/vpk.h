// VPK archives, versions 1 and 2 (Source: vpklib's CPackedStore; layout as ValvePak reads it,
// docs/filesystem.md): a directory file NAME_dir.vpk holding the header and the
// extension/path/name tree, and data in numbered archives NAME_000.vpk... or, for archive index
// 0x7fff, in the directory file after the tree. Single-file VPKs (no `_dir`) keep everything there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "filesystem/filedata.h"

namespace p9 {

inline constexpr std::uint32_t kVpkSignature = 0x55aa1234;
inline constexpr std::uint16_t kVpkEmbeddedArchive = 0x7fff;  // data in the directory file
inline constexpr std::uint16_t kVpkEntryTerminator = 0xffff;

struct VpkEntry {
  std::string path;  // "dir/name.ext"; the root path " " and the no-extension " " left out
  std::uint32_t crc = 0;  // CRC32 of preload + archive bytes
  std::vector<std::byte> preload;  // bytes stored in the tree itself
  std::uint16_t archive_index = 0;
  std::uint32_t offset = 0;  // in the archive; for 0x7fff from the end of the tree
  std::uint32_t length = 0;  // archive bytes, after the preload bytes
};

// The directory file a VPK name means, by one rule for gameinfo.txt's search paths and for
// FileSystem::AddVpk: a name ending in `_dir.vpk` (any case) is itself; for NAME.vpk it is
// NAME_dir.vpk when that file exists (Source's CPackedStore opens NAME_dir.vpk for NAME.vpk), else
// NAME.vpk when that exists (a single-file VPK), else NAME_dir.vpk (the file that is missing).
// Both names are matched exactly first, then ignoring case (ResolveCaseInsensitive), so
// "HL2_Misc.vpk" finds hl2_misc_dir.vpk.
std::filesystem::path VpkDirectoryFile(const std::filesystem::path& vpk);

class VpkArchive {
 public:
  // Reads the directory file at `path` (NAME_dir.vpk or a single-file NAME.vpk). Null with
  // `error` naming the file, the entry and the offending value.
  [[nodiscard]] static std::unique_ptr<VpkArchive> Open(const std::filesystem::path& path, std::string& error);
  // The same from the directory file's bytes (kept for embedded data); numbered archives are
  // still looked for beside `path`.
  [[nodiscard]] static std::unique_ptr<VpkArchive> Parse(std::vector<std::byte> directory, const std::filesystem::path& path,
                                                         std::string& error);

  std::uint32_t Version() const { return version_; }
  const std::filesystem::path& Path() const { return path_; }
  const std::vector<VpkEntry>& Entries() const { return entries_; }
  // Exact match first, then case-insensitive with either slash (Source lowercases VPK names).
  const VpkEntry* Find(std::string_view path) const;
  // Preload + archive bytes, CRC32 checked. kNotFound when there is no such entry.
  [[nodiscard]] FileData Read(std::string_view path) const;
  // NAME_NNN.vpk for archive `index` (three digits, as Source and ValvePak name them).
  std::filesystem::path ArchivePath(std::uint16_t index) const;

 private:
  VpkArchive() = default;
  [[nodiscard]] std::string ReadArchiveBytes(const VpkEntry& entry, std::vector<std::byte>& out) const;

  std::filesystem::path path_;
  std::string base_;  // path_ without "_dir.vpk" / ".vpk"
  std::uint32_t version_ = 0;
  std::uint64_t data_start_ = 0;  // header + tree: where embedded (0x7fff) data begins
  std::uint64_t directory_size_ = 0;
  std::vector<std::byte> directory_;  // Parse only: the whole directory file
  bool in_memory_ = false;
  std::vector<VpkEntry> entries_;
  std::unordered_map<std::string, std::size_t> exact_;
  std::unordered_map<std::string, std::size_t> folded_;
};

}  // namespace p9
