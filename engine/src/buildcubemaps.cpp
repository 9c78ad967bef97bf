#include "engine/buildcubemaps.h"

#include <glm/geometric.hpp>

#include "bitmap/imageio.h"
#include "tier1/atomicfile.h"

namespace p9 {
namespace {

// D3D9 / GL cube face table: forward, and the direction of increasing t (down the image).
struct FaceBasis {
  glm::dvec3 forward, down;
};
constexpr FaceBasis kFaces[6] = {{{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                                 {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}}};

Image MirrorColumns(const Image& in) {
  Image out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) std::copy(in.At(in.width - 1 - x, y), in.At(in.width - 1 - x, y) + 4, out.At(x, y));
  return out;
}

// OpenEXR's cube environment: the six faces as one vertical strip, +X -X +Y -Y +Z -Z.
std::string WriteCubeExr(const std::filesystem::path& path, const std::array<Image, 6>& faces) {
  const int n = faces[0].width;
  Image strip(n, 6 * n);
  strip.pixels.clear();
  for (const Image& f : faces) strip.pixels.insert(strip.pixels.end(), f.pixels.begin(), f.pixels.end());
  StagedFiles staged;
  if (std::string error = StageImageFile(staged, path, strip, {ExrPixels::kHalf, "CubeFace Environment"}); !error.empty()) return error;
  return staged.Commit();
}

std::string LinkIntoMaterials(const std::filesystem::path& out_dir, const std::string& map, const std::string& name) {
  const auto link = out_dir / "materials" / "maps" / map / (name + ".exr");
  std::error_code ec;
  std::filesystem::create_directories(link.parent_path(), ec);
  if (std::filesystem::is_symlink(link, ec)) return {};
  std::filesystem::create_symlink(std::filesystem::path("../../../cubemaps") / (name + ".exr"), link, ec);
  return ec ? link.string() + ": cannot link the cubemap: " + ec.message() : std::string();
}

// One face, rendered into a size x size half-float target and read back in texel layout.
Image RenderFace(Scene& scene, IShaderAPI& api, const glm::dvec3& origin, int face, int size) {
  const ShaderAPITextureHandle_t color = api.CreateTexture({"_rt_cubemapface", TextureType::k2D, ImageFormat::kRGBA16F, size, size, 1, true});
  const ShaderAPITextureHandle_t depth = api.CreateTexture({"_rt_cubemapdepth", TextureType::k2D, ImageFormat::kDepth24, size, size, 1, true});
  api.SetRenderTarget(color, 0, depth);
  api.SetViewport(0, 0, size, size);
  const float black[4] = {0, 0, 0, 1};
  api.ClearBuffers(true, true, black, 1.0f);
  MaterialViewState view;
  const auto rows = CubeFaceViewProjection(origin, face);
  for (std::size_t r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view.view_projection[r * 4 + static_cast<std::size_t>(c)] = rows[r][c];
  view.eye_position = {static_cast<float>(origin.x), static_cast<float>(origin.y), static_cast<float>(origin.z)};
  scene.Draw(view);
  Image image = MirrorColumns(api.ReadRenderTarget(color));
  api.SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  api.DeleteTexture(color);
  api.DeleteTexture(depth);
  return image;
}

}  // namespace

std::array<glm::vec4, 4> CubeFaceViewProjection(const glm::dvec3& origin, int face, double z_near, double z_far) {
  const FaceBasis& b = kFaces[face];
  const glm::dvec3 up = -b.down;
  const glm::dvec3 right = glm::cross(b.forward, up);  // the camera's right-hand rule (engine/camera.h)
  const double q = z_far / (z_far - z_near);
  auto row = [](const glm::dvec3& axis, double w) { return glm::vec4(glm::dvec4(axis, w)); };
  return {row(right, -glm::dot(right, origin)), row(up, -glm::dot(up, origin)),
          row(b.forward * q, -glm::dot(b.forward, origin) * q - z_near * q), row(b.forward, -glm::dot(b.forward, origin))};
}

std::string BuildCubemaps(Scene& scene, IShaderAPI& api, const std::filesystem::path& out_dir, const BuildCubemapsOptions& options) {
  const LoadedMap& map = scene.Compiled();
  const auto write_all = [&](bool black, int pass) -> std::string {
    for (std::size_t i = 0; i < map.cubemaps.size(); ++i) {
      const VpdData& vpd = map.cubemaps[i].vpd;
      const int size = black ? 1 : (options.size_override > 0 ? options.size_override : vpd.size);
      std::array<Image, 6> faces;
      for (int f = 0; f < 6; ++f) {
        faces[static_cast<std::size_t>(f)] = black ? Image(1, 1) : RenderFace(scene, api, vpd.origin, f, size);
        if (black) faces[static_cast<std::size_t>(f)].pixels[3] = 1;
      }
      if (std::string e = WriteCubeExr(out_dir / "cubemaps" / (vpd.name + ".exr"), faces); !e.empty()) return e;
      if (std::string e = LinkIntoMaterials(out_dir, map.name, vpd.name); !e.empty()) return e;
      if (!black && options.progress)
        options.progress("pass " + std::to_string(pass) + "/" + std::to_string(options.passes) + ": [" + std::to_string(i + 1) + "/" +
                         std::to_string(map.cubemaps.size()) + "] " + vpd.name + " (" + std::to_string(size) + " px)");
    }
    Diagnostics d;
    scene.ReloadCubemaps(d);
    return d.Empty() ? std::string() : d.ToString();
  };
  // Pass 0 makes every cubemap black, so the first real pass shows no error checks in reflections.
  if (std::string e = write_all(true, 0); !e.empty()) return e;
  for (int pass = 1; pass <= options.passes; ++pass)
    if (std::string e = write_all(false, pass); !e.empty()) return e;
  return {};
}

}  // namespace p9
