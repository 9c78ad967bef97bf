// Shared by fuzz_mdl, fuzz_vvd and fuzz_vtx: the input is one of the three files; the other two
// are the fixture writer's two-body-part model with their checksums set to the input's, so that
// an input the reader accepts also goes through the cross-file checks and the mesh build. Every
// index the build follows must then be in range.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_util.h"
#include "studio/studiomodel.h"
#include "studio_writer.h"

namespace p9::fuzz {

enum class StudioPart { kMdl, kVvd, kVtx };

inline void PutChecksum(std::vector<std::byte>& bytes, std::size_t at, std::int32_t checksum) {
  const auto u = std::bit_cast<std::uint32_t>(checksum);
  for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::byte>((u >> (8 * i)) & 0xFF);
}

inline void CheckDrawMesh(const StudioModelData& model) {
  for (const int skin : {0, 1, 7}) {
    Diagnostics d;
    const auto mesh = BuildStudioDrawMesh(model, skin, d);
    if (!mesh) {
      P9_FUZZ_CHECK(d.HasErrors());
      continue;
    }
    for (const std::uint32_t i : mesh->indices) P9_FUZZ_CHECK(i < mesh->vertices.size());
    P9_FUZZ_CHECK(mesh->indices.size() % 3 == 0);
    for (const StudioDrawBatch& b : mesh->batches) {
      P9_FUZZ_CHECK(b.texture >= 0 && static_cast<std::size_t>(b.texture) < model.mdl.textures.size());
      P9_FUZZ_CHECK(std::size_t{b.first_index} + b.index_count <= mesh->indices.size());
    }
    for (const StudioDrawVertex& v : mesh->vertices)
      P9_FUZZ_CHECK(v.vvd_index >= 0 && static_cast<std::size_t>(v.vvd_index) < model.vvd.vertices.size());
  }
  for (int t = 0; t < static_cast<int>(model.mdl.textures.size()) && t < 4; ++t) (void)StudioMaterialCandidates(model.mdl, t);
}

inline int FuzzStudio(StudioPart part, const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> input = std::as_bytes(std::span(data, size));
  static const test::StudioFixture fixture = test::WriteStudioModel(test::TwoBodyPartsDesc());
  Diagnostics d;
  std::int32_t checksum = 0;
  switch (part) {
    case StudioPart::kMdl: {
      const auto mdl = ReadMdl(input, "fuzz.mdl", d);
      if (!mdl) {
        P9_FUZZ_CHECK(d.HasErrors());
        return 0;
      }
      for (std::size_t i = 0; i < mdl->bones.size(); ++i) P9_FUZZ_CHECK(mdl->bones[i].parent >= -1 && mdl->bones[i].parent < static_cast<int>(i));
      for (const auto& family : mdl->skins)
        for (const int t : family) P9_FUZZ_CHECK(t >= 0 && static_cast<std::size_t>(t) < mdl->textures.size());
      checksum = mdl->checksum;
      break;
    }
    case StudioPart::kVvd: {
      const auto vvd = ReadVvd(input, "fuzz.vvd", d);
      if (!vvd) {
        P9_FUZZ_CHECK(d.HasErrors());
        return 0;
      }
      P9_FUZZ_CHECK(vvd->tangents.empty() || vvd->tangents.size() == vvd->vertices.size());
      P9_FUZZ_CHECK(static_cast<std::int64_t>(vvd->vertices.size()) == vvd->lod_vertices[0]);
      for (const VvdVertex& v : vvd->vertices) P9_FUZZ_CHECK(v.num_bones >= 1 && v.num_bones <= 3);
      checksum = vvd->checksum;
      break;
    }
    case StudioPart::kVtx: {
      const auto vtx = ReadVtx(input, "fuzz.vtx", d);
      if (!vtx) {
        P9_FUZZ_CHECK(d.HasErrors());
        return 0;
      }
      for (const auto& bp : vtx->bodyparts)
        for (const auto& model : bp.models)
          for (const auto& lod : model.lods)
            for (const auto& mesh : lod.meshes)
              for (const auto& group : mesh.strip_groups) {
                for (const std::uint16_t i : group.indices) P9_FUZZ_CHECK(i < group.vertices.size());
                for (const VtxStrip& s : group.strips)
                  P9_FUZZ_CHECK(std::size_t(s.index_offset) + std::size_t(s.num_indices) <= group.indices.size());
              }
      checksum = vtx->checksum;
      break;
    }
  }
  std::vector<std::byte> mdl = fixture.mdl, vvd = fixture.vvd, vtx = fixture.vtx;
  PutChecksum(mdl, 8, checksum), PutChecksum(vvd, 8, checksum), PutChecksum(vtx, 16, checksum);
  const std::span<const std::byte> m = part == StudioPart::kMdl ? input : std::span<const std::byte>(mdl);
  const std::span<const std::byte> v = part == StudioPart::kVvd ? input : std::span<const std::byte>(vvd);
  const std::span<const std::byte> x = part == StudioPart::kVtx ? input : std::span<const std::byte>(vtx);
  Diagnostics load;
  const auto model = LoadStudioModelFromBytes("models/fuzz.mdl", m, v, x, load);
  if (!model) {
        P9_FUZZ_CHECK(load.HasErrors());
        return 0;
      }
  CheckDrawMesh(*model);
  return 0;
}

}  // namespace p9::fuzz
