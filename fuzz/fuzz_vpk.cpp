// VPK directories (filesystem): VpkArchive::Parse on the input's first part, with the second part
// written as archive 000 beside it (split at `//==next-file==`), then every entry read. A read
// either succeeds with preload + length bytes or fails with a message naming the entry.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "filesystem/vpk.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const auto parts = fuzz::SplitFiles(fuzz::AsText(data, size), "//==next-file==", 2);
  const std::filesystem::path& dir = fuzz::ScratchDir("vpk");
  const std::filesystem::path archive = dir / "fuzz_000.vpk";
  if (parts.size() > 1)
    fuzz::WriteFile(archive, parts[1]);
  else
    std::filesystem::remove(archive);
  std::vector<std::byte> bytes(parts[0].size());
  if (!bytes.empty()) std::memcpy(bytes.data(), parts[0].data(), bytes.size());
  std::string error;
  const std::unique_ptr<VpkArchive> vpk = VpkArchive::Parse(std::move(bytes), dir / "fuzz_dir.vpk", error);
  if (!vpk) {
    P9_FUZZ_CHECK(!error.empty());
    return 0;
  }
  P9_FUZZ_CHECK(vpk->Version() == 1 || vpk->Version() == 2);
  for (const VpkEntry& entry : vpk->Entries()) {
    P9_FUZZ_CHECK(vpk->Find(entry.path) != nullptr);
    const FileData read = vpk->Read(entry.path);
    if (read.Ok())
      P9_FUZZ_CHECK(read.bytes.size() == entry.preload.size() + entry.length);
    else
      P9_FUZZ_CHECK(read.status == ReadStatus::kError && read.error.find(entry.path) != std::string::npos);
  }
  return 0;
}
