#pragma once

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

}  // namespace scout::io
