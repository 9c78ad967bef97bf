// VMT files resolved the way Source's material system reads them (materialsystem/cmaterial.cpp):
// patch files expanded, then fallback and conditional blocks applied for the hardware parallax9
// emulates, then `?`-conditional keys. The result is the flat parameter list a shader receives.
//
// Supported forms (docs/materialsystem.md lists them with examples):
//   * the root key is the shader name, quoted or not; `patch` for patch files:
//     "patch" { "include" "materials/x.vmt" "insert" { ... } "replace" { ... } }, nested up to
//     kMaxPatchDepth levels. insert sets or adds a key; replace only changes keys that exist.
//   * DX level blocks `<dxNN`, `<=dxNN`, `>dxNN`, `>=dxNN` (NN = 60 70 80 81 90 95 98 100, and
//     `dx90_20b` = 95), shader-named fallback blocks `<shader>_dx9`, `_dx90`, `_hdr_dx9`
//     (true) and `_dx8`, `_dx80`, `_dx81`, `_dx7`, `_dx6`, `_ldr` (false), GPU level blocks
//     `GPU<N`, `GPU<=N`, `GPU>N`, `GPU>=N` — blocks nest, true ones merge over their parent in
//     file order.
//   * conditional keys `cond?$key` with cond = srgb, srgb_pc, hdr (true) or ldr, 360, x360, ps3,
//     lowfill (false), or a GPU comparison; `!cond?` negates.
//   * `Proxies` blocks are parsed, their names kept, and not run.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "filesystem/filedata.h"
#include "tier1/diagnostic.h"

namespace p9 {

inline constexpr int kMaxPatchDepth = 10;

// What the fallbacks are evaluated for: a DX9 ps_3_0 card at dxlevel 95, HDR and sRGB on (a
// Source 2013 PC at its highest settings).
struct VmtHardware {
  int dx_level = 95;
  int gpu_level = 3;  // Source's gpu_level 0..3 (low .. very high)
  bool hdr = true;
  bool srgb = true;
};

struct VmtParam {
  std::string key;    // lowercase ("$basetexture"); Source's material vars are case-insensitive
  std::string value;  // as written, after patches and fallbacks
};

struct VmtMaterial {
  std::string shader;                   // the root key as written ("SDK_LightmappedGeneric")
  std::vector<VmtParam> params;         // in first-definition order, one per key
  std::vector<std::string> proxies;     // proxy names, in order (not run)
  std::vector<std::filesystem::path> files;  // every VMT read: the material, then patch includes
  std::vector<std::string> includes;         // each patch's "include" as written, outermost first
  std::vector<std::string> notes;       // things parsed and ignored (proxies, unknown blocks)

  // The parameter's value, or nullopt (key matched case-insensitively).
  std::optional<std::string_view> Find(std::string_view key) const;
};

// Finds a material's file from its name ("dev/dev_measuregeneric01b", no extension), nullopt if
// there is none. Patch includes are given to it with "materials/" and ".vmt" removed.
using VmtFileResolver = std::function<std::optional<std::filesystem::path>(std::string_view name)>;

// Reads a material's file from its name (as VmtFileResolver is given it): kNotFound when there is
// none, kError (with the file, entry and reason) when it is there but cannot be read.
using VmtFileReader = std::function<FileData(std::string_view name)>;

// materials/NAME.vmt through `filesystem`'s search paths (loose folders, VPKs, pakfiles); it must
// outlive the reader.
class FileSystem;
VmtFileReader FileSystemVmtReader(const FileSystem& filesystem);

// Reads material `name`. Syntax errors, missing patch includes, patch cycles or chains deeper than
// kMaxPatchDepth are reported to `diagnostics` (file:line:col where the text has one) and make
// it return nullopt; a material that merely has odd blocks loads with notes.
[[nodiscard]] std::optional<VmtMaterial> LoadVmt(std::string_view name, const VmtFileResolver& resolve, Diagnostics& diagnostics,
                                                 const VmtHardware& hardware = {});
// The same over file contents (VPKs and pakfiles have no path to open); `files` holds each
// file's FileData::origin ("vpk:...:materials/x.vmt").
[[nodiscard]] std::optional<VmtMaterial> LoadVmt(std::string_view name, const VmtFileReader& read, Diagnostics& diagnostics,
                                                 const VmtHardware& hardware = {});

// "dev\\Foo.vmt", "materials/dev/foo" -> "dev/Foo": slashes forward, no leading slash, no
// "materials/" prefix, no ".vmt" (case kept; lookups are case-insensitive).
std::string NormalizeMaterialName(std::string_view name);

// The shader a VMT names, normalised: Mapbase/SDK "SDK_" prefix dropped and Source 2013's
// spelling restored for the shaders it ships ("lightmappedgeneric" -> "LightmappedGeneric").
// Unknown names keep their case.
std::string NormalizeShaderName(std::string_view shader);

}  // namespace p9
