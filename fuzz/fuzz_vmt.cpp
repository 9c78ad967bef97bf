// VMT materials (materialsystem): LoadVmt through a resolver over files on disk, so patch
// includes, cycles and fallback blocks are all reachable.
//
// Input: up to three files separated by "//==next-file==" lines, written as materials/fuzz/main.vmt,
// fuzz/a.vmt and fuzz/b.vmt in a scratch folder; "fuzz/main" is loaded. A patch says
// "include" "materials/fuzz/a.vmt".
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "materialsystem/vmt.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const std::filesystem::path& dir = fuzz::ScratchDir("vmt");
  const char* names[] = {"main", "a", "b"};
  const std::vector<std::string_view> files = fuzz::SplitFiles(fuzz::AsText(data, size), "//==next-file==", 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const std::filesystem::path path = dir / (std::string(names[i]) + ".vmt");
    if (i < files.size()) {
      fuzz::WriteFile(path, files[i]);
    } else {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  }
  const VmtFileResolver resolve = [&dir](std::string_view name) -> std::optional<std::filesystem::path> {
    const std::string normal = NormalizeMaterialName(name);
    for (const char* n : {"main", "a", "b"}) {
      if (normal == std::string("fuzz/") + n) {
        std::filesystem::path path = dir / (std::string(n) + ".vmt");
        if (std::filesystem::exists(path)) return path;
      }
    }
    return std::nullopt;
  };
  VmtHardware hardware;
  if (size > 0 && data[size - 1] == 'L') hardware = {80, 0, false, false};  // an old card: other branches
  Diagnostics diagnostics;
  const std::optional<VmtMaterial> material = LoadVmt("fuzz/main", resolve, diagnostics, hardware);
  if (material) {
    (void)NormalizeShaderName(material->shader);
    for (const VmtParam& param : material->params) (void)material->Find(param.key);
  }
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  return 0;
}
