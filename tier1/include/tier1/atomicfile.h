// Writing files so that a failed or interrupted write never destroys what was there: the bytes go
// to a temporary file in the same folder, which is flushed and then renamed over the target
// (rename(2) is atomic within a file system: another process, or the folder after a crash, sees
// the old file or the new one, never a part of either).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace p9 {

// Returns an empty string on success, otherwise a message naming the path and the reason. Creates
// missing parent folders. The new file gets the replaced file's permission bits, or 0666 less the
// umask when there was none; the folder is flushed after the rename, so the new name is durable.
[[nodiscard]] std::string WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// The commit journal's file name, in the folder that is the common parent of a commit's targets.
inline constexpr std::string_view kCommitJournalName = ".p9-commit";

// Several outputs replaced together: each is written to a temporary beside its target, and only
// Commit() renames them over their targets, in staging order. A run that fails before Commit
// leaves every earlier output as it was; uncommitted temporaries are removed by the destructor.
//
// One rename is atomic, a set of renames is not, so Commit is made crash-atomic by roll-forward
// journaling, as a write-ahead log does it: before the first rename it writes (atomically, and
// flushed with the folder) a journal listing every (temporary, target) pair in the targets'
// common parent folder; then it renames; then it removes the journal. A process killed (or a
// machine that loses power) before the journal is on disk leaves every target as it was; one
// killed after it leaves a journal whose temporaries are all whole, so RecoverInterruptedCommit
// can finish the renames and every target is new. Either way no reader that recovers first sees a
// mix of old and new outputs. Temporaries are named `.<target>.p9tmp-<pid>-…`; those of a
// process that died before its journal was written are removed by the next Commit to the same
// targets. Commits into one folder are serialised with flock(2) on the folder.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Writes and flushes (fsync) `bytes` to a temporary for `path`. Empty string or the error.
  [[nodiscard]] std::string Stage(const std::filesystem::path& path, std::string_view bytes);
  // A temporary path for `path`, for writers that create the file themselves (an image library);
  // whatever is written there is flushed and renamed over `path` at Commit(). The temporary keeps
  // the target's extension. Creates the parent folders.
  std::filesystem::path StagePath(const std::filesystem::path& path);
  // First finishes a commit a killed process left in the same folder (RecoverInterruptedCommit),
  // then flushes the StagePath temporaries and their folders, writes the journal (when more than
  // one file is staged), renames every staged file over its target and removes the journal.
  // Returns the first failure. A failure before the journal is written changes no target (the
  // temporaries stay staged until the destructor); a rename that fails after it leaves the journal
  // and the remaining temporaries on disk, so the next Commit or RecoverInterruptedCommit in that
  // folder finishes the set.
  [[nodiscard]] std::string Commit();
  std::size_t Count() const { return staged_.size(); }

 private:
  struct Entry {
    std::filesystem::path temp, target;
    bool flushed = false;  // Stage flushes its own temporaries; StagePath's are flushed at Commit
  };
  std::vector<Entry> staged_;
};

// Finishes a StagedFiles::Commit that was interrupted in `dir` (the common parent folder of its
// targets, e.g. a compile's output folder): when `dir/.p9-commit` exists, renames each listed
// temporary that still exists over its target (those that are gone were renamed before the
// interruption), flushes, and removes the journal. Returns an empty string when there was nothing
// to do or the commit was finished, otherwise an error naming the path. A malformed journal (bad
// header, count or checksum, a path outside `dir`, a temporary that is not its target's) is an
// error naming the journal and nothing it lists is renamed; the journal is left for a person to
// look at. Readers of a folder written with StagedFiles call this before reading it.
[[nodiscard]] std::string RecoverInterruptedCommit(const std::filesystem::path& dir);

}  // namespace p9
