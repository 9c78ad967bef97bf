// VRAD's static prop lighting (engine/staticproplight.h): ReadVhv on the raw bytes, then the file
// matched to the test block model (tests/bsp/bsp_studio_fixture.h) as the scene matches it.
#include <optional>
#include <span>

#include "bsp_studio_fixture.h"
#include "engine/staticproplight.h"
#include "studio/studiomodel.h"

namespace {

const p9::StudioModelData& Block() {
  static const p9::StudioModelData model = [] {
    const p9::test::StudioFixture f = p9::test::BlockFixture();
    p9::Diagnostics d;
    return p9::LoadStudioModelFromBytes(p9::test::kBlockModel, f.mdl, f.vvd, f.vtx, d).value();
  }();
  return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  p9::Diagnostics d;
  if (const std::optional<p9::VhvFile> vhv = p9::ReadVhv(bytes, "sp_0.vhv", d)) static_cast<void>(p9::VhvVertexLight(*vhv, Block(), "sp_0.vhv", d));
  return 0;
}
