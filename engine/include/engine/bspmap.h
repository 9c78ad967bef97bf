// A compiled Source map as VBSP and buildcubemaps left it (docs/bsp.md): the BSP's lumps, its
// pakfile (a zip searched before the game's files, as Source mounts it), the patched materials
// VBSP wrote there for faces that reflect an env_cubemap (the VDC or Mapbase parallax keys included), and
// each cubemap sample's baked VTFs, LDR and HDR. `inspect MAP.bsp`, `render`, `tradeoff` and
// `compare` start here; LoadBspMapSource turns it into the MapSource a Scene draws.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/ext/vector_int3.hpp>

#include "bspfile/bspfaces.h"
#include "bspfile/bspfile.h"
#include "engine/mapsource.h"
#include "filesystem/filesystem.h"
#include "materialsystem/envmapparallaxkeys.h"
#include "filesystem/zip.h"

namespace p9 {

// A patched VMT in the pakfile (VBSP's "patch" { "include" ... "insert"/"replace" { ... } }), read
// with the material system's LoadVmt, so the included base's keys count and "replace" (stock
// VBSP) changes only keys the base sets, as in Source.
struct BspPatchedMaterial {
  std::string name;     // "maps/<map>/<material>_<x>_<y>_<z>" (no "materials/", no ".vmt")
  std::string include;  // the patch's "include" as written ("materials/brick/brickwall001.vmt"); "" for a full material
  std::vector<std::pair<std::string, std::string>> params;  // the resolved material's keys (lowercase), values as written
  // The include (or one it includes) no search path held: the patch was read over an empty base,
  // so its insert keys count and its replace keys and the base's do not. "" when every file was found.
  std::string base_missing;
  std::string Param(std::string_view key) const;  // case-insensitive; "" when absent
  EnvmapParallaxKeys Parallax() const;            // ReadEnvmapParallaxKeys of `params`: the one decision
};

// One dcubemapsample_t with what the pakfile holds for it.
struct BspCubemapSample {
  glm::ivec3 origin{0};
  int size = 32;                 // face pixels (dcubemapsample_t size: 0 = 32, else 1 << (size - 1))
  std::string texture;           // "maps/<map>/c<x>_<y>_<z>"
  bool has_ldr = false;          // materials/<texture>.vtf is in the pakfile
  bool has_hdr = false;          // materials/<texture>.hdr.vtf is in the pakfile
  bool built = false;            // a baked VTF with any texel above black (not VBSP's placeholder)
  std::string vtf_error;         // a baked VTF that could not be read
};

struct BspMap {
  std::filesystem::path path;
  // The name it was compiled under, which its maps/<name>/ patched materials and cubemap
  // textures carry: from the texdata names (a renamed .bsp keeps them), else the file stem.
  std::string name;
  BspFile file;
  // The pakfile lump opened, null when it is empty or unreadable; shared with the FileSystems that
  // mount it (FileSystem::AddPakfile), so its bytes are not copied again for each.
  std::shared_ptr<const ZipArchive> pakfile;
  std::vector<BspCubemapSample> cubemaps;
  std::vector<BspPatchedMaterial> materials;  // pakfile materials/maps/<name>/*.vmt in pakfile order
  std::vector<BspDrawFace> faces;  // the drawn faces (BuildBspFaces), built once for inspect and load
};

// Reads the BSP, opens its pakfile, resolves the patched VMTs over the pakfile alone (a base VMT
// from the game is resolved later: ResolvePatchedMaterials) and checks each baked cubemap (a
// cubemap whose every texel is black is VBSP's placeholder: buildcubemaps never ran). Problems are
// diagnostics naming the file, the lump or pakfile entry and the value; nullopt only when the BSP
// itself is unusable.
[[nodiscard]] std::optional<BspMap> ReadBspMap(const std::filesystem::path& path, Diagnostics& diagnostics);

// Reads again, over `files` (the pakfile mounted at its head, then the game: LoadBspMapSource
// passes the material system's FileSystem), every patched material whose base ReadBspMap did not
// find; a base still missing is a warning naming the material and the include. Load, `inspect
// --game` and `compare --game` all resolve this way, so they see the same keys.
void ResolvePatchedMaterials(BspMap& map, const FileSystem& files, Diagnostics& diagnostics);
// The same over the pakfile and `games` (`--game DIR`, gameinfo.txt's search paths; none: nothing
// to add to ReadBspMap's reading); false when a game cannot be mounted (reported).
[[nodiscard]] bool ResolvePatchedMaterials(BspMap& map, const std::vector<std::filesystem::path>& games, Diagnostics& diagnostics);

// The patched material whose parallax keys a sample takes: the first (pakfile order) whose $envmap
// names the sample's texture (VBSP writes the same keys into every material of one sample);
// nullptr when none binds it.
const BspPatchedMaterial* SampleMaterial(const BspMap& map, const BspCubemapSample& sample);

struct BspLoadOptions {
  // A folder searched before the pakfile (parallax9's own buildcubemaps output, for
  // --rebuild-cubemaps): its materials/maps/<map>/c*.exr replace the baked cubemaps.
  std::filesystem::path rebuilt;
};

// Mounts the pakfile at the head of `materials`' search paths, gives every sample its texture
// (TEXTUREFLAGS_PARALLAX_CUBEMAP; HDR where the pakfile has it, as the HDR renderer reads it)
// with the parallax data of its SampleMaterial (ReadEnvmapParallaxKeys: the VDC or Mapbase keys give
// the OBB mode; none otherwise; each problem a warning naming the material), and builds the world
// from the drawn faces. Patched materials whose base only the game holds are resolved first.
// Static props become MapSource::static_props (CollectStaticProps; a model in no search path is one
// warning per model), lit by the pakfile's sp_hdr_N.vhv / sp_N.vhv (vhv_prefix) when VRAD lit the map.
[[nodiscard]] std::optional<MapSource> LoadBspMapSource(BspMap& map, const BspLoadOptions& options, IMaterialSystem& materials,
                                                        Diagnostics& diagnostics);

// The entity lump as the VMF-shaped entities a MapSource carries (worldspawn apart, hammerid as
// the id where it is a number in int's range, else the entity's index).
VmfMap BspEntitiesAsVmf(const BspMap& map);

// The samples whose baked cubemaps are VBSP's black placeholders, by texture name.
std::vector<std::string> PlaceholderCubemaps(const BspMap& map);

}  // namespace p9
