#pragma once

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

/// Installs SIGINT and SIGTERM handlers that remove every live AtomicFile temporary and exit
/// with 128 + the signal number (130, 143), after one line on stderr. Commands that stop
/// cooperatively (batch) install their own handling instead.
void install_stop_handlers();

}  // namespace scout::io
