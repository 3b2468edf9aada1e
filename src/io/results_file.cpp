#include "io/results_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/error.h"
#include "io/json.h"

namespace scout::io {

std::string results_line(const RunMetrics& m) {
  std::string s;
  append_number(s, m.completeness);
  s += ' ';
  append_number(s, m.accuracy);
  if (m.early_exit) {
    s += ' ';
    append_number(s, m.exit_time);
  }
  s += '\n';
  return s;
}

void append_line(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOCTTY, 0666);
  if (fd < 0) {
    const int err = errno;
    if (is_system_errno(err))
      throw SystemError(path, std::string("cannot open: ") + std::strerror(err));
    throw InputError(path, 0, std::string("cannot open: ") + std::strerror(err));
  }
  // Whole lines or nothing: remember where the file ended, and on a failed or short write cut
  // it back there, so the next append never runs into half a line.
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  const ssize_t n = ::write(fd, line.data(), line.size());
  int err = n < 0 ? errno : ENOSPC;  // a short write to a regular file means the disk is full
  bool ok = n == static_cast<ssize_t>(line.size());
  if (ok && regular && ::fdatasync(fd) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok && regular) {
    const int ignored = ::ftruncate(fd, st.st_size);
    (void)ignored;
  }
  ::close(fd);
  if (ok) return;
  const std::string why = err == ENOSPC ? "disk full" : std::strerror(err);
  if (is_system_errno(err)) throw SystemError(path, "cannot append: " + why);
  throw InputError(path, 0, "cannot append: " + why);
}

}  // namespace scout::io
