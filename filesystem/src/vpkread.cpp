// Reading a VPK entry's bytes: preload bytes from the tree, then the archive range, CRC32
// checked as ValvePak's ReadEntry does (zlib's crc32, the same polynomial).
#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <system_error>

#include "filesystem/vpk.h"
#include "vpkformat.h"

namespace p9 {

std::string ReadFileRange(const std::string& path, std::uint64_t offset, std::uint64_t length, std::vector<std::byte>& out) {
  std::error_code code;
  const std::uintmax_t size = std::filesystem::file_size(path, code);
  if (code) return path + ": cannot open (" + code.message() + ")";
  if (offset > size || length > size - offset)
    return path + ": range " + std::to_string(offset) + "+" + std::to_string(length) + " runs past the end of the file (" +
           std::to_string(size) + " bytes)";
  std::ifstream in(path, std::ios::binary);
  out.resize(static_cast<std::size_t>(length));
  if (in) in.seekg(static_cast<std::streamoff>(offset));
  if (!in || !in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(length)))
    return path + ": cannot read " + std::to_string(length) + " bytes at offset " + std::to_string(offset);
  return "";
}

std::string VpkArchive::ReadArchiveBytes(const VpkEntry& entry, std::vector<std::byte>& out) const {
  if (entry.length == 0) return "";
  const std::string where = "entry '" + entry.path + "'";
  if (entry.archive_index != kVpkEmbeddedArchive) {
    const std::string archive = ArchivePath(entry.archive_index).string();
    std::error_code code;
    if (!std::filesystem::is_regular_file(archive, code))
      return path_.string() + ": " + where + ": archive " + std::to_string(entry.archive_index) + " (" + archive + ") does not exist";
    std::string error = ReadFileRange(archive, entry.offset, entry.length, out);
    return error.empty() ? "" : path_.string() + ": " + where + ": " + error;
  }
  const std::uint64_t start = data_start_ + entry.offset;
  if (start > directory_size_ || entry.length > directory_size_ - start)
    return path_.string() + ": " + where + ": embedded data at offset " + std::to_string(start) + " (" + std::to_string(entry.offset) +
           " after the tree) + " + std::to_string(entry.length) + " bytes runs past the end of the file (" + std::to_string(directory_size_) +
           " bytes)";
  if (!in_memory_) {
    std::string error = ReadFileRange(path_.string(), start, entry.length, out);
    return error.empty() ? "" : path_.string() + ": " + where + ": " + error;
  }
  const auto begin = directory_.begin() + static_cast<std::ptrdiff_t>(start);
  out.assign(begin, begin + static_cast<std::ptrdiff_t>(entry.length));
  return "";
}

FileData VpkArchive::Read(std::string_view path) const {
  const VpkEntry* entry = Find(path);
  if (entry == nullptr) return {};
  FileData data;
  data.origin = "vpk:" + path_.string() + ":" + entry->path;
  std::vector<std::byte> tail;
  if (std::string error = ReadArchiveBytes(*entry, tail); !error.empty()) {
    data.status = ReadStatus::kError;
    data.error = std::move(error);
    return data;
  }
  data.bytes = entry->preload;
  data.bytes.insert(data.bytes.end(), tail.begin(), tail.end());
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed the bytes in pieces below 4 GiB.
  for (std::size_t at = 0; at < data.bytes.size();) {
    const std::size_t piece = std::min<std::size_t>(data.bytes.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data.bytes.data() + at), static_cast<uInt>(piece));
    at += piece;
  }
  if (static_cast<std::uint32_t>(crc) != entry->crc) {
    char text[96];
    std::snprintf(text, sizeof text, "CRC32 0x%08x of the %zu bytes read, the tree says 0x%08x", static_cast<unsigned>(crc), data.bytes.size(),
                  static_cast<unsigned>(entry->crc));
    data.status = ReadStatus::kError;
    data.error = path_.string() + ": entry '" + entry->path + "': " + text;
    data.bytes.clear();
    return data;
  }
  data.status = ReadStatus::kOk;
  return data;
}

}  // namespace p9
