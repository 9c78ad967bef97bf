#include "tier1/atomicfile.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tier1/faultpoint.h"

namespace p9 {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTempMarker = ".p9tmp-";
constexpr std::string_view kJournalHeader = "parallax9 commit journal 1";

std::string Failure(const fs::path& path, const char* what) {
  return path.string() + ": " + what + ": " + std::strerror(errno);
}

bool WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// A file descriptor closed at scope exit.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// fsync(2) of a file flushes its data but not the folder entry naming it; a rename or a new file
// is durable only once its folder is flushed too.
bool SyncPath(const fs::path& path, int flags) {
  const Fd fd(::open(path.empty() ? "." : path.c_str(), flags | O_CLOEXEC));
  return fd.get() >= 0 && ::fsync(fd.get()) == 0;
}
bool SyncDir(const fs::path& dir) { return SyncPath(dir, O_RDONLY | O_DIRECTORY); }

// `.<target name>.p9tmp-<pid>-`: the start of every temporary this process makes for `path`.
std::string TempPrefix(const fs::path& path) {
  return "." + path.filename().string() + std::string(kTempMarker) + std::to_string(::getpid()) + "-";
}

std::atomic<unsigned> temp_serial{0};

// A replaced file keeps its permission bits (as an editor's save does); a new one gets 0666 less
// the umask, as open(2) gives any file. `fd` is the temporary, created with 0666 & ~umask.
bool KeepTargetMode(int fd, const fs::path& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) return errno == ENOENT;
  return ::fchmod(fd, st.st_mode & 07777) == 0;
}

// Writes `bytes` to a new temporary file beside `path` and flushes it; sets `temp`.
std::string WriteTemporary(const fs::path& path, std::string_view bytes, std::string& temp) {
  std::error_code ec;
  const auto parent = path.parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  // Not mkstemp: its 0600 would have to be widened by hand, ignoring the umask. O_EXCL makes the
  // name ours; a leftover of an earlier process with the same pid makes us try the next serial.
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    temp = (parent / (TempPrefix(path) + "w" + std::to_string(temp_serial.fetch_add(1)))).string();
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) return Failure(path, "cannot create a temporary file");
  const bool moded = KeepTargetMode(fd, path);
  const bool written = moded && WriteAll(fd, bytes) && ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!written) {
    ::unlink(temp.c_str());
    errno = saved;
    return Failure(path, moded ? "write failed" : "cannot give the temporary file the mode of the file it replaces");
  }
  return {};
}

std::uint64_t Fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string Hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// A journal path must stay inside the journal's folder: relative, no `..`, no empty name.
bool InsideFolder(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute() || relative.has_root_name()) return false;
  for (const fs::path& part : relative) {
    if (part == ".." || part == "." || part.empty()) return false;
  }
  return true;
}

// Is `temp` a temporary StagedFiles makes for `target` (same folder, `.<name>.p9tmp-<pid>-…`)?
// Returns the pid, or 0.
long TempOwner(const fs::path& temp, const fs::path& target) {
  if (temp.parent_path() != target.parent_path()) return 0;
  const std::string name = temp.filename().string();
  const std::string prefix = "." + target.filename().string() + std::string(kTempMarker);
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  long pid = 0;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  const auto [ptr, ec] = std::from_chars(first, last, pid);
  if (ec != std::errc() || ptr == first || ptr == last || *ptr != '-' || pid <= 0) return 0;
  return pid;
}

struct JournalEntry {
  fs::path temp, target;  // relative to the journal's folder
};

// The journal: a header line, `entries N`, then N pairs of lines (temporary, target; paths
// relative to the folder, '/'-separated) and a checksum line over everything before it.
std::string JournalText(const std::vector<JournalEntry>& entries) {
  std::string text = std::string(kJournalHeader) + "\nentries " + std::to_string(entries.size()) + "\n";
  for (const JournalEntry& e : entries) text += e.temp.generic_string() + "\n" + e.target.generic_string() + "\n";
  return text + "checksum " + Hex(Fnv1a(text)) + "\n";
}

// Parses and checks the whole journal before anything in it is acted on. Empty string or what is
// wrong with it.
std::string ParseJournal(std::string_view text, std::vector<JournalEntry>& entries) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    if (end == std::string_view::npos) return "the last line is not terminated (a truncated journal)";
    lines.push_back(text.substr(0, end));
    text.remove_prefix(end + 1);
  }
  if (lines.size() < 3 || lines[0] != kJournalHeader) return "the first line is not \"" + std::string(kJournalHeader) + "\"";
  std::size_t count = 0;
  const std::string_view count_line = lines[1];
  const std::string_view count_key = "entries ";
  if (count_line.substr(0, count_key.size()) != count_key) return "line 2 is not \"entries N\"";
  const char* first = count_line.data() + count_key.size();
  const char* last = count_line.data() + count_line.size();
  if (const auto [ptr, ec] = std::from_chars(first, last, count); ec != std::errc() || ptr != last || first == last)
    return "line 2 is not \"entries N\"";
  if (count > (lines.size() - 3) / 2 || lines.size() != 3 + 2 * count)
    return "it lists " + std::to_string(lines.size() - 3) + " paths for " + std::to_string(count) + " entries";
  std::size_t body = 0;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) body += lines[i].size() + 1;
  const std::string_view all(lines[0].data(), body);
  if (lines.back() != "checksum " + Hex(Fnv1a(all))) return "the checksum does not match (line " + std::to_string(lines.size()) + ")";
  for (std::size_t i = 0; i < count; ++i) {
    JournalEntry e{fs::path(std::string(lines[2 + 2 * i])), fs::path(std::string(lines[3 + 2 * i]))};
    const std::size_t line = 3 + 2 * i;
    if (!InsideFolder(e.temp) || !InsideFolder(e.target))
      return "line " + std::to_string(line) + ": a path outside the journal's folder";
    if (TempOwner(e.temp, e.target) == 0)
      return "line " + std::to_string(line) + ": \"" + e.temp.generic_string() + "\" is not a temporary of \"" + e.target.generic_string() + "\"";
    entries.push_back(std::move(e));
  }
  return {};
}

std::string ReadWhole(const fs::path& path, std::string& out) {
  const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) return Failure(path, "cannot read the commit journal");
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Failure(path, "cannot read the commit journal");
    if (n == 0) return {};
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

// Renames every listed temporary that still exists, flushes the targets' folders, removes the
// journal. The caller holds the folder's lock.
std::string RecoverLocked(const fs::path& dir) {
  const fs::path journal = dir / kCommitJournalName;
  struct stat st {};
  if (::lstat(journal.c_str(), &st) != 0) {
    if (errno == ENOENT) return {};
    return Failure(journal, "cannot look at the commit journal");
  }
  std::string text;
  if (std::string error = ReadWhole(journal, text); !error.empty()) return error;
  std::vector<JournalEntry> entries;
  if (std::string error = ParseJournal(text, entries); !error.empty())
    return journal.string() + ": malformed commit journal, nothing in it was renamed: " + error +
           " (the folder may hold a partly replaced set of outputs; remove the journal once they are checked)";
  std::set<fs::path> folders;
  for (const JournalEntry& e : entries) {
    const fs::path temp = dir / e.temp, target = dir / e.target;
    folders.insert(target.parent_path());
    if (::rename(temp.c_str(), target.c_str()) == 0) continue;
    // A temporary that is gone was renamed before the interruption (the temporary's folder is the
    // target's, so ENOENT means the temporary is missing).
    if (errno == ENOENT) continue;
    return Failure(target, "cannot finish the interrupted commit (the journal stays)");
  }
  for (const fs::path& folder : folders) {
    if (!SyncDir(folder)) return Failure(folder, "cannot flush the folder");
  }
  if (::unlink(journal.c_str()) != 0) return Failure(journal, "cannot remove the commit journal");
  if (!SyncDir(dir)) return Failure(dir, "cannot flush the folder");
  return {};
}

// Removes temporaries left in `targets`' folders by processes that died before journaling them:
// `.<target>.p9tmp-<pid>-…` where no process `pid` exists (never this process's, never a live
// one's: another compile may be staging beside us).
void RemoveOrphans(const std::vector<fs::path>& targets) {
  std::set<fs::path> folders;
  for (const fs::path& t : targets) folders.insert(t.parent_path());
  for (const fs::path& folder : folders) {
    std::error_code ec;
    for (fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path found = it->path();
      for (const fs::path& t : targets) {
        const long pid = TempOwner(folder / found.filename(), t);
        if (pid == 0 || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlink(found.c_str());
        break;
      }
    }
  }
}

// The deepest folder holding every target (absolute, lexically normal).
fs::path CommonFolder(const std::vector<fs::path>& targets) {
  fs::path common;
  bool first = true;
  for (const fs::path& t : targets) {
    const fs::path folder = t.parent_path();
    if (first) {
      common = folder;
      first = false;
      continue;
    }
    fs::path shared;
    auto a = common.begin(), b = folder.begin();
    for (; a != common.end() && b != folder.end() && *a == *b; ++a, ++b) shared /= *a;
    common = shared;
  }
  return common;
}

// Takes flock(2) on a folder for the life of the object.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_.get() >= 0) {
      while (::flock(fd_.get(), LOCK_EX) != 0 && errno == EINTR) {
      }
    }
  }
  bool ok() const { return fd_.get() >= 0; }

 private:
  Fd fd_;
};

std::atomic<unsigned> stage_path_serial{0};

}  // namespace

StagedFiles::~StagedFiles() {
  for (const Entry& e : staged_) {
    std::error_code ec;
    fs::remove(e.temp, ec);
  }
}

std::string StagedFiles::Stage(const fs::path& path, std::string_view bytes) {
  std::string temp;
  if (std::string error = WriteTemporary(path, bytes, temp); !error.empty()) return error;
  staged_.push_back({temp, path, true});
  FaultPoint("stage");
  return {};
}

fs::path StagedFiles::StagePath(const fs::path& path) {
  std::error_code ec;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path(), ec);
  fs::path temp = path.parent_path() / (TempPrefix(path) + std::to_string(stage_path_serial.fetch_add(1)) + path.extension().string());
  staged_.push_back({temp, path, false});
  return temp;
}

std::string StagedFiles::Commit() {
  if (staged_.empty()) return {};
  std::vector<fs::path> targets;
  std::vector<Entry> absolute;
  for (const Entry& e : staged_) {
    std::error_code ec;
    absolute.push_back({fs::absolute(e.temp, ec).lexically_normal(), fs::absolute(e.target, ec).lexically_normal(), e.flushed});
    targets.push_back(absolute.back().target);
  }
  const fs::path common = CommonFolder(targets);
  const FolderLock lock(common);
  if (!lock.ok()) return Failure(common, "cannot open the output folder");
  if (std::string error = RecoverLocked(common); !error.empty()) return error;
  const fs::path journal = common / kCommitJournalName;
  std::vector<fs::path> swept = targets;
  swept.push_back(journal);
  RemoveOrphans(swept);

  // Every temporary must be whole on disk, named by a flushed folder, before the journal can
  // promise that renaming it is enough.
  std::set<fs::path> folders;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    Entry& e = staged_[i];
    if (!e.flushed) {
      const Fd fd(::open(e.temp.c_str(), O_RDONLY | O_CLOEXEC));
      if (fd.get() < 0 || !KeepTargetMode(fd.get(), e.target)) return Failure(e.target, "cannot give the staged file the target's mode");
      if (::fsync(fd.get()) != 0) return Failure(e.target, "cannot flush the staged file");
      e.flushed = true;
      FaultPoint("stage");
    }
    folders.insert(targets[i].parent_path());
  }
  for (const fs::path& folder : folders) {
    if (!SyncDir(folder)) return Failure(folder, "cannot flush the folder");
  }

  const bool journaled = staged_.size() > 1;  // one rename is atomic by itself
  if (journaled) {
    std::vector<JournalEntry> entries;
    for (const Entry& e : absolute) {
      const fs::path temp = e.temp.lexically_relative(common), target = e.target.lexically_relative(common);
      if (e.temp.string().find('\n') != std::string::npos || e.target.string().find('\n') != std::string::npos || !InsideFolder(temp) ||
          !InsideFolder(target))
        return e.target.string() + ": cannot journal this path (a newline in it, or outside " + common.string() + ")";
      entries.push_back({temp, target});
    }
    if (std::string error = WriteFileAtomically(journal, JournalText(entries)); !error.empty()) return error;
    if (!SyncDir(common)) return Failure(common, "cannot flush the folder");
    FaultPoint("journal");
  }

  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const Entry& e = staged_[i];
    if (::rename(e.temp.c_str(), e.target.c_str()) != 0) {
      std::string error = Failure(e.target, "cannot replace");
      if (!journaled) return error;  // nothing was renamed: the set is still staged
      // The journal now owns the remaining temporaries: the next Commit or recovery finishes them.
      staged_.clear();
      return error + " (the commit journal " + journal.string() + " stays so the next commit to the folder finishes it)";
    }
    FaultPoint("commit");
  }
  staged_.clear();
  for (const fs::path& folder : folders) {
    if (!SyncDir(folder)) return Failure(folder, "cannot flush the folder");
  }
  if (journaled) {
    if (::unlink(journal.c_str()) != 0) return Failure(journal, "cannot remove the commit journal");
    if (!SyncDir(common)) return Failure(common, "cannot flush the folder");
  }
  return {};
}

std::string RecoverInterruptedCommit(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  const FolderLock lock(dir);
  if (!lock.ok()) return Failure(dir, "cannot open the folder");
  return RecoverLocked(dir);
}

std::string WriteFileAtomically(const fs::path& path, std::string_view bytes) {
  std::string temp;
  if (std::string error = WriteTemporary(path, bytes, temp); !error.empty()) return error;
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string message = Failure(path, "cannot replace");
    ::unlink(temp.c_str());
    return message;
  }
  // The rename is durable only once the folder naming the file is flushed.
  if (!SyncDir(path.parent_path())) return Failure(path.parent_path(), "cannot flush the folder");
  return {};
}

}  // namespace p9
