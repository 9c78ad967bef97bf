// FileSystem: the search-path list (Source: CBaseFileSystem::m_SearchPaths, searched in order;
// pack files added with PATH_ADD_TO_HEAD go first).
#include "filesystem/filesystem.h"

#include <fstream>
#include <iterator>
#include <system_error>

#include "filesystem/vpk.h"
#include "filesystem/zip.h"

namespace p9 {

struct FileSystem::Path {
  std::filesystem::path directory;  // a loose folder
  std::unique_ptr<VpkArchive> vpk;
  std::shared_ptr<const ZipArchive> zip;

  std::string Describe() const {
    if (vpk) return "vpk:" + vpk->Path().string();
    if (zip) return "pak:" + zip->Name();
    return "dir:" + directory.string();
  }
};

namespace {

FileData ReadLoose(const std::filesystem::path& path) {
  FileData data;
  data.origin = path.string();
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars;
  if (in) chars.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) {
    data.status = ReadStatus::kError;
    data.error = path.string() + ": cannot read";
    return data;
  }
  data.bytes.resize(chars.size());
  for (std::size_t i = 0; i < chars.size(); ++i) data.bytes[i] = static_cast<std::byte>(chars[i]);
  data.status = ReadStatus::kOk;
  return data;
}

}  // namespace

FileSystem::FileSystem() = default;
FileSystem::~FileSystem() = default;
FileSystem::FileSystem(FileSystem&&) noexcept = default;
FileSystem& FileSystem::operator=(FileSystem&&) noexcept = default;

std::string FileSystem::AddDirectory(const std::filesystem::path& directory, Position where) {
  std::error_code code;
  if (std::filesystem::exists(directory, code) && !std::filesystem::is_directory(directory, code))
    return directory.string() + ": not a folder";
  auto path = std::make_unique<Path>();
  path->directory = directory;
  paths_.insert(where == kHead ? paths_.begin() : paths_.end(), std::move(path));
  return "";
}

std::string FileSystem::AddVpk(const std::filesystem::path& vpk_path, Position where) {
  std::string error;
  auto path = std::make_unique<Path>();
  path->vpk = VpkArchive::Open(VpkDirectoryFile(vpk_path), error);
  if (!path->vpk) return error;
  paths_.insert(where == kHead ? paths_.begin() : paths_.end(), std::move(path));
  return "";
}

std::string FileSystem::AddPakfile(std::vector<std::byte> zip, std::string name) {
  std::string error;
  auto path = std::make_unique<Path>();
  path->zip = ZipArchive::Open(std::move(zip), std::move(name), error);
  if (!path->zip) return error;
  paths_.insert(paths_.begin(), std::move(path));
  return "";
}

void FileSystem::AddPakfile(std::shared_ptr<const ZipArchive> zip) {
  if (!zip) return;
  auto path = std::make_unique<Path>();
  path->zip = std::move(zip);
  paths_.insert(paths_.begin(), std::move(path));
}

bool FileSystem::AddGame(const std::filesystem::path& directory, Diagnostics& diagnostics) {
  std::error_code code;
  if (!std::filesystem::is_directory(directory, code)) {
    diagnostics.Error({directory.string(), 0, 0}, "game folder does not exist");
    return false;
  }
  if (!std::filesystem::is_regular_file(directory / "gameinfo.txt", code)) {
    (void)AddDirectory(directory);  // cannot fail: it is a folder
    return true;
  }
  GameInfo info;
  if (!ReadGameInfo(directory, info, diagnostics)) return false;
  bool ok = true;
  for (const GameInfoSearchPath& entry : info.search_paths) {
    const std::string error = entry.kind == SearchPathKind::kVpk ? AddVpk(entry.path) : AddDirectory(entry.path);
    if (!error.empty()) {
      diagnostics.Error({info.file.string(), entry.line, 0}, "search path " + QuoteForMessage(entry.value) + ": " + error);
      ok = false;
    }
  }
  return ok;
}

std::optional<FileLocation> FileSystem::FindIn(std::size_t index, std::string_view relative) const {
  if (index >= paths_.size()) return std::nullopt;
  const Path& path = *paths_[index];
  if (path.vpk) {
    const VpkEntry* entry = path.vpk->Find(relative);
    if (entry == nullptr) return std::nullopt;
    return FileLocation{index, "vpk:" + path.vpk->Path().string() + ":" + entry->path, std::nullopt};
  }
  if (path.zip) {
    if (!path.zip->Contains(relative)) return std::nullopt;
    return FileLocation{index, "pak:" + path.zip->Name() + ":" + std::string(relative), std::nullopt};
  }
  auto loose = ResolveCaseInsensitive(path.directory, relative);
  if (!loose) return std::nullopt;
  return FileLocation{index, loose->string(), loose};
}

std::optional<FileLocation> FileSystem::Find(std::string_view relative) const {
  for (std::size_t i = 0; i < paths_.size(); ++i)
    if (auto found = FindIn(i, relative)) return found;
  return std::nullopt;
}

FileData FileSystem::ReadFileFrom(std::size_t index, std::string_view relative) const {
  if (index >= paths_.size()) return {};
  const Path& path = *paths_[index];
  if (path.vpk) return path.vpk->Read(relative);
  if (path.zip) return path.zip->Read(relative);
  const auto loose = ResolveCaseInsensitive(path.directory, relative);
  return loose ? ReadLoose(*loose) : FileData{};
}

FileData FileSystem::ReadFile(std::string_view relative) const {
  for (std::size_t i = 0; i < paths_.size(); ++i)
    if (FileData data = ReadFileFrom(i, relative); data.status != ReadStatus::kNotFound) return data;
  return {};
}

std::size_t FileSystem::SearchPathCount() const { return paths_.size(); }

std::vector<std::string> FileSystem::SearchPaths() const {
  std::vector<std::string> out;
  for (const auto& path : paths_) out.push_back(path->Describe());
  return out;
}

}  // namespace p9
