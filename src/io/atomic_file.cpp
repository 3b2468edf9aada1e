#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <optional>

#include "io/error.h"

namespace scout::io {

namespace {

namespace fs = std::filesystem;

/// Live temporaries, for removal from a signal handler: fixed slots, no allocation there.
struct TempSlot {
  std::atomic<bool> used{false};
  char path[PATH_MAX] = {};
};
std::array<TempSlot, 32> g_temps;

int register_temp(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (std::size_t k = 0; k < g_temps.size(); ++k) {
    TempSlot& slot = g_temps[k];
    if (slot.used.load(std::memory_order_acquire)) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    bool expected = false;
    if (slot.used.compare_exchange_strong(expected, true, std::memory_order_acq_rel)) {
      return static_cast<int>(k);
    }
  }
  return -1;  // more than 32 outputs at once: they are still removed on every normal exit
}

void unregister_temp(int slot) {
  if (slot >= 0) g_temps[static_cast<std::size_t>(slot)].used.store(false);
}

extern "C" void remove_temps_and_exit(int signal) {
  for (TempSlot& slot : g_temps) {
    if (slot.used.load(std::memory_order_acquire)) ::unlink(slot.path);
  }
  static const char kInterrupted[] = "scout: stopped by SIGINT; partial output removed\n";
  static const char kTerminated[] = "scout: stopped by SIGTERM; partial output removed\n";
  const bool interrupted = signal == SIGINT;
  const ssize_t ignored = ::write(STDERR_FILENO, interrupted ? kInterrupted : kTerminated,
                                  (interrupted ? sizeof kInterrupted : sizeof kTerminated) - 1);
  (void)ignored;
  ::_exit(128 + signal);
}

std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "read and written in a signal handler");

extern "C" void record_stop(int signal) {
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, signal)) remove_temps_and_exit(signal);
}

/// An error for a failed system call on `path`: SystemError when the machine failed (disk
/// full, I/O error), else InputError (a path the user gave that cannot be written).
[[noreturn]] void fail(const std::string& path, const char* doing, int err) {
  const std::string message = std::string(doing) + ": " + std::strerror(err);
  if (is_system_errno(err)) {
    throw SystemError(path, err == ENOSPC ? std::string(doing) + ": disk full" : message);
  }
  throw InputError(path, 0, message);
}

/// Whether `path` lies where the kernel's "magic" links live (/proc/…/fd/N, /dev/fd/N): they
/// name open files, not paths, and must be opened rather than followed.
bool magic(const std::string& path) {
  return path.rfind("/proc/", 0) == 0 || path.rfind("/dev/fd/", 0) == 0;
}

/// N when `path` names this process's own descriptor N (/proc/self/fd/N, /dev/fd/N), else -1.
int own_descriptor(const std::string& path) {
  for (const char* prefix : {"/proc/self/fd/", "/dev/fd/"}) {
    const std::string_view p(prefix);
    if (path.rfind(p, 0) != 0) continue;
    const std::string digits = path.substr(p.size());
    if (digits.empty() || digits.size() > 6 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      return -1;
    }
    return std::stoi(digits);
  }
  return -1;
}

/// The magic link on the way from `path`, or "" when there is none.
std::string magic_link_of(std::string p) {
  for (int depth = 0; depth < 40; ++depth) {
    if (magic(p)) return p;
    char buffer[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buffer, sizeof buffer);
    if (n < 0 || n == static_cast<ssize_t>(sizeof buffer)) return "";
    const fs::path target(std::string(buffer, static_cast<std::size_t>(n)));
    p = target.is_absolute() ? target.string() : (fs::path(p).parent_path() / target).string();
  }
  return "";
}

/// `path` with every symlink of its last component followed (relative targets resolved against
/// the link's folder), or nullopt when the chain reaches a magic link (/dev/stdout →
/// /proc/self/fd/1). The folders on the way are left as they are: renaming within the final
/// folder is what keeps the write atomic.
std::optional<std::string> follow_links(const std::string& path) {
  std::string p = path;
  for (int depth = 0; depth < 40; ++depth) {
    if (magic(p)) return std::nullopt;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buffer[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buffer, sizeof buffer);
    if (n < 0) fail(path, "cannot follow the symlink", errno);
    if (n == static_cast<ssize_t>(sizeof buffer)) {
      throw InputError(path, 0, "cannot follow the symlink: its target is too long");
    }
    const fs::path target(std::string(buffer, static_cast<std::size_t>(n)));
    p = target.is_absolute() ? target.string() : (fs::path(p).parent_path() / target).string();
  }
  throw InputError(path, 0, "cannot write: too many levels of symbolic links");
}

mode_t current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "write failed", errno);
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

constexpr std::size_t kBufferBytes = 1 << 16;

/// SIGINT and SIGTERM held back for this object's lifetime.
class BlockedStopSignals {
 public:
  BlockedStopSignals() {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &stop, &previous_);
  }
  ~BlockedStopSignals() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  BlockedStopSignals(const BlockedStopSignals&) = delete;
  BlockedStopSignals& operator=(const BlockedStopSignals&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("", 0, "an output path must not be empty");
  // Where the path leads (every link followed): a device, FIFO or socket is streamed into.
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw InputError(path_, 0, "cannot write: it is a folder");
  const std::optional<std::string> target = follow_links(path_);
  if ((exists && !S_ISREG(st.st_mode)) || !target) {
    // Renaming over it would replace it. This process's own descriptor (/dev/stdout) is
    // duplicated, so the output shares its offset with what the process itself prints; another
    // magic link is appended to.
    const std::string link = target ? std::string() : magic_link_of(path_);
    const int own = own_descriptor(link);
    fd_ = own >= 0
              ? ::fcntl(own, F_DUPFD_CLOEXEC, 0)
              : ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | (target ? 0 : O_APPEND));
    if (fd_ < 0) fail(path_, "cannot write", errno);
    return;
  }
  target_ = *target;
  fs::path folder = fs::path(target_).parent_path();
  if (folder.empty()) folder = ".";
  std::string base(".");
  base.append(fs::path(target_).filename().string()).append(".XXXXXX");
  std::string name = (folder / base).string();
  {
    // A stop signal between creating the temporary and registering it would leave it behind.
    const BlockedStopSignals blocked;
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);  // O_CREAT | O_EXCL: never an existing file or link
    if (fd_ >= 0) slot_ = register_temp(name);
  }
  if (fd_ < 0) fail(path_, "cannot write", errno);
  temp_ = std::move(name);
  const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
  if (::fchmod(fd_, mode) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    ::unlink(temp_.c_str());
    unregister_temp(slot_);
    fail(path_, "cannot write", err);
  }
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    unregister_temp(slot_);
  }
}

void AtomicFile::write(std::string_view bytes) {
  if (buffer_.size() + bytes.size() > kBufferBytes) {
    flush();
    if (bytes.size() > kBufferBytes) {
      write_all(fd_, bytes, path_);
      return;
    }
  }
  buffer_.append(bytes);
}

void AtomicFile::flush() {
  write_all(fd_, buffer_, path_);
  buffer_.clear();
}

void AtomicFile::commit() {
  flush();
  if (temp_.empty()) {
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0 && errno != EINTR) fail(path_, "write failed", errno);
    return;
  }
  if (::fsync(fd_) != 0) fail(path_, "cannot write", errno);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail(path_, "cannot write", errno);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(path_, "cannot write", errno);
  unregister_temp(slot_);
  temp_.clear();
}

TemporaryFile::TemporaryFile(const std::string& target, const std::string& tag) {
  fs::path folder = fs::path(target).parent_path();
  if (folder.empty()) folder = ".";
  std::string base(".");
  base.append(fs::path(target).filename().string()).append(".").append(tag).append("-XXXXXX");
  std::string name = (folder / base).string();
  {
    const BlockedStopSignals blocked;
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ >= 0) slot_ = register_temp(name);
  }
  if (fd_ < 0) fail(target, "cannot create a temporary file beside it", errno);
  path_ = std::move(name);
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!path_.empty()) {
    ::unlink(path_.c_str());
    unregister_temp(slot_);
  }
}

bool TemporaryFile::unchanged() const {
  struct stat mine {};
  struct stat named {};
  return ::fstat(fd_, &mine) == 0 && ::lstat(path_.c_str(), &named) == 0 &&
         S_ISREG(named.st_mode) && mine.st_dev == named.st_dev && mine.st_ino == named.st_ino;
}

void TemporaryFile::keep() {
  unregister_temp(slot_);
  slot_ = -1;
  path_.clear();
}

namespace {

void install(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

void install_stop_handlers() {
  install(remove_temps_and_exit);
}

void install_cooperative_stop() {
  install(record_stop);
}

const std::atomic<int>& stop_signal() {
  return g_stop_signal;
}

}  // namespace scout::io
