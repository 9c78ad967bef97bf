// The .vtx reader (studio): ReadVtx on the raw bytes, then the file with the
// fixture's other two through LoadStudioModelFromBytes and BuildStudioDrawMesh (fuzz_studio.h).
#include "fuzz_studio.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return p9::fuzz::FuzzStudio(p9::fuzz::StudioPart::kVtx, data, size);
}
