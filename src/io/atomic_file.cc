#include "iglic/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace iglic::io {
namespace {

// The one piece of process-wide state: the temporary file a signal handler must remove.
// iglic writes one output file at a time, so one slot is enough. The handler may read it
// only through an atomic pointer to a buffer that outlives the file.
std::atomic<const char*> g_live_temporary{nullptr};

extern "C" void remove_temporary_and_reraise(int signal_number) {
  if (const char* path = g_live_temporary.load()) ::unlink(path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

AtomicFile::AtomicFile(std::string target_path) : target_path_(std::move(target_path)) {
  // A target that exists but is not a regular file (/dev/null, /dev/full, /dev/stdout, a
  // FIFO) is written to directly: renaming over it would replace the device or the link
  // with a regular file.
  struct stat target_status {};
  if (::stat(target_path_.c_str(), &target_status) == 0 && !S_ISREG(target_status.st_mode)) {
    fd_ = ::open(target_path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) error_ = "cannot write " + target_path_ + ": " + std::strerror(errno);
    return;
  }
  // A symbolic link to a file: replace the file it points to and keep the link.
  replaced_path_ = target_path_;
  struct stat link_status {};
  if (::lstat(target_path_.c_str(), &link_status) == 0 && S_ISLNK(link_status.st_mode)) {
    if (char* resolved = ::realpath(target_path_.c_str(), nullptr)) {
      replaced_path_ = resolved;
      std::free(resolved);
    }
  }
  const std::size_t slash = replaced_path_.rfind('/');
  const std::string directory =
      slash == std::string::npos ? std::string() : replaced_path_.substr(0, slash + 1);
  const std::string base =
      slash == std::string::npos ? replaced_path_ : replaced_path_.substr(slash + 1);
  std::vector<char> name(directory.begin(), directory.end());
  const std::string pattern = "." + base + ".tmp-XXXXXX";
  name.insert(name.end(), pattern.begin(), pattern.end());
  name.push_back('\0');
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) {
    error_ = "cannot write " + target_path_ + ": " + std::strerror(errno);
    return;
  }
  temporary_path_ = name.data();
  g_live_temporary.store(temporary_path_.c_str());
  // mkstemp makes the file private (0600). A replaced file keeps its mode; a new one gets
  // the usual 0666 & ~umask.
  struct stat existing {};
  if (::stat(replaced_path_.c_str(), &existing) == 0) {
    ::fchmod(fd_, existing.st_mode & 07777);
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd_, 0666 & ~mask);
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_path_.empty()) {
    g_live_temporary.store(nullptr);
    ::unlink(temporary_path_.c_str());
  }
}

bool AtomicFile::commit() {
  if (fd_ < 0) return false;
  const bool synced = ::fsync(fd_) == 0 || errno == EINVAL;  // EINVAL: not a regular file
  const int close_result = ::close(fd_);
  fd_ = -1;
  if (temporary_path_.empty()) {  // written directly (see the constructor)
    if (close_result == 0) return true;
    error_ = "cannot write " + target_path_ + ": " + std::strerror(errno);
    return false;
  }
  if (!synced || close_result != 0 ||
      ::rename(temporary_path_.c_str(), replaced_path_.c_str()) != 0) {
    error_ = "cannot write " + target_path_ + ": " + std::strerror(errno);
    return false;
  }
  g_live_temporary.store(nullptr);
  temporary_path_.clear();
  return true;
}

void remove_temporary_files_on_signals() {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    std::signal(signal_number, remove_temporary_and_reraise);
  }
}

}  // namespace iglic::io
