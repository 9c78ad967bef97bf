// Writing files so that a failed or interrupted write never destroys what was there: the bytes go
// to a temporary file in the same folder, which is flushed and then renamed over the target
// (rename(2) is atomic within a file system).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace p9 {

// Returns an empty string on success, otherwise a message naming the path and the reason. Creates
// missing parent folders.
std::string WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Several outputs replaced together: each is written to a temporary beside its target, and only
// Commit() renames them over their targets, in staging order. A run that fails before Commit
// (or is killed) leaves every earlier output as it was; uncommitted temporaries are removed by
// the destructor.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Writes and flushes `bytes` to a temporary for `path`. Empty string or the error.
  std::string Stage(const std::filesystem::path& path, std::string_view bytes);
  // A temporary path for `path`, for writers that create the file themselves (an image library);
  // whatever is written there is renamed over `path` at Commit(). Creates the parent folders.
  std::filesystem::path StagePath(const std::filesystem::path& path);
  // Renames every staged file over its target. Stops at, and returns, the first failure.
  std::string Commit();
  std::size_t Count() const { return staged_.size(); }

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // temporary, target
};

}  // namespace p9
