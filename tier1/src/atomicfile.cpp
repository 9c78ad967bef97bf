#include "tier1/atomicfile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace p9 {
namespace {

std::string Failure(const std::filesystem::path& path, const char* what) {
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

// Writes `bytes` to a new temporary file beside `path` and flushes it; sets `temp`.
std::string WriteTemporary(const std::filesystem::path& path, std::string_view bytes, std::string& temp) {
  std::error_code ec;
  const auto parent = path.parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  temp = (parent / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return Failure(path, "cannot create a temporary file");
  const bool written = WriteAll(fd, bytes) && ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!written) {
    ::unlink(temp.c_str());
    errno = saved;
    return Failure(path, "write failed");
  }
  ::chmod(temp.c_str(), 0644);  // mkstemp makes 0600; outputs are ordinary files
  return {};
}

}  // namespace

StagedFiles::~StagedFiles() {
  for (const auto& [temp, target] : staged_) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
  }
}

std::string StagedFiles::Stage(const std::filesystem::path& path, std::string_view bytes) {
  std::string temp;
  if (std::string error = WriteTemporary(path, bytes, temp); !error.empty()) return error;
  staged_.emplace_back(temp, path);
  return {};
}

std::filesystem::path StagedFiles::StagePath(const std::filesystem::path& path) {
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  std::filesystem::path temp = path.parent_path() / ("." + path.filename().string() + ".staged-" + std::to_string(::getpid()) + "-" +
                                                     std::to_string(staged_.size()) + path.extension().string());
  staged_.emplace_back(temp, path);
  return temp;
}

std::string StagedFiles::Commit() {
  std::string error;
  std::size_t done = 0;
  for (; done < staged_.size(); ++done) {
    const auto& [temp, target] = staged_[done];
    if (::rename(temp.c_str(), target.c_str()) != 0) {
      error = Failure(target, "cannot replace");
      break;
    }
  }
  staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(done));
  return error;
}

std::string WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  std::string temp;
  if (std::string error = WriteTemporary(path, bytes, temp); !error.empty()) return error;
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string message = Failure(path, "cannot replace");
    ::unlink(temp.c_str());
    return message;
  }
  return {};
}

}  // namespace p9
