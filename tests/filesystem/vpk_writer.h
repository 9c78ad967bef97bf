// A small VPK writer for test fixtures (v1 or v2; embedded or numbered-archive data; preload
// bytes). Its CRC32 is a table of its own (IEEE polynomial), not zlib's, so a reader bug in the
// checksum cannot hide behind a writer sharing it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace p9::test {

struct VpkFileSpec {
  std::string path;         // "materials/dev/x.vmt"
  std::string bytes;
  int archive = -1;         // -1: in the directory file (0x7fff); else NAME_<archive>.vpk
  std::size_t preload = 0;  // leading bytes stored in the tree
};

inline std::uint32_t Crc32(const std::string& bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char ch : bytes) crc = table[(crc ^ static_cast<unsigned char>(ch)) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

inline void PutLe(std::string& out, std::uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((value >> (8 * i)) & 0xFF);
}

// Writes `dir_file` (NAME_dir.vpk, or any name for a single-file VPK) and its NAME_NNN.vpk.
inline void WriteVpk(const std::filesystem::path& dir_file, int version, const std::vector<VpkFileSpec>& files) {
  std::map<std::string, std::map<std::string, std::vector<const VpkFileSpec*>>> tree;  // ext -> dir -> files
  for (const VpkFileSpec& f : files) {
    const std::size_t slash = f.path.rfind('/');
    const std::string dir = slash == std::string::npos ? " " : f.path.substr(0, slash);
    const std::string leaf = slash == std::string::npos ? f.path : f.path.substr(slash + 1);
    const std::size_t dot = leaf.rfind('.');
    tree[dot == std::string::npos ? " " : leaf.substr(dot + 1)][dir].push_back(&f);
  }
  std::string body, embedded;
  std::map<int, std::string> archives;
  for (const auto& [ext, dirs] : tree) {
    body += ext + '\0';
    for (const auto& [dir, list] : dirs) {
      body += dir + '\0';
      for (const VpkFileSpec* f : list) {
        const std::string leaf = f->path.substr(f->path.rfind('/') == std::string::npos ? 0 : f->path.rfind('/') + 1);
        body += (ext == " " ? leaf : leaf.substr(0, leaf.size() - ext.size() - 1)) + '\0';
        std::string& data = f->archive < 0 ? embedded : archives[f->archive];
        const std::string rest = f->bytes.substr(f->preload);
        PutLe(body, Crc32(f->bytes), 4);
        PutLe(body, static_cast<std::uint32_t>(f->preload), 2);
        PutLe(body, f->archive < 0 ? 0x7fffu : static_cast<std::uint32_t>(f->archive), 2);
        PutLe(body, static_cast<std::uint32_t>(data.size()), 4);
        PutLe(body, static_cast<std::uint32_t>(rest.size()), 4);
        PutLe(body, 0xffff, 2);
        body += f->bytes.substr(0, f->preload);
        data += rest;
      }
      body += '\0';
    }
    body += '\0';
  }
  body += '\0';
  std::string header;
  PutLe(header, 0x55aa1234u, 4);
  PutLe(header, static_cast<std::uint32_t>(version), 4);
  PutLe(header, static_cast<std::uint32_t>(body.size()), 4);
  if (version == 2) {
    PutLe(header, static_cast<std::uint32_t>(embedded.size()), 4);
    for (int i = 0; i < 3; ++i) PutLe(header, 0, 4);
  }
  std::filesystem::create_directories(dir_file.parent_path());
  std::ofstream(dir_file, std::ios::binary) << header << body << embedded;
  std::string base = dir_file.string();
  base = base.substr(0, base.size() - (base.ends_with("_dir.vpk") ? 8 : 4));
  for (const auto& [index, data] : archives) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%03d.vpk", index);
    std::ofstream(base + suffix, std::ios::binary) << data;
  }
}

}  // namespace p9::test
