#include "textureloader.h"

#include "imagefiles.h"
#include "materialsystem/textureflags.h"
#include "texturesearch.h"

namespace p9 {
namespace {

constexpr const char* kExtensions[] = {"vtf", "png", "tga", "jpg", "hdr", "exr"};

LoadResult Failed(std::string error) {
  LoadResult result;
  result.status = LoadStatus::kError;
  result.error = std::move(error);
  return result;
}

std::vector<Image> ImagesFor(ImageFile& file, std::uint32_t flags) {
  const Image& image = file.image;
  if (file.envmap == "CubeFace Environment" && image.height == 6 * image.width) {
    const CubeFaces faces = CubeFromStrip(image);
    return {faces.begin(), faces.end()};
  }
  const bool wants_cube = (flags & (TEXTUREFLAGS_ENVMAP | TEXTUREFLAGS_PARALLAX_CUBEMAP)) != 0;
  if (file.envmap == "LatLong Environment" || (wants_cube && image.width == 2 * image.height)) {
    const CubeFaces faces = CubeFromLatLong(image, std::max(1, image.height / 2));
    return {faces.begin(), faces.end()};
  }
  return {std::move(file.image)};
}

LoadResult LoadVtf(const FileData& data) {
  if (!data.Ok()) return Failed(data.error);
  LoadResult result;
  result.path = data.origin;
  VtfFile vtf;
  if (std::string error = ParseVtf(data.bytes, data.origin, vtf); !error.empty()) return Failed(error);
  result.bits = BitsFromVtf(std::move(vtf));
  result.status = LoadStatus::kOk;
  return result;
}

// An image file OpenImageIO reads from disk (loose only).
LoadResult LoadFile(const std::filesystem::path& path, std::uint32_t flags) {
  LoadResult result;
  result.path = path.string();
  ImageFile file;
  if (std::string error = ReadImage(result.path, file); !error.empty()) return Failed(error);
  const ImageFormat format = file.is_float ? ImageFormat::kRGBA16F : ImageFormat::kRGBA8;
  result.bits = BitsFromImages(ImagesFor(file, flags), (flags & TEXTUREFLAGS_NOMIP) != 0, format);
  result.status = LoadStatus::kOk;
  return result;
}

bool SameLayout(const TextureBits& a, const TextureBits& b) {
  return a.width == b.width && a.height == b.height && a.mips == b.mips && a.format == b.format && a.gl_compressed == b.gl_compressed;
}

// Six 2D textures become one cube; all must share size, mips and format, as D3D9 cube faces do.
LoadResult CombineFaces(std::vector<LoadResult> faces) {
  LoadResult cube;
  cube.status = LoadStatus::kOk;
  cube.path = faces[0].path;
  TextureBits& bits = cube.bits;
  bits = faces[0].bits;
  bits.faces = 6;
  bits.frames = 1;
  bits.surfaces.assign(static_cast<std::size_t>(6 * bits.mips), {});
  for (int face = 0; face < 6; ++face) {
    TextureBits& source = faces[static_cast<std::size_t>(face)].bits;
    if (source.faces != 1 || !SameLayout(source, faces[0].bits) || source.width != source.height)
      return Failed(faces[static_cast<std::size_t>(face)].path + ": cube face is " + std::to_string(source.width) + "x" +
                    std::to_string(source.height) + "; every face must be square and match " + faces[0].path);
    bits.flags |= source.flags;
    for (int mip = 0; mip < bits.mips; ++mip) bits.Surface(0, mip, face) = std::move(source.Surface(0, mip, 0));
  }
  return cube;
}

// One file of search path `index`: a VTF read through the file system, an image file only when
// it is loose. kNotFound when the path does not have it.
LoadResult LoadOne(const FileSystem& filesystem, std::size_t index, const std::string& relative, std::uint32_t flags) {
  if (ToLower(relative).ends_with(".vtf")) {
    const FileData data = filesystem.ReadFileFrom(index, relative);
    return data.status == ReadStatus::kNotFound ? LoadResult{} : LoadVtf(data);
  }
  const std::optional<FileLocation> found = filesystem.FindIn(index, relative);
  if (!found || !found->loose) return {};
  return LoadFile(*found->loose, flags);
}

LoadResult LoadFaces(const FileSystem& filesystem, std::size_t index, const std::string& name, std::uint32_t flags) {
  for (const char* ext : kExtensions) {
    std::vector<LoadResult> faces;
    for (const char* suffix : kCubeFaceSuffixes) {
      LoadResult face = LoadOne(filesystem, index, "materials/" + name + suffix + "." + ext,
                                flags & ~std::uint32_t{TEXTUREFLAGS_ENVMAP | TEXTUREFLAGS_PARALLAX_CUBEMAP});
      if (face.status == LoadStatus::kNotFound) break;
      faces.push_back(std::move(face));
      if (faces.back().status != LoadStatus::kOk) return faces.back();
    }
    if (faces.size() == 6) return CombineFaces(std::move(faces));
  }
  return {};
}

}  // namespace

LoadResult LoadTexture(const FileSystem& filesystem, const std::string& name, std::uint32_t flags) {
  // Source's CTexture reads an environment map's HDR file, NAME.hdr.vtf (buildcubemaps writes both
  // in an HDR map), before NAME.vtf when the renderer is HDR, as parallax9's always is (RGBA16F).
  const bool envmap = (flags & (TEXTUREFLAGS_ENVMAP | TEXTUREFLAGS_PARALLAX_CUBEMAP)) != 0;
  for (std::size_t index = 0; index < filesystem.SearchPathCount(); ++index) {
    if (envmap)
      if (LoadResult hdr = LoadOne(filesystem, index, "materials/" + name + ".hdr.vtf", flags); hdr.status != LoadStatus::kNotFound) return hdr;
    for (const char* ext : kExtensions)
      if (LoadResult one = LoadOne(filesystem, index, "materials/" + name + "." + ext, flags); one.status != LoadStatus::kNotFound)
        return one;
    if (LoadResult faces = LoadFaces(filesystem, index, name, flags); faces.status != LoadStatus::kNotFound) return faces;
  }
  return {};
}

}  // namespace p9
