// KeyValues2 (DMX text, tier1): the reader, then the writer's round trip (Save then Load gives an
// equal document).
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "tier1/keyvalues2.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  DmxDocument document;
  Diagnostics diagnostics;
  const bool ok = document.LoadFromBuffer("fuzz.dmx", fuzz::AsText(data, size), &diagnostics);
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  for (const auto& element : document.Elements()) {
    (void)element->GetName();
    for (const DmAttribute& attribute : element->Attributes()) {
      P9_FUZZ_CHECK(attribute.is_array || attribute.values.size() == 1);
    }
  }
  const std::string saved = document.SaveToString();
  if (!ok) return 0;
  DmxDocument again;
  Diagnostics again_diagnostics;
  if (!again.LoadFromBuffer("saved.dmx", saved, &again_diagnostics)) {
    std::fprintf(stderr, "%s\n---\n%s\n", again_diagnostics.ToString().c_str(), saved.c_str());
    fuzz::Fail("saved DMX text does not load again");
  }
  P9_FUZZ_CHECK(again.Equals(document));
  return 0;
}
