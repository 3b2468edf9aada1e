#pragma once

#include <string>

// One batch per results database (docs/reliability.md): a second batch on a database in use
// refuses at once instead of racing the first for the same rows.

namespace scout::eval {

/// An exclusive claim on the results database at `db_path` for this process's batch: an
/// advisory lock (flock) on DB_PATH.lock, which records the holder's pid. The kernel releases it
/// when the process ends, however it ends; a lock file left by a killed batch is taken over.
/// Throws io::SystemError "in use by another batch (pid N)" (exit 1) when another process holds
/// it, io::InputError when the lock file cannot be created where the database is.
class BatchLock {
 public:
  explicit BatchLock(const std::string& db_path);
  /// Removes the lock file and releases the lock.
  ~BatchLock();
  BatchLock(const BatchLock&) = delete;
  BatchLock& operator=(const BatchLock&) = delete;

  /// The lock file (DB_PATH.lock).
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace scout::eval
