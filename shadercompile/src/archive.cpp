#include "shadercompile/archive.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "tier1/atomicfile.h"

namespace p9 {
namespace {

constexpr std::uint32_t kMagic = 0x41433950;  // "P9CA"
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  void U32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void I32(int v) { U32(static_cast<std::uint32_t>(v)); }
  void String(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool U32(std::uint32_t& v) {
    if (pos_ + 4 > bytes_.size()) return false;
    v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(bytes_[pos_ + i]) << (8 * i);
    pos_ += 4;
    return true;
  }
  bool I32(int& v) {
    std::uint32_t u = 0;
    if (!U32(u)) return false;
    v = static_cast<int>(u);
    return true;
  }
  bool String(std::string& s) {
    std::uint32_t size = 0;
    if (!U32(size) || pos_ + size > bytes_.size()) return false;
    s.assign(reinterpret_cast<const char*>(bytes_.data() + pos_), size);
    pos_ += (size + 3u) & ~3u;
    return pos_ <= bytes_.size();
  }
  std::size_t pos() const { return pos_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

void WriteVars(Writer& w, const std::vector<ComboVar>& vars) {
  w.U32(static_cast<std::uint32_t>(vars.size()));
  for (const ComboVar& var : vars) {
    w.String(var.name);
    w.I32(var.min);
    w.I32(var.max);
  }
}

bool ReadVars(Reader& r, std::vector<ComboVar>& vars) {
  std::uint32_t count = 0;
  if (!r.U32(count) || count > 4096) return false;
  vars.resize(count);
  for (ComboVar& var : vars) {
    if (!r.String(var.name) || !r.I32(var.min) || !r.I32(var.max)) return false;
  }
  return true;
}

}  // namespace

ComboArchive::ComboArchive(std::string shader_name, Profile profile, ComboHeader header)
    : shader_name_(std::move(shader_name)), profile_(profile), header_(std::move(header)) {
  header_.skips.clear();
}

void ComboArchive::Add(std::int64_t combo_index, std::vector<std::uint32_t> spirv) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), combo_index,
                             [](const Entry& e, std::int64_t index) { return e.combo_index < index; });
  if (it != entries_.end() && it->combo_index == combo_index) it->spirv = std::move(spirv);
  else entries_.insert(it, Entry{combo_index, std::move(spirv)});
}

std::vector<std::uint8_t> ComboArchive::Serialize() const {
  Writer w;
  w.U32(kMagic);
  w.U32(kVersion);
  w.U32(static_cast<std::uint32_t>(stage()));
  w.U32(static_cast<std::uint32_t>(profile_));
  w.String(shader_name_);
  WriteVars(w, header_.statics);
  WriteVars(w, header_.dynamics);
  w.U32(static_cast<std::uint32_t>(entries_.size()));
  std::uint32_t offset = 0;
  for (const Entry& e : entries_) {
    w.U32(static_cast<std::uint32_t>(e.combo_index));
    w.U32(offset);
    w.U32(static_cast<std::uint32_t>(e.spirv.size()));
    offset += static_cast<std::uint32_t>(e.spirv.size());
  }
  for (const Entry& e : entries_) {
    for (std::uint32_t word : e.spirv) w.U32(word);
  }
  return w.Take();
}

bool ComboArchive::WriteFile(const std::string& path, std::string* error) const {
  const std::vector<std::uint8_t> bytes = Serialize();
  // tier1's one atomic writer: a temporary of its own (named per process), fsync, rename, so a
  // failed or parallel build never leaves a half-written archive or shares a temporary.
  const std::string message =
      WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  if (!message.empty() && error) *error = message;
  return message.empty();
}

std::optional<ComboArchive> ComboArchive::Parse(std::span<const std::uint8_t> bytes, std::string* error) {
  auto fail = [error](const char* why) {
    if (error) *error = why;
    return std::optional<ComboArchive>();
  };
  Reader r(bytes);
  std::uint32_t magic = 0, version = 0, stage = 0, profile = 0, count = 0;
  if (!r.U32(magic) || magic != kMagic) return fail("not a parallax9 combo archive (bad magic)");
  if (!r.U32(version) || version != kVersion) return fail("unsupported combo archive version");
  if (!r.U32(stage) || !r.U32(profile) || profile > static_cast<std::uint32_t>(Profile::kPs30)) return fail("bad profile");
  ComboArchive archive;
  archive.profile_ = static_cast<Profile>(profile);
  if (!r.String(archive.shader_name_) || !ReadVars(r, archive.header_.statics) || !ReadVars(r, archive.header_.dynamics))
    return fail("truncated archive header");
  if (!r.U32(count)) return fail("truncated entry table");
  std::vector<std::uint32_t> table(static_cast<std::size_t>(count) * 3);
  for (std::uint32_t& word : table) {
    if (!r.U32(word)) return fail("truncated entry table");
  }
  const std::size_t words_begin = r.pos();
  const std::size_t total_words = (bytes.size() - words_begin) / 4;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint32_t index = table[3 * i], offset = table[3 * i + 1], size = table[3 * i + 2];
    if (static_cast<std::size_t>(offset) + size > total_words) return fail("entry outside the archive");
    Entry entry{index, std::vector<std::uint32_t>(size)};
    std::memcpy(entry.spirv.data(), bytes.data() + words_begin + 4 * static_cast<std::size_t>(offset), 4 * static_cast<std::size_t>(size));
    archive.entries_.push_back(std::move(entry));
  }
  return archive;
}

std::optional<ComboArchive> ComboArchive::ReadFile(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open " + path;
    return std::nullopt;
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return Parse(bytes, error);
}

std::span<const std::uint32_t> ComboArchive::Find(std::int64_t static_index, std::int64_t dynamic_index) const {
  return Find(static_index + dynamic_index);
}

std::span<const std::uint32_t> ComboArchive::Find(std::int64_t combo_index) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), combo_index,
                             [](const Entry& e, std::int64_t index) { return e.combo_index < index; });
  if (it == entries_.end() || it->combo_index != combo_index) return {};
  return it->spirv;
}

}  // namespace p9
