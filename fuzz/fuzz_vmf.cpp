// VMF maps (engine): LoadVmfFromBuffer, then brush building and cubemap sample collection on
// whatever loaded — the path `parallax9 inspect` and `compile` take.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vbsp/brush.h"
#include "vbsp/cubemaps.h"
#include "vmf/vmf.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  Diagnostics diagnostics;
  const std::optional<VmfMap> map = LoadVmfFromBuffer("fuzz.vmf", fuzz::AsText(data, size), diagnostics);
  if (!map) return 0;
  const std::vector<CompiledBrush> brushes = BuildMapBrushes(*map, diagnostics);
  for (const CompiledBrush& brush : brushes) {
    (void)UnitBoxMatrix(brush);
    (void)IsAxisAlignedBox(brush);
  }
  const std::vector<CubemapSample> samples = CollectCubemapSamples(*map, brushes, diagnostics);
  for (const CubemapSample& sample : samples) P9_FUZZ_CHECK(sample.size > 0);
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  return 0;
}
