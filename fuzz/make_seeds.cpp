// Writes the binary seed files of the fuzz corpus with the project's own writers: VTF files of
// every version and several formats (tests/materialsystem/vtf_writer.h) and geometry EXR files
// (texturepack's WriteGeometryExr). Usage: p9_fuzz_make_seeds CORPUS_DIR (writes vtf/ and exr/).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "materialsystem/textureflags.h"
#include "materialsystem/vtf.h"
#include "texturepack/exr.h"
#include "texturepack/pack.h"
#include "vtf_writer.h"

namespace {

using p9::VtfImageFormat;
using p9::test::VtfSpec;

// Payload bytes in file order (smallest mip first, frames, faces), a recognisable ramp.
std::vector<std::byte> Payload(const VtfSpec& spec, int faces) {
  std::vector<std::byte> bytes;
  for (int mip = spec.mips - 1; mip >= 0; --mip) {
    const int w = std::max(1, spec.width >> mip), h = std::max(1, spec.height >> mip);
    const std::size_t size = p9::VtfImageSize(spec.format, w, h) * static_cast<std::size_t>(spec.frames * faces);
    for (std::size_t i = 0; i < size; ++i) bytes.push_back(static_cast<std::byte>((i * 37 + static_cast<std::size_t>(mip)) & 0xFF));
  }
  return bytes;
}

void WriteVtfSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  struct Seed {
    const char* name;
    VtfSpec spec;
    int faces;
  };
  const Seed seeds[] = {
      {"v70_rgba8888.vtf", {.minor = 0, .width = 4, .height = 4}, 1},
      {"v71_bgr888_mips.vtf", {.minor = 1, .width = 8, .height = 4, .format = VtfImageFormat::kBGR888, .mips = 4}, 1},
      {"v72_dxt1.vtf", {.minor = 2, .width = 8, .height = 8, .format = VtfImageFormat::kDXT1, .mips = 4}, 1},
      {"v73_dxt5_crc.vtf", {.minor = 3, .width = 8, .height = 8, .format = VtfImageFormat::kDXT5, .mips = 2, .crc = true}, 1},
      {"v74_i8_frames.vtf", {.minor = 4, .width = 4, .height = 2, .frames = 3, .format = VtfImageFormat::kI8}, 1},
      {"v75_rgba16f.vtf", {.minor = 5, .width = 2, .height = 2, .format = VtfImageFormat::kRGBA16161616F}, 1},
      {"v75_cube_bgra.vtf", {.minor = 5, .width = 4, .height = 4, .flags = p9::TEXTUREFLAGS_ENVMAP,
                             .format = VtfImageFormat::kBGRA8888, .mips = 3}, 6},
      {"v72_cube_sphere_dxt1.vtf", {.minor = 2, .width = 4, .height = 4, .flags = p9::TEXTUREFLAGS_ENVMAP,
                                    .format = VtfImageFormat::kDXT1}, 7},
      {"v75_no_thumbnail_ia88.vtf", {.minor = 5, .width = 3, .height = 5, .format = VtfImageFormat::kIA88,
                                     .thumbnail = false}, 1},
  };
  for (const Seed& seed : seeds) p9::test::SaveBytes((dir / seed.name).string(), p9::test::WriteVtf(seed.spec, Payload(seed.spec, seed.faces)));
}

p9::GeometryRowInput Box(glm::dvec3 origin, p9::GeometryKind kind) {
  p9::GeometryRowInput row;
  row.origin = origin;
  row.kind = kind;
  const glm::dvec3 a = origin - 64.0, b = origin + 64.0;
  if (kind == p9::GeometryKind::kConvexPlanes) {
    row.planes = {{1, 0, 0, b.x}, {-1, 0, 0, -a.x}, {0, 1, 0, b.y}, {0, -1, 0, -a.y}, {0, 0, 1, b.z}, {0, 0, -1, -a.z}};
  } else {
    row.triangles = {{glm::dvec3(a.x, a.y, a.z), glm::dvec3(b.x, a.y, a.z), glm::dvec3(b.x, b.y, a.z)},
                     {glm::dvec3(a.x, a.y, b.z), glm::dvec3(b.x, b.y, b.z), glm::dvec3(a.x, b.y, b.z)}};
  }
  return row;
}

bool WriteExrSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::vector<p9::GeometryRowInput> rows = {Box({0, 0, 48}, p9::GeometryKind::kConvexPlanes),
                                                  Box({512, 0, 48}, p9::GeometryKind::kConcaveTriangles)};
  for (const p9::GeometryPrecision precision : {p9::GeometryPrecision::kRGBA32F, p9::GeometryPrecision::kRGBA16F}) {
    p9::GeometryPackOptions options;
    options.precision = precision;
    const p9::GeometryPackResult packed = p9::PackGeometry(rows, options);
    if (!packed.ok()) {
      std::fprintf(stderr, "make_seeds: packing failed: %s\n", packed.errors.empty() ? "?" : packed.errors[0].c_str());
      return false;
    }
    const std::string path = (dir / ("two_rows_" + std::string(p9::GeometryPrecisionName(precision)) + ".exr")).string();
    if (const std::string error = p9::WriteGeometryExr(path, *packed.texture); !error.empty()) {
      std::fprintf(stderr, "make_seeds: %s\n", error.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: p9_fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::filesystem::path corpus = argv[1];
  WriteVtfSeeds(corpus / "vtf");
  return WriteExrSeeds(corpus / "exr") ? 0 : 1;
}
