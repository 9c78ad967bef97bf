#include "reference/capture.h"

#include "materialsystem/vtf.h"

namespace p9 {
namespace {

Image Opaque(Image image) {
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1.0f;
  return image;
}

Image FullMask(int width, int height) {
  Image mask(width, height);
  std::fill(mask.pixels.begin(), mask.pixels.end(), 1.0f);
  return mask;
}

}  // namespace

CaptureComparison CompareCapture(const BspMap& map, const BspCubemapSample& sample, const std::filesystem::path& rebuilt) {
  CaptureComparison out;
  out.sample = sample.texture, out.size = sample.size;
  out.baked = sample.has_hdr ? "hdr" : "ldr";
  if (!map.pakfile || (!sample.has_hdr && !sample.has_ldr)) {
    out.problem = "the pakfile has no baked VTF for it";
    return out;
  }
  const std::string entry = "materials/" + sample.texture + (sample.has_hdr ? ".hdr.vtf" : ".vtf");
  const FileData data = map.pakfile->Read(entry);
  VtfFile vtf;
  if (const std::string e = data.Ok() ? ParseVtf(data.bytes, map.path.string() + " pakfile " + entry, vtf) : data.error; !e.empty()) {
    out.problem = e;
    return out;
  }
  if (!vtf.IsCubeMap()) {
    out.problem = entry + " is not a cubemap";
    return out;
  }
  std::string error;
  const std::optional<CubeImage> cube = CubeImage::Read(rebuilt, &error);
  if (!cube) {
    out.problem = error;
    return out;
  }
  const int n = vtf.width;
  if (cube->Size() != n || vtf.height != n) {
    out.problem = "the rebuilt cube is " + std::to_string(cube->Size()) + " px, the baked one " + std::to_string(vtf.width) + "x" + std::to_string(vtf.height);
    return out;
  }
  Image baked_strip(n, 6 * n), rebuilt_strip(n, 6 * n);
  for (int face = 0; face < 6; ++face) {
    const Image baked = Opaque(vtf.DecodedSurface(0, 0, face));
    Image ours(n, n);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::vec3 t = cube->Texel(face, x, y);
        float* p = ours.At(x, y);
        p[0] = t.x, p[1] = t.y, p[2] = t.z, p[3] = 1.0f;
        std::copy(p, p + 4, rebuilt_strip.At(x, face * n + y));
        std::copy(baked.At(x, y), baked.At(x, y) + 4, baked_strip.At(x, face * n + y));
      }
    out.faces[static_cast<std::size_t>(face)] = CompareReflection(ours, baked, FullMask(n, n));
  }
  out.overall = CompareReflection(rebuilt_strip, baked_strip, FullMask(n, 6 * n));
  return out;
}

}  // namespace p9
