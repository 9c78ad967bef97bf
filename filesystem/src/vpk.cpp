// VPK directory files: header and tree (layout: docs/filesystem.md; the reading order is
// ValvePak's Package.Read.cs). Every read is bounds-checked against the tree, so a malformed
// file gives a message naming it, the entry and the value, never a read past the end.
#include "filesystem/vpk.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "vpkformat.h"
#include "tier1/strtools.h"
#include "filesystem/filesystem.h"  // ResolveCaseInsensitive

namespace p9 {
namespace {

std::string Hex(std::uint32_t value, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*x", digits, value);
  return text;
}

// The tree: extensions, each with paths, each with file names, each name followed by an entry;
// an empty string ends each level.
struct TreeReader {
  ByteCursor in;
  std::string file;
  std::vector<VpkEntry>& out;
  std::string error;

  bool String(const char* what, std::string& value) {
    if (in.ReadString(value)) return true;
    error = file + ": truncated tree: the " + std::string(what) + " at offset " + std::to_string(in.Offset()) +
            " has no terminating NUL before the tree ends at offset " + std::to_string(in.End());
    return false;
  }
  bool Entry(std::string path);
  bool Run();
};

std::string JoinPath(const std::string& directory, const std::string& name, const std::string& extension) {
  std::string path = directory == " " ? "" : directory + "/";
  path += name;
  if (extension != " ") path += "." + extension;
  return path;
}

bool TreeReader::Entry(std::string path) {
  const std::size_t at = in.Offset();
  VpkEntry entry;
  entry.path = std::move(path);
  std::uint16_t preload = 0;
  std::uint16_t terminator = 0;
  if (!in.U32(entry.crc) || !in.U16(preload) || !in.U16(entry.archive_index) || !in.U32(entry.offset) || !in.U32(entry.length) ||
      !in.U16(terminator)) {
    error = file + ": truncated tree: entry '" + entry.path + "' needs 18 bytes at offset " + std::to_string(at) +
            ", the tree ends at offset " + std::to_string(in.End());
    return false;
  }
  if (terminator != kVpkEntryTerminator) {
    error = file + ": entry '" + entry.path + "': terminator " + Hex(terminator, 4) + " at offset " + std::to_string(at + 16) +
            ", expected 0xffff";
    return false;
  }
  if (!in.Bytes(preload, entry.preload)) {
    error = file + ": truncated tree: entry '" + entry.path + "' has " + std::to_string(preload) + " preload bytes at offset " +
            std::to_string(in.Offset()) + ", the tree ends at offset " + std::to_string(in.End());
    return false;
  }
  out.push_back(std::move(entry));
  return true;
}

bool TreeReader::Run() {
  // error.empty() first: a level that failed must not be read again by the level above it.
  for (std::string extension; error.empty() && String("extension", extension) && !extension.empty();)
    for (std::string directory; error.empty() && String("path", directory) && !directory.empty();)
      for (std::string name; error.empty() && String("file name", name) && !name.empty();)
        if (!Entry(JoinPath(directory, name, extension))) return false;
  return error.empty();
}

// Header: signature, version, tree size; v2 adds the four section sizes.
std::string ReadHeader(ByteCursor& in, const std::string& file, std::uint32_t& version, std::uint32_t& tree_size) {
  std::uint32_t signature = 0;
  if (!in.U32(signature) || !in.U32(version) || !in.U32(tree_size))
    return file + ": truncated header: " + std::to_string(in.End()) + " bytes, a VPK header is 12 (v1) or 28 (v2)";
  if (signature != kVpkSignature) return file + ": bad signature " + Hex(signature, 8) + " (a VPK starts with 0x55aa1234)";
  if (version == 0x00030002) return file + ": version 0x00030002 is Respawn's VPK variant, which parallax9 does not read";
  if (version != 1 && version != 2) return file + ": unknown version " + std::to_string(version) + " (parallax9 reads VPK 1 and 2)";
  std::uint32_t sizes[4] = {};
  if (version == 2 && (!in.U32(sizes[0]) || !in.U32(sizes[1]) || !in.U32(sizes[2]) || !in.U32(sizes[3])))
    return file + ": truncated header: " + std::to_string(in.End()) + " bytes, a VPK 2 header is 28";
  if (tree_size > in.End() - in.Offset())
    return file + ": tree size " + std::to_string(tree_size) + " runs past the end of the file (" + std::to_string(in.End() - in.Offset()) +
           " bytes after the " + std::to_string(in.Offset()) + "-byte header)";
  return "";
}

std::string BaseName(const std::filesystem::path& path) {
  std::string text = path.string();
  for (const char* suffix : {"_dir.vpk", ".vpk"})
    if (const std::string_view s(suffix); text.size() >= s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0) {
      text.resize(text.size() - s.size());
      break;
    }
  return text;
}

}  // namespace

std::unique_ptr<VpkArchive> VpkArchive::Parse(std::vector<std::byte> directory, const std::filesystem::path& path, std::string& error) {
  std::unique_ptr<VpkArchive> vpk(new VpkArchive());
  vpk->path_ = path;
  vpk->base_ = BaseName(path);
  const std::string file = path.string();
  ByteCursor in(directory, 0, directory.size());
  std::uint32_t tree_size = 0;
  if (error = ReadHeader(in, file, vpk->version_, tree_size); !error.empty()) return nullptr;
  const std::size_t tree_start = in.Offset();
  TreeReader tree{ByteCursor(directory, tree_start, tree_start + tree_size), file, vpk->entries_, {}};
  if (!tree.Run()) {
    error = tree.error;
    return nullptr;
  }
  // Embedded data starts after the tree the header declares (ValvePak: HeaderSize + TreeSize).
  vpk->data_start_ = tree_start + tree_size;
  vpk->directory_size_ = directory.size();
  vpk->directory_ = std::move(directory);
  vpk->in_memory_ = true;
  for (std::size_t i = 0; i < vpk->entries_.size(); ++i) {
    vpk->exact_.emplace(vpk->entries_[i].path, i);
    vpk->folded_.emplace(NormalizeFileKey(vpk->entries_[i].path), i);
  }
  return vpk;
}

// Reads only the header and tree; embedded data is read from the file when an entry is (a
// single-file VPK can be large).
std::filesystem::path VpkDirectoryFile(const std::filesystem::path& vpk) {
  const std::string name = vpk.filename().string();
  if (HasSuffixIgnoreCase(name, "_dir.vpk") || !HasSuffixIgnoreCase(name, ".vpk")) return vpk;
  // Either file's name matched exactly first, then ignoring case, as every other lookup here.
  const std::string dir_name = name.substr(0, name.size() - 4) + "_dir.vpk";
  const std::filesystem::path folder = vpk.has_parent_path() ? vpk.parent_path() : std::filesystem::path(".");
  if (auto found = ResolveCaseInsensitive(folder, dir_name)) return vpk.parent_path() / found->filename();
  if (auto found = ResolveCaseInsensitive(folder, name)) return vpk.parent_path() / found->filename();
  return vpk.parent_path() / dir_name;
}

std::unique_ptr<VpkArchive> VpkArchive::Open(const std::filesystem::path& path, std::string& error) {
  std::error_code code;
  const std::uintmax_t size = std::filesystem::file_size(path, code);
  if (code) {
    error = path.string() + ": cannot open the VPK (" + code.message() + ")";
    return nullptr;
  }
  std::vector<std::byte> head;
  if (error = ReadFileRange(path.string(), 0, std::min<std::uintmax_t>(size, 28), head); !error.empty()) return nullptr;
  std::uint64_t wanted = size;
  ByteCursor peek(head, 0, head.size());
  std::uint32_t signature = 0, version = 0, tree_size = 0;
  if (peek.U32(signature) && peek.U32(version) && peek.U32(tree_size) && signature == kVpkSignature)
    wanted = std::min<std::uint64_t>(size, (version == 2 ? 28u : 12u) + std::uint64_t{tree_size});
  std::vector<std::byte> directory;
  if (error = ReadFileRange(path.string(), 0, wanted, directory); !error.empty()) return nullptr;
  std::unique_ptr<VpkArchive> vpk = Parse(std::move(directory), path, error);
  if (vpk) {
    vpk->directory_.clear();
    vpk->directory_.shrink_to_fit();
    vpk->in_memory_ = false;
    vpk->directory_size_ = size;
  }
  return vpk;
}

const VpkEntry* VpkArchive::Find(std::string_view path) const {
  if (const auto it = exact_.find(std::string(path)); it != exact_.end()) return &entries_[it->second];
  if (const auto it = folded_.find(NormalizeFileKey(path)); it != folded_.end()) return &entries_[it->second];
  return nullptr;
}

std::filesystem::path VpkArchive::ArchivePath(std::uint16_t index) const {
  char digits[16];
  std::snprintf(digits, sizeof digits, "_%03u.vpk", static_cast<unsigned>(index));
  return base_ + digits;
}

}  // namespace p9
