// FileSystem: an ordered list of search paths (Source: IBaseFileSystem / CBaseFileSystem in
// filesystem_stdio). A relative name ("materials/dev/x.vmt") is looked up in each path in
// order and the first that has it wins. Paths are loose folders, VPK archives and in-memory zips
// (a map's pakfile, which Source adds at the head: the map's own files beat the game's).
// Names are case-insensitive and take either slash in every kind of path, as on Windows.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "filesystem/filedata.h"
#include "filesystem/gameinfo.h"
#include "tier1/diagnostic.h"

namespace p9 {

class VpkArchive;
class ZipArchive;

// `relative` (either slash) under `root`, each component matched exactly first, then
// case-insensitively. Returns the regular file's path, or nothing; ".." is refused so names stay
// inside `root`.
[[nodiscard]] std::optional<std::filesystem::path> ResolveCaseInsensitive(const std::filesystem::path& root, std::string_view relative);

// Where a name was found.
struct FileLocation {
  std::size_t search_path = 0;  // index into SearchPaths()
  std::string origin;           // as FileData::origin
  std::optional<std::filesystem::path> loose;  // the file, for a loose folder
};

class FileSystem {
 public:
  FileSystem();
  ~FileSystem();
  FileSystem(FileSystem&&) noexcept;
  FileSystem& operator=(FileSystem&&) noexcept;

  // Where a path goes (Source: SearchPathAdd_t, PATH_ADD_TO_TAIL / PATH_ADD_TO_HEAD).
  enum Position { kTail, kHead };

  // A loose folder at the tail (Source: AddSearchPath(path, "GAME", PATH_ADD_TO_TAIL)), or at the
  // head (a folder whose files must beat everything mounted so far, even a pakfile: parallax9's
  // own rebuilt cubemaps of a BSP). A folder that does not exist yet is kept, as Source keeps it
  // (a tool may write there later). Empty string, or the error (the path is a file).
  [[nodiscard]] std::string AddDirectory(const std::filesystem::path& directory, Position where = kTail);
  // A VPK at the tail (or the head): NAME_dir.vpk, NAME.vpk standing for NAME_dir.vpk when that
  // exists (as gameinfo.txt writes them), or a single-file VPK. Empty string, or the error.
  [[nodiscard]] std::string AddVpk(const std::filesystem::path& path, Position where = kTail);
  // A zip held in memory at the HEAD (Source: the BSP's pakfile lump, searched first).
  [[nodiscard]] std::string AddPakfile(std::vector<std::byte> zip, std::string name);
  // An open zip at the HEAD, shared rather than copied (a map's pakfile, held once by the BspMap
  // and by every FileSystem that mounts it). Null is ignored.
  void AddPakfile(std::shared_ptr<const ZipArchive> zip);
  // `--game DIR`: DIR/gameinfo.txt's content search paths in its order when it exists, else DIR
  // itself as a loose folder. Missing paths are warnings; false on errors.
  [[nodiscard]] bool AddGame(const std::filesystem::path& directory, Diagnostics& diagnostics);

  [[nodiscard]] FileData ReadFile(std::string_view relative) const;
  // The same in one search path only (callers that try several names per path, in path order).
  [[nodiscard]] FileData ReadFileFrom(std::size_t search_path, std::string_view relative) const;
  [[nodiscard]] std::optional<FileLocation> Find(std::string_view relative) const;
  [[nodiscard]] std::optional<FileLocation> FindIn(std::size_t search_path, std::string_view relative) const;
  bool Exists(std::string_view relative) const { return Find(relative).has_value(); }

  std::size_t SearchPathCount() const;
  // One line per path, in search order: "dir:/games/hl2", "vpk:/games/hl2/x_dir.vpk", "pak:maps/x.bsp".
  std::vector<std::string> SearchPaths() const;

 private:
  struct Path;
  std::vector<std::unique_ptr<Path>> paths_;
};

}  // namespace p9
