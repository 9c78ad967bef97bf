// VMF (Hammer's map source) as plain data: the blocks vbsp compiles, nothing else.
//
// Follows vbsp's reading: `world` and `entity` blocks with their `solid`, `side`, `dispinfo` and
// `connections` children; `hidden`, `editor`, `visgroup(s)`, `cameras`, `cordon(s)` and
// `viewsettings` are not compiled. Block, class and key names match case-insensitively (real maps
// contain "Parallax_obb").
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "tier1/diagnostic.h"
#include "tier1/strtools.h"  // ParseFiniteNumber and EqualsIgnoreCase, which the map readers share

namespace p9 {

// Hammer's "[x y z shift] scale" texture axis.
struct VmfTextureAxis {
  glm::dvec3 axis{0.0};
  double shift = 0;
  double scale = 0.25;
};

// A side's `dispinfo` block: Hammer's displacement of the side's face (vbsp's mapdispinfo_t).
// Per-vertex data is row-major, index = row * (2^power + 1) + column, from the VMF's "rowN" keys:
// row N runs along the base quad's edge from corner 0 to corner 1, the values of a row along the
// edge from corner 0 to corner 3 (CCoreDispInfo::GenerateDispSurf). A block or row the file leaves
// out stays zero, as in vbsp (a zero normal means that vertex has no displacement).
struct VmfDispInfo {
  int power = 0;                       // 2, 3 or 4: (2^power + 1)^2 vertices
  glm::dvec3 start_position{0.0};      // "startposition": picks the base quad's corner 0
  double elevation = 0;                // along the face normal, for the whole surface
  bool subdiv = false;                 // Hammer's subdivision flag (editing only)
  int flags = 0;                       // SURF_NOPHYSICS_COLL... (collision only)
  std::vector<glm::dvec3> normals;     // "normals": unit directions of the displacement field
  std::vector<double> distances;       // "distances": how far along each normal
  std::vector<glm::dvec3> offsets;     // "offsets": added as they are
  std::vector<glm::dvec3> offset_normals;  // "offset_normals": Hammer's editing data, not geometry
  std::vector<double> alphas;          // "alphas": blend between the material's two textures (0..255)

  int VertsPerSide() const { return (1 << power) + 1; }
};

struct VmfSide {
  int id = 0;
  std::array<glm::dvec3, 3> points{};  // "plane": three points, clockwise seen from outside
  std::string material;
  VmfTextureAxis uaxis, vaxis;
  double rotation = 0;
  int lightmapscale = 16;
  int smoothing_groups = 0;
  bool has_dispinfo = false;  // the side has a `dispinfo` block (even one that was refused)
  std::optional<VmfDispInfo> dispinfo{};  // the parsed block; nullopt when absent or refused
};

struct VmfSolid {
  int id = 0;
  std::vector<VmfSide> sides;
};

struct VmfKeyValue {
  std::string key, value;
};

struct VmfEntity {
  int id = 0;
  std::string classname;  // as written; compare with EqualsIgnoreCase
  std::vector<VmfKeyValue> keys;  // every key in file order (duplicates kept)
  std::vector<VmfSolid> solids;
  std::vector<VmfKeyValue> connections;  // outputs: "OnTrigger" "target,input,param,delay,times"

  // First value of `key` (case-insensitive), or nullopt.
  std::optional<std::string_view> Get(std::string_view key) const;
  std::string_view GetOr(std::string_view key, std::string_view fallback) const;
};

struct VmfMap {
  std::string file;
  VmfEntity world;                 // classname worldspawn
  std::vector<VmfEntity> entities;  // point and brush entities, in file order
};

// Reads a VMF. Syntax errors (from tier1's KeyValues) and bad values (a "plane" that is not three
// points, non-numeric ids, a dispinfo power other than 2-4 or a row with the wrong number of
// values...) are reported to `diagnostics` naming the file, entity, solid and side
// ids and the offending value; the offending side or solid is left out (for a bad `dispinfo`, only
// the displacement: the side keeps `has_dispinfo` and is not drawn). Returns nullopt only when
// the file cannot be read or has no `world` block.
[[nodiscard]] std::optional<VmfMap> LoadVmf(const std::filesystem::path& path, Diagnostics& diagnostics);
[[nodiscard]] std::optional<VmfMap> LoadVmfFromBuffer(const std::string& name, std::string_view text, Diagnostics& diagnostics);

}  // namespace p9
