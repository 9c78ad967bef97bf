// Compiled-map manifests (engine): LoadCompiledMap, the map load `parallax9 render OUTDIR` does,
// which has no in-memory entry point, so the input is written as a compile output folder. The
// input is up to four files split at lines reading `//==next-file==`: maps/fuzz.json (the
// manifest), cubemaps/a.vpd, cubemaps/b.vpd and cubemaps/geometry.exr (the seeds name these).
// A load that succeeds gives every sample its texture and cubemap interface.
#include <cstddef>
#include <cstdint>

#include "engine/mapload.h"
#include "fuzz_util.h"
#include "materialsystem/imaterialsystem.h"
#include "shaderapi/ishaderapi.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  static const std::unique_ptr<IShaderAPI> api = CreateShaderAPIOSMesa();
  const std::filesystem::path& out = fuzz::ScratchDir("manifest");
  std::error_code ec;
  std::filesystem::remove_all(out / "maps", ec);
  std::filesystem::remove_all(out / "cubemaps", ec);
  std::filesystem::create_directories(out / "maps");
  std::filesystem::create_directories(out / "cubemaps");
  const char* const names[] = {"maps/fuzz.json", "cubemaps/a.vpd", "cubemaps/b.vpd", "cubemaps/geometry.exr"};
  const std::vector<std::string_view> parts = fuzz::SplitFiles(fuzz::AsText(data, size), "//==next-file==", 4);
  for (std::size_t i = 0; i < parts.size(); ++i) fuzz::WriteFile(out / names[i], parts[i]);

  // A fresh material system per input, so textures named by earlier inputs do not pile up.
  const std::unique_ptr<IMaterialSystem> materials = CreateMaterialSystem(*api);
  materials->SetWarningHandler([](std::string_view) {});  // the samples' cubemap faces are never built here
  Diagnostics diagnostics;
  const std::optional<LoadedMap> map = LoadCompiledMap(out, "fuzz", *materials, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  if (!map) {
    P9_FUZZ_CHECK(diagnostics.HasErrors());
    return 0;
  }
  for (const LoadedCubemap& cubemap : map->cubemaps) P9_FUZZ_CHECK(cubemap.texture != nullptr && cubemap.cubemap != nullptr);
  return 0;
}
