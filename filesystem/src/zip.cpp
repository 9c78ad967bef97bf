// Reading zips through libzip from a buffer source (libzip's in-memory example), never a
// hand-written inflate.
#include "filesystem/zip.h"

#include <zip.h>

#include <limits>

namespace p9 {
namespace {

std::string LibzipError(zip_error_t& error) {
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

FileData Failed(std::string origin, std::string error) {
  FileData data;
  data.status = ReadStatus::kError;
  data.origin = std::move(origin);
  data.error = std::move(error);
  return data;
}

// The size an entry claims is allocated before it is read, so a claim the compressed bytes
// cannot hold is refused first: stored data is as long as it is, and deflate expands at most
// 1032:1 (other methods are held to the same bound). Empty, or what is wrong.
std::string ImplausibleSize(const zip_stat_t& stat, std::size_t archive_size) {
  if ((stat.valid & ZIP_STAT_COMP_SIZE) == 0) return "";
  const std::string claim = "claims " + std::to_string(stat.size) + " bytes from " + std::to_string(stat.comp_size) + " compressed";
  if (stat.comp_size > archive_size) return claim + ", more than the whole archive (" + std::to_string(archive_size) + " bytes)";
  const bool stored = (stat.valid & ZIP_STAT_COMP_METHOD) != 0 && stat.comp_method == ZIP_CM_STORE;
  if (stored ? stat.size != stat.comp_size : stat.size > stat.comp_size * 1032 + 1024)
    return claim + (stored ? " (stored: the two must be equal)" : ", more than deflate can expand to");
  return "";
}

}  // namespace

std::unique_ptr<ZipArchive> ZipArchive::Open(std::vector<std::byte> bytes, std::string name, std::string& error) {
  std::unique_ptr<ZipArchive> archive(new ZipArchive(std::move(bytes), std::move(name)));
  zip_error_t zerror;
  zip_error_init(&zerror);
  zip_source_t* source = zip_source_buffer_create(archive->bytes_.data(), archive->bytes_.size(), 0, &zerror);
  if (source == nullptr) {
    error = archive->name_ + ": cannot read the zip buffer (libzip: " + LibzipError(zerror) + ")";
    return nullptr;
  }
  archive->archive_ = zip_open_from_source(source, ZIP_RDONLY, &zerror);
  if (archive->archive_ == nullptr) {
    zip_source_free(source);
    error = archive->name_ + ": not a zip archive (" + std::to_string(archive->bytes_.size()) + " bytes; libzip: " + LibzipError(zerror) + ")";
    return nullptr;
  }
  zip_error_fini(&zerror);
  const zip_int64_t count = zip_get_num_entries(archive->archive_, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* entry = zip_get_name(archive->archive_, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
    archive->names_.emplace_back(entry != nullptr ? entry : "");
    archive->index_.emplace(NormalizeFileKey(archive->names_.back()), archive->names_.size() - 1);
  }
  return archive;
}

ZipArchive::~ZipArchive() {
  if (archive_ != nullptr) zip_discard(archive_);  // read-only: nothing to write back
}

bool ZipArchive::Contains(std::string_view entry) const { return index_.contains(NormalizeFileKey(entry)); }

FileData ZipArchive::Read(std::string_view entry) const {
  const auto it = index_.find(NormalizeFileKey(entry));
  if (it == index_.end()) return {};
  const std::string& stored = names_[it->second];
  const std::string origin = "pak:" + name_ + ":" + stored;
  const auto index = static_cast<zip_uint64_t>(it->second);
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(archive_, index, 0, &stat) != 0 || (stat.valid & ZIP_STAT_SIZE) == 0)
    return Failed(origin, name_ + ": entry '" + stored + "': no size (libzip: " + zip_strerror(archive_) + ")");
  if (stat.size > static_cast<zip_uint64_t>(std::numeric_limits<std::int32_t>::max()))
    return Failed(origin, name_ + ": entry '" + stored + "': size " + std::to_string(stat.size) + " is over 2 GiB");
  if (std::string problem = ImplausibleSize(stat, bytes_.size()); !problem.empty())
    return Failed(origin, name_ + ": entry '" + stored + "': " + problem);
  zip_file_t* file = zip_fopen_index(archive_, index, 0);
  if (file == nullptr)
    return Failed(origin, name_ + ": entry '" + stored + "': cannot open (libzip: " + zip_strerror(archive_) + ")");
  FileData data;
  data.origin = origin;
  data.bytes.resize(static_cast<std::size_t>(stat.size));
  const zip_int64_t got = zip_fread(file, data.bytes.data(), stat.size);
  // One more read must give 0: libzip checks the CRC when the entry is read to its end.
  std::byte extra{};
  const zip_int64_t tail = got == static_cast<zip_int64_t>(stat.size) ? zip_fread(file, &extra, 1) : 0;
  std::string reason = got < 0 || tail < 0 ? zip_file_strerror(file) : "";
  zip_fclose(file);
  if (got < 0 || tail < 0) return Failed(origin, name_ + ": entry '" + stored + "': " + reason);
  if (got != static_cast<zip_int64_t>(stat.size) || tail != 0)
    return Failed(origin, name_ + ": entry '" + stored + "': read " + std::to_string(got) + " of " + std::to_string(stat.size) + " bytes");
  data.status = ReadStatus::kOk;
  return data;
}

}  // namespace p9
