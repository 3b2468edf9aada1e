#pragma once

#include <cerrno>
#include <stdexcept>
#include <string>

namespace scout::io {

/// Bad input found at a boundary: a file, a line (0 when not known) and what is wrong. The CLI
/// prints it as `scout: error: FILE:LINE: message` and exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  /// `FILE:LINE: message`, or `FILE: message` without a line, or just the message.
  std::string located() const {
    if (file_.empty()) return what();
    if (line_ <= 0) return file_ + ": " + what();
    return file_ + ":" + std::to_string(line_) + ": " + what();
  }

 private:
  std::string file_;
  long line_;
};

/// A failure of the machine rather than of the input: a full disk, an I/O error, a database
/// locked by another process. The CLI prints it as `scout: error: FILE: message` and exits with
/// code 1.
class SystemError : public std::runtime_error {
 public:
  SystemError(std::string file, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// `FILE: message`, or just the message.
  std::string located() const { return file_.empty() ? what() : file_ + ": " + what(); }

 private:
  std::string file_;
};

/// Whether `err` (an errno value) is a failure of the machine (disk full, quota, I/O error, out
/// of memory) rather than of the path the user gave.
inline bool is_system_errno(int err) {
  return err == ENOSPC || err == EDQUOT || err == EIO || err == ENOMEM || err == EFBIG;
}

}  // namespace scout::io
