// The geometry texture's EXR reader (texturepack): ReadGeometryExr on the input written to a file
// (OpenEXR reads from a path). On success the texture passes its own validation.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "texturepack/exr.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const std::filesystem::path path = fuzz::ScratchDir("exr") / "input.exr";
  fuzz::WriteFile(path, fuzz::AsText(data, size));
  const GeometryReadResult result = ReadGeometryExr(path.string());
  if (!result.ok()) {
    P9_FUZZ_CHECK(!result.error.empty());
    return 0;
  }
  const GeometryTexture& texture = *result.texture;
  P9_FUZZ_CHECK(texture.texels.size() ==
                static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.rows) * 4);
  P9_FUZZ_CHECK(ValidateGeometryTexture(texture).empty());
  return 0;
}
