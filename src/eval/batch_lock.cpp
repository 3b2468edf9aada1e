#include "eval/batch_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "io/error.h"
#include "io/values.h"

namespace scout::eval {

namespace {

[[noreturn]] void fail(const std::string& path, const char* doing, int err) {
  const std::string message = std::string(doing) + ": " + std::strerror(err);
  if (io::is_system_errno(err)) throw io::SystemError(path, message);
  throw io::InputError(path, 0, message);
}

/// The pid recorded in the lock file open at `fd`, or "unknown" when it holds none.
std::string holder(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return "unknown";
  std::string text(buffer, static_cast<std::size_t>(n));
  if (const auto pid = io::parse_uint64(text)) return std::to_string(*pid);
  return "unknown";
}

}  // namespace

BatchLock::BatchLock(const std::string& db_path) : path_(db_path + ".lock") {
  // A lock file unlinked by its holder between our open and our flock is not the lock any more:
  // take the lock only on the file the path names once we hold it.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NOCTTY, 0644);
    if (fd_ < 0) fail(path_, "cannot create the batch's lock file", errno);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = holder(fd_);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK) {
        throw io::SystemError(db_path, "in use by another batch (pid " + pid + ")");
      }
      fail(path_, "cannot lock the batch's lock file", err);
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        fail(path_, "cannot write the batch's lock file", err);
      }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw io::SystemError(db_path, "cannot lock the database: its lock file keeps changing");
}

BatchLock::~BatchLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace scout::eval
