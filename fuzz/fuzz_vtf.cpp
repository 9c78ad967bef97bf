// VTF textures (materialsystem): ParseVtf on the raw bytes; on success every surface it promises
// is there with the size the header implies.
#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_util.h"
#include "materialsystem/vtf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  VtfFile file;
  const std::string error = ParseVtf(std::as_bytes(std::span(data, size)), "fuzz.vtf", file);
  if (!error.empty()) return 0;
  P9_FUZZ_CHECK(file.width > 0 && file.height > 0);
  P9_FUZZ_CHECK(file.width <= kVtfMaxDimension && file.height <= kVtfMaxDimension);
  P9_FUZZ_CHECK(file.faces == 1 || file.faces == 6);
  P9_FUZZ_CHECK(file.surfaces.size() ==
                static_cast<std::size_t>(file.frames) * static_cast<std::size_t>(file.mip_count) *
                    static_cast<std::size_t>(file.faces));
  for (int frame = 0; frame < file.frames; ++frame) {
    for (int mip = 0; mip < file.mip_count; ++mip) {
      for (int face = 0; face < file.faces; ++face) {
        const VtfSurface& surface = file.Surface(frame, mip, face);
        P9_FUZZ_CHECK(surface.width >= 1 && surface.height >= 1);
        if (IsCompressed(file.format)) {
          P9_FUZZ_CHECK(surface.blocks.size() == VtfImageSize(file.format, surface.width, surface.height));
        }
      }
    }
  }
  (void)file.GlCompressedFormat();
  (void)VtfFormatName(file.format);
  return 0;
}
