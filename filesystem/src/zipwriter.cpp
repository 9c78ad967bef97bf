// Writing zips into memory through libzip: a buffer source kept alive across zip_close, then
// read back (libzip's in-memory example).
#include <zip.h>

#include "filesystem/zip.h"

namespace p9 {
namespace {

// A fixed modification time so the same files give the same bytes (2000-01-01).
constexpr time_t kZipTime = 946684800;

std::string ReadSource(zip_source_t* source, std::vector<std::byte>& out) {
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_source_stat(source, &stat) != 0 || (stat.valid & ZIP_STAT_SIZE) == 0) return "no size for the written zip";
  if (zip_source_open(source) != 0) return std::string("cannot reopen the written zip: ") + zip_error_strerror(zip_source_error(source));
  out.resize(static_cast<std::size_t>(stat.size));
  const zip_int64_t got = zip_source_read(source, out.data(), stat.size);
  zip_source_close(source);
  if (got != static_cast<zip_int64_t>(stat.size)) return "short read of the written zip";
  return "";
}

std::string AddEntry(zip_t* archive, const ZipInput& file, ZipCompression compression) {
  zip_source_t* data = zip_source_buffer(archive, file.bytes.data(), file.bytes.size(), 0);
  if (data == nullptr) return "entry '" + file.name + "': " + zip_strerror(archive);
  const zip_int64_t index = zip_file_add(archive, file.name.c_str(), data, ZIP_FL_ENC_UTF_8);
  if (index < 0) {
    zip_source_free(data);
    return "entry '" + file.name + "': " + zip_strerror(archive);
  }
  const auto at = static_cast<zip_uint64_t>(index);
  const zip_int32_t method = compression == ZipCompression::kStore ? ZIP_CM_STORE : ZIP_CM_DEFLATE;
  if (zip_set_file_compression(archive, at, method, 0) != 0 || zip_file_set_mtime(archive, at, kZipTime, 0) != 0)
    return "entry '" + file.name + "': " + zip_strerror(archive);
  return "";
}

}  // namespace

std::string BuildZip(std::span<const ZipInput> files, ZipCompression compression, std::vector<std::byte>& out) {
  out.clear();
  if (files.empty()) {
    // libzip writes nothing for an archive without entries; a zip with none is its 22-byte end
    // of central directory record alone ("PK\5\6" and zeros).
    out.assign(22, std::byte{0});
    out[0] = std::byte{'P'}, out[1] = std::byte{'K'}, out[2] = std::byte{5}, out[3] = std::byte{6};
    return "";
  }
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (source == nullptr) return std::string("cannot create a zip buffer: ") + zip_error_strerror(&error);
  zip_source_keep(source);  // survives zip_close, which writes the archive into it
  zip_t* archive = zip_open_from_source(source, ZIP_TRUNCATE, &error);
  if (archive == nullptr) {
    zip_source_free(source);
    return std::string("cannot start a zip: ") + zip_error_strerror(&error);
  }
  for (const ZipInput& file : files)
    if (std::string problem = AddEntry(archive, file, compression); !problem.empty()) {
      zip_discard(archive);
      zip_source_free(source);
      return problem;
    }
  if (zip_close(archive) != 0) {
    std::string problem = std::string("cannot write the zip: ") + zip_strerror(archive);
    zip_discard(archive);
    zip_source_free(source);
    return problem;
  }
  std::string problem = ReadSource(source, out);
  zip_source_free(source);
  return problem;
}

}  // namespace p9
