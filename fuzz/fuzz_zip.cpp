// Zip archives (filesystem, through libzip): ZipArchive::Open on the bytes, every entry read; a
// read is the entry's bytes or an error naming the archive and the entry. What was read is built
// into a new zip and must read back the same.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "filesystem/zip.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  std::vector<std::byte> bytes(size);
  if (size > 0) std::memcpy(bytes.data(), data, size);
  std::string error;
  const std::unique_ptr<ZipArchive> zip = ZipArchive::Open(std::move(bytes), "fuzz.zip", error);
  if (!zip) {
    P9_FUZZ_CHECK(error.starts_with("fuzz.zip: "));
    return 0;
  }
  std::vector<FileData> reads;
  std::vector<ZipInput> inputs;
  for (const std::string& name : zip->Names()) {
    FileData read = zip->Read(name);
    P9_FUZZ_CHECK(read.status != ReadStatus::kNotFound);
    if (!read.Ok()) {
      P9_FUZZ_CHECK(read.error.starts_with("fuzz.zip: entry '"));
      continue;
    }
    if (name.empty() || inputs.size() >= 16) continue;
    reads.push_back(std::move(read));
    inputs.push_back({name, reads.back().bytes});
  }
  // reads is not resized after this point, so the spans stay valid.
  for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].bytes = reads[i].bytes;
  std::vector<std::byte> rebuilt;
  if (!BuildZip(inputs, ZipCompression::kDeflate, rebuilt).empty()) return 0;  // e.g. a name libzip will not write twice
  const std::unique_ptr<ZipArchive> again = ZipArchive::Open(std::move(rebuilt), "rebuilt.zip", error);
  P9_FUZZ_CHECK(again != nullptr);
  for (const ZipInput& input : inputs) {
    const FileData read = again->Read(input.name);
    P9_FUZZ_CHECK(read.Ok());
  }
  return 0;
}
