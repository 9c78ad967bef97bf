// OBJ prop models (engine): LoadObjModel on the input written to a file (it reads a path). On
// success the mesh is what the scene uploads: whole triangles, indices inside the vertex list,
// batches that tile the index list, finite values, bounds that hold every vertex.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/props.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const std::filesystem::path path = fuzz::ScratchDir("obj") / "model.obj";
  fuzz::WriteFile(path, fuzz::AsText(data, size));
  Diagnostics diagnostics;
  const std::optional<ModelMesh> mesh = LoadObjModel(path, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) P9_FUZZ_CHECK(!d.message.empty());
  if (!mesh) {
    P9_FUZZ_CHECK(diagnostics.HasErrors());
    return 0;
  }
  P9_FUZZ_CHECK(!mesh->indices.empty() && mesh->indices.size() % 3 == 0);
  for (const std::uint32_t index : mesh->indices) P9_FUZZ_CHECK(index < mesh->vertices.size());
  std::uint32_t next = 0;
  for (const ModelBatch& batch : mesh->batches) {
    P9_FUZZ_CHECK(batch.first_index == next && batch.index_count > 0 && batch.index_count % 3 == 0);
    next += batch.index_count;
  }
  P9_FUZZ_CHECK(next == mesh->indices.size());
  for (const ModelVertex& v : mesh->vertices) {
    for (int axis = 0; axis < 3; ++axis) {
      P9_FUZZ_CHECK(std::isfinite(v.pos[axis]) && std::isfinite(v.normal[axis]));
      P9_FUZZ_CHECK(v.pos[axis] >= mesh->bounds_min[axis] && v.pos[axis] <= mesh->bounds_max[axis]);
    }
    P9_FUZZ_CHECK(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
  }
  return 0;
}
