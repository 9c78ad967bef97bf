// VPD files (engine): ReadVpd on the input written to a file (it reads a path), then what map load
// makes of a VPD (ParallaxParamsFromVpd). A VPD that was read is written again with VpdText and
// must read back, giving the same text.
#include <cstddef>
#include <cstdint>

#include "engine/mapload.h"
#include "vbsp/vpd.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const std::filesystem::path path = fuzz::ScratchDir("vpd") / "c0_0_0.vpd";
  fuzz::WriteFile(path, fuzz::AsText(data, size));
  Diagnostics diagnostics;
  const std::optional<VpdData> vpd = ReadVpd(path, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  if (!vpd) {
    P9_FUZZ_CHECK(diagnostics.HasErrors());
    return 0;
  }
  (void)ParallaxParamsFromVpd(*vpd);
  const std::string text = VpdText(*vpd);
  const std::filesystem::path again = fuzz::ScratchDir("vpd") / "again.vpd";
  fuzz::WriteFile(again, text);
  Diagnostics again_diagnostics;
  const std::optional<VpdData> reread = ReadVpd(again, again_diagnostics);
  P9_FUZZ_CHECK(reread.has_value());
  P9_FUZZ_CHECK(VpdText(*reread) == text);
  return 0;
}
