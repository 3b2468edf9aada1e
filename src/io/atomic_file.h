#pragma once

#include <atomic>
#include <string>
#include <string_view>

namespace scout::io {

/// An output file that never destroys what it replaces (docs/reliability.md).
///
/// - A regular file, or a path that does not exist yet, appears whole or not at all: the bytes go
///   to a fresh temporary beside the target (a random name created with O_EXCL | O_NOFOLLOW, so a
///   planted symlink cannot redirect it) and are renamed over the target on commit(). The
///   replaced file's permission bits are kept.
/// - A symlink is followed: its final target is written (atomically, as above) and the link
///   stays a link.
/// - A character device, FIFO or socket (`/dev/null`, `/dev/stdout`, a pipe) is written
///   directly, streaming, with no rename: it is never replaced by a regular file.
/// - A folder is refused.
///
/// Destroyed without commit(), or when the process is stopped by SIGINT/SIGTERM (see
/// install_stop_handlers), the temporary is removed, so an interrupted run leaves no partial
/// output. Bad paths throw InputError; a failing disk (full, I/O error) throws SystemError.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes and, for a regular file, syncs and renames into place.
  void commit();
  /// The path as given.
  const std::string& path() const { return path_; }
  /// The temporary being written ("" when streaming to a device or FIFO), for tests.
  const std::string& temporary() const { return temp_; }

 private:
  void flush();

  std::string path_;    ///< As given, for messages.
  std::string target_;  ///< The final file: path_ with its symlinks followed.
  std::string temp_;    ///< The temporary beside target_, or "" when streaming.
  int fd_ = -1;
  int slot_ = -1;  ///< Where temp_ is registered for removal on a signal.
  std::string buffer_;
};

/// A fresh, empty temporary file beside `target` (".NAME.TAG-XXXXXX", created with O_EXCL, so
/// never an existing file or a planted symlink) for writers that are not byte streams (an SQLite
/// database). It is removed on destruction unless kept, and by the stop handlers.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& target, const std::string& tag);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }
  /// Whether `path()` still names the file this object created (not replaced, not a symlink).
  bool unchanged() const;
  /// The file has been renamed into place: it is no longer removed.
  void keep();

 private:
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;
};

/// Installs SIGINT and SIGTERM handlers that remove every live AtomicFile temporary and exit
/// with 128 + the signal number (130, 143), after one line on stderr. Commands that stop
/// cooperatively (batch) call install_cooperative_stop() instead.
void install_stop_handlers();

/// Makes the first SIGINT or SIGTERM only record its number in stop_signal(), for a command that
/// finishes what it can and then stops (batch); a second one stops at once, as
/// install_stop_handlers does.
void install_cooperative_stop();

/// The stop signal received since install_cooperative_stop() (SIGINT, SIGTERM), or 0.
const std::atomic<int>& stop_signal();

}  // namespace scout::io
