// Compiled maps (bspfile): ParseBsp on the raw bytes; on success every index BuildBspFaces and
// the writer follow is in range (ParseBsp neutralises bad ones), the faces build, and the map
// writes and reads back.
#include <cstddef>
#include <cstdint>
#include <span>

#include "bspfile/bspfaces.h"
#include "bspfile/bspfile.h"
#include "fuzz_util.h"

namespace {

template <typename T>
bool InRange(std::int64_t index, const std::vector<T>& v) { return index >= 0 && index < static_cast<std::int64_t>(v.size()); }

void CheckIndices(const p9::BspFile& file) {
  for (const p9::BspFace& face : file.faces) {
    if (face.numedges == 0) continue;
    P9_FUZZ_CHECK(face.texinfo == -1 || InRange(face.texinfo, file.texinfo));
    P9_FUZZ_CHECK(face.dispinfo == -1 || InRange(face.dispinfo, file.dispinfo));
    P9_FUZZ_CHECK(InRange(face.planenum, file.planes));
    P9_FUZZ_CHECK(face.firstedge >= 0 && std::int64_t{face.firstedge} + face.numedges <= static_cast<std::int64_t>(file.surfedges.size()));
  }
  for (const p9::BspTexinfo& t : file.texinfo) P9_FUZZ_CHECK(t.texdata == -1 || InRange(t.texdata, file.texdata));
  for (const p9::BspStaticProp& prop : file.static_props.props) P9_FUZZ_CHECK(InRange(prop.prop_type, file.static_props.models));
  for (const p9::BspCubemap& cubemap : file.cubemaps) P9_FUZZ_CHECK(cubemap.Pixels() >= 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  p9::Diagnostics diagnostics;
  const std::optional<p9::BspFile> file = p9::ParseBsp(std::as_bytes(std::span(data, size)), "fuzz.bsp", diagnostics);
  if (!file) {
    P9_FUZZ_CHECK(diagnostics.HasErrors());
    return 0;
  }
  CheckIndices(*file);
  const std::vector<p9::BspDrawFace> faces = p9::BuildBspFaces(*file);
  for (const p9::BspDrawFace& face : faces)
    for (const std::uint32_t index : face.indices) P9_FUZZ_CHECK(index < face.vertices.size());
  p9::BspWriteOptions options;
  options.version = file->version;
  options.l4d2_header = file->l4d2_header;
  p9::Diagnostics again;
  P9_FUZZ_CHECK(p9::ParseBsp(p9::WriteBsp(*file, options), "rewrite.bsp", again).has_value());
  return 0;
}
